// Start and end G-code templates: lines with {placeholders} replaced by
// setting values: {hotend_temp} {bed_temp} {first_layer_hotend_temp}
// {first_layer_bed_temp} {bed_x} {bed_y} {max_z} {park_x} {park_y} {park_z}
// {park_lift} {nozzle_diameter} {filament_diameter} {layer_height} {fan_speed}
// {travel_feed} {z_feed} {retract_length} {retract_feed} {printer} {material}.
// An unknown or unclosed placeholder is an InputError naming the line.
#pragma once

#include <string>
#include <vector>

#include "core/gcode/print_settings.hpp"

namespace lamina {

// Throws for an unknown or malformed placeholder in any line; `what` names
// the template ("printer 'x.json' start_gcode").
void check_template(const std::vector<std::string>& lines, const std::string& what);

// Expands the placeholders. `park_z_mm` is the height {park_z} stands for (the
// end of the print, or the pause position, lifted by park_lift_mm, capped at max_z_mm).
std::vector<std::string> expand_template(const std::vector<std::string>& lines,
                                         const PrintSettings& settings, double park_z_mm,
                                         const std::string& what);

const std::vector<std::string>& template_placeholders();

}  // namespace lamina
