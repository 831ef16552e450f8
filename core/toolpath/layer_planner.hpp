// One layer's toolpath: for every island of the layer, its walls, then its
// solid skin and sparse infill, in nearest-neighbour order; on the first layer
// the skirt or brim first. Touch features (points, lines, curves) have no
// area and produce nothing. Pure function; the streaming job
// (core/gcode/print_job.hpp) supplies the window of neighbouring layers.
#pragma once

#include "core/toolpath/region_ops.hpp"
#include "core/toolpath/skin.hpp"
#include "core/toolpath/toolpath.hpp"
#include "core/toolpath/toolpath_settings.hpp"

namespace lamina::toolpath {

// `position` is where the nozzle is before the layer; it is moved to where the
// layer's last path ends.
LayerToolpath plan_layer(int index, const Regions& regions, const SkinWindow& window,
                         const ToolpathSettings& settings, Vec2& position);

}  // namespace lamina::toolpath
