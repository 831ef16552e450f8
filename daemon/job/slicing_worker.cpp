// See slicing_worker.hpp. Runs on the worker thread.
#include "daemon/job/slicing_worker.hpp"

#include <exception>

#include "daemon/job/lookahead_budget.hpp"

namespace lamina {

SlicingWorker::SlicingWorker(JobPreparer prepare, int lookahead_layers, std::shared_ptr<LookaheadQueue> queue,
                             WorkerObserver observer)
    : prepare_(std::move(prepare)),
      lookahead_layers_(lookahead_layers),
      queue_(std::move(queue)),
      observer_(std::move(observer)) {}

SlicingWorker::~SlicingWorker() {
    stop();
    join();
}

void SlicingWorker::start() {
    thread_ = std::jthread([this](std::stop_token stop) {
        run(stop);
        exited_.store(true);
        if (observer_.exited) observer_.exited();
    });
}

void SlicingWorker::join() {
    if (thread_.joinable()) thread_.join();
}

bool SlicingWorker::emit(int layer_index, double z, std::vector<std::string> lines, const std::stop_token& stop) {
    if (lines.empty()) return true;
    if (!queue_->push(LayerGcode{layer_index, z, std::move(lines)}, stop)) return false;
    if (observer_.queued) observer_.queued();
    return true;
}

void SlicingWorker::run(std::stop_token stop) {
    if (!prepare(stop)) return;
    if (stop.stop_requested()) {
        if (observer_.stopped) observer_.stopped();
        return;
    }
    slice_all(stop);
}

// Loads the model (the preparer) and sizes the queue; false when it failed.
bool SlicingWorker::prepare(const std::stop_token& stop) {
    PreparedJob job;
    try {
        job = prepare_(stop);
        if (!job.source || !job.planner) throw std::logic_error("the job preparer returned no layer source or planner");
    } catch (const std::exception& e) {
        queue_->close();
        if (observer_.load_failed) observer_.load_failed(e.what());
        return false;
    }
    prepare_ = nullptr;  // whatever it captured (the model) is no longer needed
    source_ = std::move(job.source);
    planner_ = std::move(job.planner);
    LookaheadBudget budget{lookahead_layers_, planner_->layers_needed_ahead()};
    queue_->set_capacity(budget.queue_capacity());
    if (observer_.prepared)
        observer_.prepared(source_->layer_count(), budget.planner_hold, budget.effective(), std::move(job.index));
    return true;
}

void SlicingWorker::slice_all(const std::stop_token& stop) {
    const std::size_t count = source_->layer_count();
    const int ahead = planner_->layers_needed_ahead();
    std::size_t index = 0;
    auto leave = [this] {
        if (observer_.stopped) observer_.stopped();
    };
    try {
        if (!emit(-1, 0, planner_->start_gcode(), stop)) return leave();
        for (; index < count; ++index) {
            if (stop.stop_requested()) return leave();
            Layer layer = source_->slice(index);
            if (observer_.sliced) observer_.sliced(index, layer);
            // After layer i is in, the planner has completed layer i − ahead.
            int completed = static_cast<int>(index) - ahead;
            double z = completed >= 0 ? source_->layer_z(static_cast<std::size_t>(completed)) : 0;
            if (!emit(completed, z, planner_->push_layer(std::move(layer)), stop)) return leave();
        }
        if (!emit(static_cast<int>(count), 0, planner_->finish(), stop)) return leave();
    } catch (const std::exception& e) {
        queue_->close();
        if (observer_.failed) observer_.failed(index, e.what());
        return;
    }
    queue_->close();
    if (observer_.finished) observer_.finished();
}

}  // namespace lamina
