// The job manager: on the event-loop thread, it owns the job state machine,
// the slicing worker and the look-ahead queue, and feeds the printer channel
// line by line while it has room. It is the one place where a job changes
// state (through JobStateMachine), where pause/resume/cancel scripts run, and
// where the job record is saved. Worker news arrives by asio::post.
//
// A job starts in `slicing` with loading() true: the worker loads the model
// on its own thread (prepared_job.hpp), so the loop keeps serving while a big
// file is parsed; a model that cannot be loaded fails the job with the
// loader's message. Once loaded, the total layer count and the effective
// look-ahead depth are known.
//
// The look-ahead budget (lookahead_budget.hpp): the worker may be at most
// effective_lookahead() = max(lookahead_layers, planner hold + 2) layers ahead
// of the layer being sent ("ahead" counts layer indices: highest sliced index
// − index being sent).
//
// A stopped worker (cancel, failure) is not joined on the loop: it is retired
// and joined once it reports that its thread has exited, so a cancel during a
// long model load answers at once.
#pragma once

#include <asio/io_context.hpp>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "daemon/job/job_record.hpp"
#include "daemon/job/job_state.hpp"
#include "daemon/job/layer_source.hpp"
#include "daemon/job/lookahead_queue.hpp"
#include "daemon/job/position_tracker.hpp"
#include "daemon/job/prepared_job.hpp"
#include "daemon/job/printer_channel.hpp"
#include "daemon/job/slicing_worker.hpp"

namespace lamina {

// A request the job's state does not allow (−32001 on the socket).
class JobStateError : public std::runtime_error {
public:
    explicit JobStateError(const std::string& message) : std::runtime_error(message) {}
};

struct JobSpec {
    std::string file;
    std::string profile;
    JobPreparer prepare;  // run first on the worker thread: loads the model
    ParkSettings park;  // pause, resume and cancel scripts (position_tracker.hpp)
};

class JobManager {
public:
    using Done = std::function<void(std::optional<std::string> error)>;
    struct Observers {
        std::function<void(const JobRecord&)> changed;                    // state or progress
        std::function<void(std::size_t index, const Layer& layer)> sliced;  // a layer is sliced
    };

    JobManager(asio::io_context& io, PrinterChannel& printer, JobRecordStore& store, int lookahead_layers,
               Observers observers);
    ~JobManager();

    // Starts the worker at once (it loads the model, then slices); printing
    // starts with the first line. Throws JobStateError when a job is running
    // or the printer is not ready.
    long long start(JobSpec spec);
    // Each answers through `done` once finished (pause: the pause script is
    // acknowledged). Throw JobStateError when not allowed now.
    void pause(Done done);
    void resume(Done done);
    void cancel(std::string why, Done done);
    // A printer failure (reset, fatal reply, link lost) or a daemon stopping.
    void fail(const std::string& reason);
    // The channel calls this once per acknowledged line.
    void on_line_acknowledged();
    // The channel calls this when it has room again.
    void on_room() { feed(); }

    const JobRecord& record() const { return record_; }
    // The running job's model is still being loaded (state slicing, no layer count yet).
    bool loading() const { return loading_; }
    // The depth the worker actually keeps (lookahead_budget.hpp); the
    // configured one until the current job's model is loaded.
    int effective_lookahead() const { return effective_lookahead_; }
    int configured_lookahead() const { return lookahead_layers_; }
    // The last loaded job's patch index (job.layer), or null.
    std::shared_ptr<const PatchIndex> patch_index() const { return index_; }
    JobState state() const { return machine_.state(); }
    std::size_t queued_layers() const { return queue_ ? queue_->size() : 0; }
    std::size_t queue_capacity() const { return queue_ ? queue_->capacity() : 0; }
    double elapsed_seconds() const;
    std::optional<double> remaining_seconds() const;
    // The most recent sliced layers (job.layer), nullptr when not kept.
    const Layer* recent_layer(std::size_t index) const;
    const HeadPosition& head_position() const { return tracker_.position(); }
    const ParkSettings& park() const { return park_; }

private:
    bool transition(JobEvent event);
    void feed();
    bool next_line(std::string& line);
    void send_line(std::string line);
    void send_job_line(std::string line);
    void when_drained(std::function<void()> then);
    void check_drained();
    void check_finished();
    void run_script(const std::vector<std::string>& script, std::function<void()> then);
    void stop_worker();
    void reap_workers();
    void on_prepared(std::size_t layer_count, int effective_lookahead, std::shared_ptr<const PatchIndex> index);
    void changed();
    WorkerObserver worker_observer(long long generation);

    asio::io_context& io_;
    PrinterChannel& printer_;
    JobRecordStore& store_;
    int lookahead_layers_;
    Observers observers_;

    JobStateMachine machine_;
    JobRecord record_;
    ParkSettings park_;
    PositionTracker tracker_;  // where the head is, from the job lines sent
    std::shared_ptr<LookaheadQueue> queue_;
    std::unique_ptr<SlicingWorker> worker_;
    long long worker_generation_ = 0;  // news from a worker of another generation is ignored
    std::vector<std::unique_ptr<SlicingWorker>> retired_;  // stopped, joined once exited
    bool loading_ = false;
    int effective_lookahead_;
    std::shared_ptr<const PatchIndex> index_;
    bool worker_done_ = false;     // everything is in the queue
    std::optional<LayerGcode> current_;
    std::size_t current_pos_ = 0;
    bool script_running_ = false;
    long long sent_all_ = 0;       // job and script lines sent this job
    long long acked_all_ = 0;
    std::vector<std::function<void()>> drained_waiters_;
    std::map<std::size_t, Layer> recent_layers_;
};

}  // namespace lamina
