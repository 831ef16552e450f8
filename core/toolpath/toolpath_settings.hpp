// The settings the toolpath stage needs, in millimetres and counts. Filled
// from the merged print settings by the G-code stage (core/gcode/profile.hpp);
// passed by value.
#pragma once

namespace lamina::toolpath {

enum class InfillPattern { rectilinear, grid };

struct ToolpathSettings {
    double line_width_mm = 0.45;
    int wall_count = 2;
    int top_layers = 4;      // solid layers under every upward-facing surface
    int bottom_layers = 4;   // solid layers over every downward-facing surface
    double infill_density = 0.2;  // 0 … 1
    InfillPattern infill_pattern = InfillPattern::rectilinear;
    double infill_angle_deg = 45;  // alternates with +90° layer by layer
    int skirt_loops = 2;
    double skirt_distance_mm = 5;
    double brim_width_mm = 0;  // > 0: a brim attached to the part instead of a skirt
    double path_tolerance_mm = 0.01;  // loops are simplified within this distance
};

}  // namespace lamina::toolpath
