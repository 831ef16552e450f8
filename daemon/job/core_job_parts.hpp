// The real LayerSource and GcodePlanner: core/slice's LayerSlicer over a
// PatchIndex at the heights of layer_heights(), and core/gcode's streaming
// PrintJob. make_core_job() builds both from a loaded model and merged
// settings, on the thread that calls it (the event loop, for job.start: the
// patch index is built there so a bad model is answered at once with −32003);
// afterwards both belong to the slicing worker.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/gcode/print_job.hpp"
#include "core/gcode/print_settings.hpp"
#include "core/model/model.hpp"
#include "core/slice/layer_slicer.hpp"
#include "core/slice/patch_index.hpp"
#include "core/slice/slice_settings.hpp"
#include "daemon/job/layer_source.hpp"

namespace lamina {

class SlicerLayerSource : public LayerSource {
public:
    SlicerLayerSource(std::shared_ptr<const PatchIndex> index, SliceSettings settings);
    std::size_t layer_count() const override { return heights_.size(); }
    double layer_z(std::size_t index) const override { return heights_.at(index); }
    Layer slice(std::size_t index) override;

private:
    std::shared_ptr<const PatchIndex> index_;
    SliceSettings settings_;
    std::vector<double> heights_;
    LayerSlicer slicer_;
};

class PrintJobPlanner : public GcodePlanner {
public:
    PrintJobPlanner(const PrintSettings& settings, const Box3& model_bounds) : job_(settings, model_bounds) {}
    std::vector<std::string> start_gcode() override { return job_.start_gcode(); }
    std::vector<std::string> push_layer(Layer layer) override { return job_.push_layer(std::move(layer)); }
    std::vector<std::string> finish() override { return job_.finish(); }
    int layers_needed_ahead() const override { return job_.layers_needed_ahead(); }

private:
    PrintJob job_;
};

// The slicer's settings for a print: the layer height of the print settings
// and the given tolerance.
SliceSettings slice_settings_for(const PrintSettings& settings, double tolerance_mm);

struct CoreJobParts {
    std::shared_ptr<const PatchIndex> index;
    std::unique_ptr<LayerSource> source;
    std::unique_ptr<GcodePlanner> planner;
};

// Throws InputError for a model that cannot be sliced or does not fit.
CoreJobParts make_core_job(Model model, const PrintSettings& settings, double tolerance_mm);

}  // namespace lamina
