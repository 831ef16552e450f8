// See job_manager.hpp. Event-loop thread, except the WorkerObserver lambdas,
// which run on the worker thread and only post to the loop.
#include "daemon/job/job_manager.hpp"

#include <algorithm>
#include <chrono>

#include <asio/post.hpp>

#include "daemon/common/log.hpp"

namespace lamina {

namespace {
double unix_now() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

bool is_sendable(const std::string& line) {
    return !line.empty() && line.front() != ';' && line.find_first_not_of(' ') != std::string::npos;
}
}  // namespace

JobManager::JobManager(asio::io_context& io, PrinterChannel& printer, JobRecordStore& store, int lookahead_layers,
                       Observers observers)
    : io_(io),
      printer_(printer),
      store_(store),
      lookahead_layers_(lookahead_layers),
      observers_(std::move(observers)),
      effective_lookahead_(lookahead_layers) {
    if (auto last = store_.recover_interrupted()) record_ = *last;
}

JobManager::~JobManager() {
    stop_worker();
    retired_.clear();  // each joins: a worker still loading a model is waited for
}

bool JobManager::transition(JobEvent event) {
    JobState before = machine_.state();
    if (!machine_.apply(event)) return false;
    record_.state = machine_.state();
    if (is_finished(record_.state)) record_.ended_at = unix_now();
    log_info("job", "job " + std::to_string(record_.id) + ": " + to_string(before) + " → " +
                        to_string(record_.state) + (record_.last_error.empty() ? "" : " (" + record_.last_error + ")"));
    store_.save(record_);
    changed();
    return true;
}

void JobManager::changed() {
    if (observers_.changed) observers_.changed(record_);
}

WorkerObserver JobManager::worker_observer(long long generation) {
    // Each callback carries the worker's generation: news from a stopped
    // (retired) worker or an earlier job is ignored.
    WorkerObserver o;
    o.prepared = [this, generation](std::size_t count, int, int effective, std::shared_ptr<const PatchIndex> index) {
        asio::post(io_, [this, generation, count, effective, index = std::move(index)]() mutable {
            if (worker_generation_ == generation) on_prepared(count, effective, std::move(index));
        });
    };
    o.load_failed = [this, generation](std::string reason) {
        asio::post(io_, [this, generation, reason = std::move(reason)] {
            if (worker_generation_ == generation && is_running(machine_.state())) fail(reason);
        });
    };
    o.sliced = [this, generation](std::size_t index, const Layer& layer) {
        asio::post(io_, [this, generation, index, layer]() {
            if (worker_generation_ != generation) return;
            record_.layers_sliced = std::max(record_.layers_sliced, index + 1);
            recent_layers_[index] = layer;
            while (recent_layers_.size() > static_cast<std::size_t>(2 * effective_lookahead_ + 4))
                recent_layers_.erase(recent_layers_.begin());
            if (observers_.sliced) observers_.sliced(index, layer);
        });
    };
    o.queued = [this, generation] {
        asio::post(io_, [this, generation] {
            if (worker_generation_ == generation) feed();
        });
    };
    o.finished = [this, generation] {
        asio::post(io_, [this, generation] {
            if (worker_generation_ != generation) return;
            worker_done_ = true;
            feed();
        });
    };
    o.failed = [this, generation](std::size_t index, std::string reason) {
        asio::post(io_, [this, generation, index, reason] {
            if (worker_generation_ != generation || !is_running(machine_.state())) return;
            fail("model error at layer " + std::to_string(index) + ": " + reason);
        });
    };
    o.stopped = [] {};
    o.exited = [this] { asio::post(io_, [this] { reap_workers(); }); };
    return o;
}

void JobManager::on_prepared(std::size_t layer_count, int effective_lookahead,
                             std::shared_ptr<const PatchIndex> index) {
    loading_ = false;
    record_.total_layers = layer_count;
    effective_lookahead_ = effective_lookahead;
    if (index) index_ = std::move(index);
    log_info("job", "job " + std::to_string(record_.id) + ": model loaded, " + std::to_string(layer_count) +
                        " layers, look-ahead " + std::to_string(effective_lookahead) + " layers");
    store_.save(record_);
    changed();
}

long long JobManager::start(JobSpec spec) {
    if (!next_state(machine_.state(), JobEvent::start))
        throw JobStateError(refusal_message(machine_.state(), JobEvent::start));
    if (!printer_.ready()) throw JobStateError("cannot start a job: the printer is not connected");
    stop_worker();
    long long id = record_.id + 1;
    record_ = JobRecord{};
    record_.id = id;
    record_.file = spec.file;
    record_.profile = spec.profile;
    record_.total_layers = 0;  // known once the worker has loaded the model
    record_.started_at = unix_now();
    park_ = spec.park;
    tracker_.reset();
    loading_ = true;
    effective_lookahead_ = lookahead_layers_;
    queue_ = std::make_shared<LookaheadQueue>(1);  // the worker sizes it once the planner is known
    worker_done_ = false;
    current_.reset();
    current_pos_ = 0;
    script_running_ = false;
    sent_all_ = acked_all_ = 0;
    drained_waiters_.clear();
    recent_layers_.clear();
    worker_ = std::make_unique<SlicingWorker>(std::move(spec.prepare), lookahead_layers_, queue_,
                                              worker_observer(++worker_generation_));
    transition(JobEvent::start);
    worker_->start();
    return id;
}

bool JobManager::next_line(std::string& line) {
    while (true) {
        if (!current_ || current_pos_ >= current_->lines.size()) {
            auto next = queue_->try_pop();
            if (!next) return false;
            current_ = std::move(next);
            current_pos_ = 0;
            if (current_->layer_index >= 0 &&
                current_->layer_index < static_cast<int>(record_.total_layers)) {
                record_.layer_printing = current_->layer_index;
                store_.save(record_);
                changed();
            }
        }
        std::string& candidate = current_->lines[current_pos_++];
        if (is_sendable(candidate)) {
            line = std::move(candidate);
            return true;
        }
    }
}

void JobManager::send_line(std::string line) {
    ++sent_all_;
    printer_.send(std::move(line));
}

void JobManager::send_job_line(std::string line) {
    tracker_.observe(line);
    send_line(std::move(line));
    ++record_.lines_sent;
}

void JobManager::feed() {
    JobState s = machine_.state();
    if ((s != JobState::slicing && s != JobState::printing) || script_running_ || !queue_) return;
    std::string line;
    while (printer_.room() > 0 && next_line(line)) {
        send_job_line(std::move(line));
        if (machine_.state() == JobState::slicing) transition(JobEvent::first_line_sent);
    }
    check_finished();
}

void JobManager::check_finished() {
    if (machine_.state() != JobState::printing || !worker_done_ || script_running_) return;
    if ((current_ && current_pos_ < current_->lines.size()) || queue_->size() > 0) return;
    if (acked_all_ < sent_all_) return;
    record_.layer_printing = static_cast<int>(record_.total_layers) - 1;
    transition(JobEvent::finished);
    stop_worker();
}

void JobManager::on_line_acknowledged() {
    if (acked_all_ >= sent_all_) return;  // not ours (a console command)
    ++acked_all_;
    if (!script_running_ && is_running(machine_.state())) ++record_.lines_acknowledged;
    check_drained();
    feed();
}

void JobManager::when_drained(std::function<void()> then) {
    drained_waiters_.push_back(std::move(then));
    check_drained();
}

void JobManager::check_drained() {
    if (acked_all_ < sent_all_ || drained_waiters_.empty()) return;
    auto waiters = std::move(drained_waiters_);
    drained_waiters_.clear();
    for (auto& w : waiters) w();
}

void JobManager::run_script(const std::vector<std::string>& script, std::function<void()> then) {
    if (!printer_.ready()) {
        then();
        return;
    }
    script_running_ = true;
    for (const std::string& line : script) send_line(line);
    when_drained([this, then = std::move(then)] {
        script_running_ = false;
        then();
    });
}

void JobManager::pause(Done done) {
    if (!next_state(machine_.state(), JobEvent::pause))
        throw JobStateError(refusal_message(machine_.state(), JobEvent::pause));
    transition(JobEvent::pause);  // from here no job line is fed
    long long id = record_.id;
    when_drained([this, id, done = std::move(done)] {
        if (record_.id != id || machine_.state() != JobState::paused) return done("the job ended while pausing");
        run_script(pause_script(tracker_.position(), park_), [done] { done(std::nullopt); });
    });
}

void JobManager::resume(Done done) {
    if (!next_state(machine_.state(), JobEvent::resume) || script_running_)
        throw JobStateError(refusal_message(machine_.state(), JobEvent::resume));
    if (!printer_.ready()) throw JobStateError("cannot resume: the printer is not connected");
    run_script(resume_script(tracker_.position(), park_), [this, done = std::move(done)] {
        if (machine_.state() != JobState::paused) return done("the job ended while resuming");
        transition(JobEvent::resume);
        feed();
        done(std::nullopt);
    });
}

void JobManager::cancel(std::string why, Done done) {
    if (!next_state(machine_.state(), JobEvent::cancel))
        throw JobStateError(refusal_message(machine_.state(), JobEvent::cancel));
    record_.last_error = std::move(why);
    transition(JobEvent::cancel);
    stop_worker();
    current_.reset();
    long long id = record_.id;
    when_drained([this, id, done = std::move(done)] {
        run_script(cancel_script(tracker_.position(), park_), [this, id, done] {
            if (record_.id == id && machine_.state() == JobState::cancelling) transition(JobEvent::cancel_finished);
            done(std::nullopt);
        });
    });
}

void JobManager::fail(const std::string& reason) {
    if (!next_state(machine_.state(), JobEvent::fail)) return;
    record_.last_error = reason;
    stop_worker();
    current_.reset();
    script_running_ = false;
    drained_waiters_.clear();
    transition(JobEvent::fail);
    // Lines already in flight may never be acknowledged after a failure; the
    // safe stop goes out regardless, when the printer can still take it.
    if (printer_.ready()) {
        acked_all_ = sent_all_;
        for (const std::string& line : safe_stop_script()) send_line(line);
    }
}

void JobManager::stop_worker() {
    loading_ = false;
    if (!worker_) return;
    worker_->stop();  // it leaves at once when waiting, after its current layer, or once its model is loaded
    retired_.push_back(std::move(worker_));
    ++worker_generation_;
    reap_workers();
}

void JobManager::reap_workers() {
    std::erase_if(retired_, [](const std::unique_ptr<SlicingWorker>& w) { return w->has_exited(); });  // joins
}

double JobManager::elapsed_seconds() const {
    if (record_.started_at == 0) return 0;
    double end = record_.ended_at > 0 ? record_.ended_at : unix_now();
    return end - record_.started_at;
}

std::optional<double> JobManager::remaining_seconds() const {
    if (!is_running(machine_.state()) || record_.total_layers == 0 || record_.layer_printing < 1) return std::nullopt;
    double done_fraction = static_cast<double>(record_.layer_printing) / static_cast<double>(record_.total_layers);
    return elapsed_seconds() * (1 - done_fraction) / done_fraction;
}

const Layer* JobManager::recent_layer(std::size_t index) const {
    auto it = recent_layers_.find(index);
    return it == recent_layers_.end() ? nullptr : &it->second;
}

}  // namespace lamina
