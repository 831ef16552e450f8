// See core_job_parts.hpp.
#include "daemon/job/core_job_parts.hpp"

namespace lamina {

SlicerLayerSource::SlicerLayerSource(std::shared_ptr<const PatchIndex> index, SliceSettings settings)
    : index_(std::move(index)),
      settings_(settings),
      heights_(layer_heights(index_->bounds(), settings_)),
      slicer_(*index_, settings_) {}

Layer SlicerLayerSource::slice(std::size_t index) { return slicer_.slice(heights_.at(index)); }

SliceSettings slice_settings_for(const PrintSettings& settings, double tolerance_mm) {
    SliceSettings s;
    s.layer_height_mm = settings.layer_height_mm;
    s.tolerance_mm = tolerance_mm;
    return s;
}

CoreJobParts make_core_job(Model model, const PrintSettings& settings, double tolerance_mm) {
    SliceSettings slicing = slice_settings_for(settings, tolerance_mm);
    CoreJobParts parts;
    parts.index = std::make_shared<const PatchIndex>(PatchIndex::build(model, slicing));
    parts.planner = std::make_unique<PrintJobPlanner>(settings, parts.index->bounds());
    parts.source = std::make_unique<SlicerLayerSource>(parts.index, slicing);
    return parts;
}

}  // namespace lamina
