// Every setting a print job uses, typed and with units in the names: the
// printer (bed, nozzle, filament, feed-rate limits, start/end templates), the
// material (temperatures, fan, flow, retraction) and the process (layer
// height, walls, infill, speeds, skirt). The values here are the built-in
// defaults; profiles and job overrides replace them key by key
// (core/gcode/profile.hpp, core/gcode/setting_keys.hpp).
#pragma once

#include <string>
#include <vector>

#include "core/toolpath/toolpath_settings.hpp"

namespace lamina {

struct PrintSettings {
    std::string printer_name = "default";
    std::string material_name = "default";

    // Printer.
    double bed_x_mm = 200;
    double bed_y_mm = 200;
    double max_z_mm = 200;
    double nozzle_diameter_mm = 0.4;
    double filament_diameter_mm = 1.75;
    int baud = 115200;
    std::string flavour = "marlin";
    double max_feedrate_x_mm_s = 200;
    double max_feedrate_y_mm_s = 200;
    double max_feedrate_z_mm_s = 10;
    double max_feedrate_e_mm_s = 60;
    bool relative_e = false;
    std::vector<std::string> start_gcode;  // templates with {placeholders}
    std::vector<std::string> end_gcode;
    double park_x_mm = 0;      // where the head waits during a pause
    double park_y_mm = 0;
    double park_lift_mm = 10;  // raised this much above the print on pause and at the end

    // Material.
    double hotend_temp_c = 205;
    double first_layer_hotend_temp_c = 210;
    double bed_temp_c = 60;
    double first_layer_bed_temp_c = 60;
    double fan_percent = 100;
    int fan_start_layer = 1;  // layer index at which the part fan comes on
    double flow = 1.0;        // extrusion multiplier

    // Retraction and travel.
    double retract_length_mm = 0.8;
    double retract_speed_mm_s = 35;
    double retract_min_travel_mm = 1.5;  // shorter travels are not retracted
    double z_hop_mm = 0;

    // Process.
    double layer_height_mm = 0.2;
    double line_width_mm = 0.45;
    int wall_count = 2;
    int top_layers = 4;
    int bottom_layers = 4;
    double infill_density_percent = 20;
    std::string infill_pattern = "rectilinear";  // or "grid"
    double infill_angle_deg = 45;
    double outer_wall_speed_mm_s = 30;
    double inner_wall_speed_mm_s = 45;
    double skin_speed_mm_s = 40;
    double infill_speed_mm_s = 60;
    double first_layer_speed_mm_s = 20;
    double travel_speed_mm_s = 150;
    int skirt_loops = 2;
    double skirt_distance_mm = 5;
    double brim_width_mm = 0;
};

// The toolpath stage's view of the settings.
toolpath::ToolpathSettings toolpath_settings(const PrintSettings& settings);

}  // namespace lamina
