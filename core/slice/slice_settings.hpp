// What the slicer is asked for: the manufacturing tolerance τ and the layer
// height h, in millimetres. Passed by value into every stage that needs them.
#pragma once

namespace lamina {

struct SliceSettings {
    double tolerance_mm = 0.02;     // τ: cell size, voxel half-height, contour accuracy
    double layer_height_mm = 0.2;   // h: distance between slicing planes
};

}  // namespace lamina
