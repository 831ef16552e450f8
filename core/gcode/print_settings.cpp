// The toolpath stage's view of the print settings (see print_settings.hpp).
#include "core/gcode/print_settings.hpp"

namespace lamina {

toolpath::ToolpathSettings toolpath_settings(const PrintSettings& s) {
    toolpath::ToolpathSettings t;
    t.line_width_mm = s.line_width_mm;
    t.wall_count = s.wall_count;
    t.top_layers = s.top_layers;
    t.bottom_layers = s.bottom_layers;
    t.infill_density = s.infill_density_percent / 100;
    t.infill_pattern = s.infill_pattern == "grid" ? toolpath::InfillPattern::grid
                                                  : toolpath::InfillPattern::rectilinear;
    t.infill_angle_deg = s.infill_angle_deg;
    t.skirt_loops = s.skirt_loops;
    t.skirt_distance_mm = s.skirt_distance_mm;
    t.brim_width_mm = s.brim_width_mm;
    return t;
}

}  // namespace lamina
