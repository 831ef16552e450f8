// One SVG picture of one layer, for a person debugging the slicer: the
// material regions filled (holes left open), outer rings and holes stroked in
// different styles, planar regions hatched, every touch feature drawn and
// labelled ("point touch (material below)"), the layer's warnings, and — when
// the diagnostics are given — the named cells of the sparse grid coloured per
// state as the seed paper's figures do, with a legend. The picture is scaled
// from the layer's bounds; its title gives z and τ. Pure function; any thread.
#pragma once

#include <string>

#include "core/slice/layer.hpp"
#include "core/slice/slice_diagnostics.hpp"

namespace lamina {

struct SvgOptions {
    double tolerance_mm = 0;   // τ, shown in the title (0: not shown)
    std::string title;         // e.g. the model's file name; z and τ are added
    double margin_mm = 1;      // space around the drawn geometry, in model millimetres
    double width_px = 900;     // width of the picture; the height follows
    bool show_cells = true;    // draw the cells when diagnostics are passed
};

std::string layer_to_svg(const Layer& layer, const SvgOptions& options,
                         const SliceDiagnostics* cells = nullptr);

// The colour a cell state is drawn in (also used by the legend), "#rrggbb".
const char* cell_colour(CellState state);

}  // namespace lamina
