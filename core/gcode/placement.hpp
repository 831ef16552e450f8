// Where the model goes on the bed: centred in x and y, resting on the bed.
// Refuses, before any G-code, a model that does not fit the build volume
// (with its skirt or brim), saying the model's bounds and the volume.
#pragma once

#include "core/geometry/box.hpp"
#include "core/gcode/print_settings.hpp"

namespace lamina {

struct Placement {
    Vec2 offset_xy;        // added to the model's x, y
    double model_zmin = 0; // the model's lowest z: layer i is sliced at zmin + (i + ½)·h
    int layer_count = 0;   // layers from the bed to the top
};

Placement place_on_bed(const Box3& model_bounds, const PrintSettings& settings);

}  // namespace lamina
