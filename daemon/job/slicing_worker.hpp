// The slicing worker: one std::jthread per job that runs core/ only. It first
// prepares the job (loads the model and builds its patch index, through the
// JobPreparer: prepared_job.hpp), sizes the look-ahead queue for the
// planner's hold (lookahead_budget.hpp), then slices layer after layer, feeds
// the planner, and pushes each completed layer's G-code into the queue,
// waiting while the queue is full. It owns its inputs (the preparer, then the
// source and the planner) and touches nothing else: progress and the outcome
// go out through the Observer, whose callbacks run on the worker thread and
// must only hand the news to the event loop (asio::post). Cancellation is an
// ordinary outcome: stop() requests it, the worker notices once the model is
// loaded, at the next layer or while waiting for room, and reports stopped().
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <stop_token>
#include <string>
#include <thread>

#include "daemon/job/layer_source.hpp"
#include "daemon/job/lookahead_queue.hpp"
#include "daemon/job/prepared_job.hpp"

namespace lamina {

struct WorkerObserver {
    // The model is loaded: `layer_count` layers, the planner holds `planner_hold`
    // layers back, the queue was sized for an effective depth of `effective_lookahead`.
    std::function<void(std::size_t layer_count, int planner_hold, int effective_lookahead,
                       std::shared_ptr<const PatchIndex> index)>
        prepared;
    // The model could not be loaded (the loader's message): nothing more will come.
    std::function<void(std::string reason)> load_failed;
    // Layer `index` has been sliced (the layer is handed over for job.layer / notify.layer).
    std::function<void(std::size_t index, const Layer& layer)> sliced;
    // A batch was pushed into the queue (the loop may take it).
    std::function<void()> queued;
    // Everything, end G-code included, is in the queue.
    std::function<void()> finished;
    // A model error (or anything thrown) at `index`: nothing more will come.
    std::function<void(std::size_t index, std::string reason)> failed;
    // The job's stop token was triggered; the worker is leaving.
    std::function<void()> stopped;
    // The last call of the thread, after every other: the worker may be joined.
    std::function<void()> exited;
};

class SlicingWorker {
public:
    SlicingWorker(JobPreparer prepare, int lookahead_layers, std::shared_ptr<LookaheadQueue> queue,
                  WorkerObserver observer);
    ~SlicingWorker();  // requests stop and joins
    SlicingWorker(const SlicingWorker&) = delete;
    SlicingWorker& operator=(const SlicingWorker&) = delete;

    void start();
    void stop() { thread_.request_stop(); }
    void join();
    // True once the thread has nothing left to do (join() returns at once).
    bool has_exited() const { return exited_.load(); }

private:
    void run(std::stop_token stop);
    bool prepare(const std::stop_token& stop);
    void slice_all(const std::stop_token& stop);
    bool emit(int layer_index, double z, std::vector<std::string> lines, const std::stop_token& stop);

    JobPreparer prepare_;
    int lookahead_layers_;
    std::unique_ptr<LayerSource> source_;
    std::unique_ptr<GcodePlanner> planner_;
    std::shared_ptr<LookaheadQueue> queue_;
    WorkerObserver observer_;
    std::atomic<bool> exited_{false};
    std::jthread thread_;
};

}  // namespace lamina
