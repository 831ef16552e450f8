// The job manager: on the event-loop thread, it owns the job state machine,
// the slicing worker and the look-ahead queue, and feeds the printer channel
// line by line while it has room. It is the one place where a job changes
// state (through JobStateMachine), where pause/resume/cancel scripts run, and
// where the job record is saved. Worker news arrives by asio::post.
//
// The look-ahead budget: the worker may be at most `lookahead_layers` layers
// ahead of the layer being sent. Of those, the planner holds
// layers_needed_ahead() (skins), the worker one more while it waits for room,
// ("ahead" counts layer indices: highest sliced index − index being sent)
// and the queue the rest — so the queue's capacity is
// lookahead − planner − 1 (at least 1).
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
    std::unique_ptr<LayerSource> source;
    std::unique_ptr<GcodePlanner> planner;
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

    // Starts slicing at once; printing starts with the first line. Throws
    // JobStateError when a job is running or the printer is not ready.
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
    void changed();
    WorkerObserver worker_observer(long long job_id);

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
