// See slicing_worker.hpp. Runs on the worker thread.
#include "daemon/job/slicing_worker.hpp"

#include <exception>

namespace lamina {

SlicingWorker::SlicingWorker(std::unique_ptr<LayerSource> source, std::unique_ptr<GcodePlanner> planner,
                             std::shared_ptr<LookaheadQueue> queue, WorkerObserver observer)
    : source_(std::move(source)),
      planner_(std::move(planner)),
      queue_(std::move(queue)),
      observer_(std::move(observer)) {}

SlicingWorker::~SlicingWorker() {
    stop();
    join();
}

void SlicingWorker::start() {
    thread_ = std::jthread([this](std::stop_token stop) { run(stop); });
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
    const std::size_t count = source_->layer_count();
    const int ahead = planner_->layers_needed_ahead();
    std::size_t index = 0;
    try {
        if (!emit(-1, 0, planner_->start_gcode(), stop)) {
            if (observer_.stopped) observer_.stopped();
            return;
        }
        for (; index < count; ++index) {
            if (stop.stop_requested()) {
                if (observer_.stopped) observer_.stopped();
                return;
            }
            Layer layer = source_->slice(index);
            if (observer_.sliced) observer_.sliced(index, layer);
            // After layer i is in, the planner has completed layer i − ahead.
            int completed = static_cast<int>(index) - ahead;
            double z = completed >= 0 ? source_->layer_z(static_cast<std::size_t>(completed)) : 0;
            if (!emit(completed, z, planner_->push_layer(std::move(layer)), stop)) {
                if (observer_.stopped) observer_.stopped();
                return;
            }
        }
        if (!emit(static_cast<int>(count), 0, planner_->finish(), stop)) {
            if (observer_.stopped) observer_.stopped();
            return;
        }
    } catch (const std::exception& e) {
        queue_->close();
        if (observer_.failed) observer_.failed(index, e.what());
        return;
    }
    queue_->close();
    if (observer_.finished) observer_.finished();
}

}  // namespace lamina
