// What a job needs before it can slice, and how it gets it. Loading a model
// (parsing a big STEP file, building its patch index) can take seconds, so
// job.start does not do it on the event loop: it hands the slicing worker a
// JobPreparer, which the worker runs first, on its own thread. The result is
// a PreparedJob: the layer source and the planner the worker then uses, and
// the patch index the daemon keeps for job.layer. A preparer reports a model
// it cannot load by throwing (InputError, with the loader's message); the
// job then fails with that message.
#pragma once

#include <functional>
#include <memory>
#include <stop_token>

#include "core/slice/patch_index.hpp"
#include "daemon/job/layer_source.hpp"

namespace lamina {

struct PreparedJob {
    std::unique_ptr<LayerSource> source;
    std::unique_ptr<GcodePlanner> planner;
    std::shared_ptr<const PatchIndex> index;  // for job.layer; null when there is none (fakes)
};

// Runs on the worker thread; may check `stop` to give up early.
using JobPreparer = std::function<PreparedJob(std::stop_token stop)>;

// A preparer for parts that are already built (tests, and sources that need no loading).
inline JobPreparer ready_job(std::unique_ptr<LayerSource> source, std::unique_ptr<GcodePlanner> planner,
                             std::shared_ptr<const PatchIndex> index = nullptr) {
    auto parts = std::make_shared<PreparedJob>(PreparedJob{std::move(source), std::move(planner), std::move(index)});
    return [parts](std::stop_token) { return std::move(*parts); };
}

}  // namespace lamina
