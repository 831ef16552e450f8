// A whole print as a stream: the caller (the daemon's slicing worker, or
// `lamina slice -o`) feeds it one sliced Layer at a time, bottom up, and
// streams what comes out. The job keeps only a window of layer regions (the
// k layers below and above that decide the solid skins), never the whole
// model. Layers arrive in the model's own coordinates, sliced at
// z = zmin + (i + ½)·h; layer i is printed at Z = (i + 1)·h above the bed,
// centred on the bed. Every returned line is already validated against the
// PROTOCOL framing rules; comment lines start with ';'.
//
// Runs on whichever thread owns it (the slicing worker); not shared.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "core/geometry/box.hpp"
#include "core/gcode/gcode_writer.hpp"
#include "core/gcode/placement.hpp"
#include "core/gcode/print_settings.hpp"
#include "core/slice/layer.hpp"
#include "core/toolpath/region_ops.hpp"
#include "core/toolpath/toolpath_settings.hpp"

namespace lamina {

class PrintJob {
public:
    // Throws InputError if the settings are inconsistent or the model does
    // not fit the build volume (before any G-code exists).
    PrintJob(const PrintSettings& settings, const Box3& model_bounds);

    std::vector<std::string> start_gcode();
    // G-code of every layer now complete (may be empty until enough layers
    // are in). Layers must come in order, one per layer height; a layer off
    // the layer grid or out of order is an InputError.
    std::vector<std::string> push_layer(Layer layer);
    // The remaining layers and the end G-code.
    std::vector<std::string> finish();
    // How many layers past the one being emitted the job needs to have seen.
    int layers_needed_ahead() const;

    int layer_count() const { return placement_.layer_count; }
    const Placement& placement() const { return placement_; }
    // The machine state after the last line returned (for a pause script).
    const MachineState& state() const { return writer_.state(); }

private:
    int layer_index_of(double z) const;
    void emit_front_layer();
    void emit_layer_header(int index);
    double speed_for(toolpath::PathRole role, int index) const;

    PrintSettings settings_;
    toolpath::ToolpathSettings toolpath_;
    Placement placement_;
    GcodeWriter writer_;
    std::deque<toolpath::Regions> pending_;  // layers seen but not yet emitted, oldest first
    std::deque<toolpath::Regions> below_;    // emitted layers, most recent first (≤ bottom_layers)
    int next_input_ = 0;
    int next_output_ = 0;
    Vec2 nozzle_{};  // in model coordinates, for path ordering
    bool started_ = false;
    bool finished_ = false;
};

}  // namespace lamina
