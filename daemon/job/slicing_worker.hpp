// The slicing worker: one std::jthread per job that runs core/ only. It
// slices layer after layer, feeds the planner, and pushes each completed
// layer's G-code into the look-ahead queue, waiting while the queue is full.
// It owns its inputs (the source and the planner) and touches nothing else:
// progress and the outcome go out through the Observer, whose callbacks run
// on the worker thread and must only hand the news to the event loop
// (asio::post). Cancellation is an ordinary outcome: stop() requests it, the
// worker notices at the next layer or while waiting for room, and reports
// stopped().
#pragma once

#include <functional>
#include <memory>
#include <stop_token>
#include <string>
#include <thread>

#include "daemon/job/layer_source.hpp"
#include "daemon/job/lookahead_queue.hpp"

namespace lamina {

struct WorkerObserver {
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
};

class SlicingWorker {
public:
    SlicingWorker(std::unique_ptr<LayerSource> source, std::unique_ptr<GcodePlanner> planner,
                  std::shared_ptr<LookaheadQueue> queue, WorkerObserver observer);
    ~SlicingWorker();  // requests stop and joins
    SlicingWorker(const SlicingWorker&) = delete;
    SlicingWorker& operator=(const SlicingWorker&) = delete;

    void start();
    void stop() { thread_.request_stop(); }
    void join();

private:
    void run(std::stop_token stop);
    bool emit(int layer_index, double z, std::vector<std::string> lines, const std::stop_token& stop);

    std::unique_ptr<LayerSource> source_;
    std::unique_ptr<GcodePlanner> planner_;
    std::shared_ptr<LookaheadQueue> queue_;
    WorkerObserver observer_;
    std::jthread thread_;
};

}  // namespace lamina
