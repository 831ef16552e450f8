// What the slicing worker pulls layers from and pushes them into, as two small
// interfaces so the worker can be tested with fakes and wired to the real
// slicer (PatchIndex + LayerSlicer) and planner (PrintJob) in
// core_job_parts.hpp. Both are used only on the worker thread once the job runs.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/slice/layer.hpp"

namespace lamina {

class LayerSource {
public:
    virtual ~LayerSource() = default;
    virtual std::size_t layer_count() const = 0;
    virtual double layer_z(std::size_t index) const = 0;
    // Slices layer `index` (0-based, increasing). Throws InputError on a model error.
    virtual Layer slice(std::size_t index) = 0;
};

class GcodePlanner {
public:
    virtual ~GcodePlanner() = default;
    virtual std::vector<std::string> start_gcode() = 0;
    // The G-code of every layer now complete; may be empty until enough
    // layers above are known (skins).
    virtual std::vector<std::string> push_layer(Layer layer) = 0;
    // The remaining layers and the end G-code.
    virtual std::vector<std::string> finish() = 0;
    // How many layers past a layer the planner must see before emitting it.
    virtual int layers_needed_ahead() const = 0;
};

}  // namespace lamina
