// The setting key table and typed access to PrintSettings fields by key (see
// setting_keys.hpp).
#include "core/gcode/setting_keys.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace lamina {

namespace {

using S = PrintSettings;
constexpr unsigned P = from_printer, M = from_material, J = from_job;

std::vector<SettingKey> build_table() {
    return {
        {"bed_x_mm", &S::bed_x_mm, 10, 2000, P | J},
        {"bed_y_mm", &S::bed_y_mm, 10, 2000, P | J},
        {"max_z_mm", &S::max_z_mm, 10, 2000, P | J},
        {"nozzle_diameter_mm", &S::nozzle_diameter_mm, 0.1, 2, P | J},
        {"filament_diameter_mm", &S::filament_diameter_mm, 1, 3.5, P | M | J},
        {"baud", &S::baud, 9600, 2000000, P | J},
        {"flavour", &S::flavour, 0, 0, P, {"marlin"}},
        {"max_feedrate_x_mm_s", &S::max_feedrate_x_mm_s, 1, 2000, P | J},
        {"max_feedrate_y_mm_s", &S::max_feedrate_y_mm_s, 1, 2000, P | J},
        {"max_feedrate_z_mm_s", &S::max_feedrate_z_mm_s, 0.1, 500, P | J},
        {"max_feedrate_e_mm_s", &S::max_feedrate_e_mm_s, 0.1, 500, P | J},
        {"relative_e", &S::relative_e, 0, 0, P | J},
        {"start_gcode", &S::start_gcode, 0, 0, P},
        {"end_gcode", &S::end_gcode, 0, 0, P},
        {"park_x_mm", &S::park_x_mm, 0, 2000, P | J},
        {"park_y_mm", &S::park_y_mm, 0, 2000, P | J},
        {"park_lift_mm", &S::park_lift_mm, 0, 100, P | J},
        {"hotend_temp_c", &S::hotend_temp_c, 0, 320, M | J},
        {"first_layer_hotend_temp_c", &S::first_layer_hotend_temp_c, 0, 320, M | J},
        {"bed_temp_c", &S::bed_temp_c, 0, 130, M | J},
        {"first_layer_bed_temp_c", &S::first_layer_bed_temp_c, 0, 130, M | J},
        {"fan_percent", &S::fan_percent, 0, 100, M | J},
        {"fan_start_layer", &S::fan_start_layer, 0, 100, M | J},
        {"flow", &S::flow, 0.5, 1.5, M | J},
        {"retract_length_mm", &S::retract_length_mm, 0, 15, P | M | J},
        {"retract_speed_mm_s", &S::retract_speed_mm_s, 1, 150, P | M | J},
        {"retract_min_travel_mm", &S::retract_min_travel_mm, 0, 100, P | M | J},
        {"z_hop_mm", &S::z_hop_mm, 0, 5, P | M | J},
        {"layer_height_mm", &S::layer_height_mm, 0.04, 1.2, P | J},
        {"line_width_mm", &S::line_width_mm, 0.1, 2.5, P | J},
        {"wall_count", &S::wall_count, 0, 20, P | J},
        {"top_layers", &S::top_layers, 0, 50, P | J},
        {"bottom_layers", &S::bottom_layers, 0, 50, P | J},
        {"infill_density_percent", &S::infill_density_percent, 0, 100, P | J},
        {"infill_pattern", &S::infill_pattern, 0, 0, P | J, {"rectilinear", "grid"}},
        {"infill_angle_deg", &S::infill_angle_deg, -360, 360, P | J},
        {"outer_wall_speed_mm_s", &S::outer_wall_speed_mm_s, 1, 1000, P | M | J},
        {"inner_wall_speed_mm_s", &S::inner_wall_speed_mm_s, 1, 1000, P | M | J},
        {"skin_speed_mm_s", &S::skin_speed_mm_s, 1, 1000, P | M | J},
        {"infill_speed_mm_s", &S::infill_speed_mm_s, 1, 1000, P | M | J},
        {"first_layer_speed_mm_s", &S::first_layer_speed_mm_s, 1, 1000, P | M | J},
        {"travel_speed_mm_s", &S::travel_speed_mm_s, 1, 1000, P | J},
        {"skirt_loops", &S::skirt_loops, 0, 20, P | J},
        {"skirt_distance_mm", &S::skirt_distance_mm, 0, 50, P | J},
        {"brim_width_mm", &S::brim_width_mm, 0, 50, P | J},
    };
}

std::string quoted(std::string_view text) {
    std::string out;
    out.reserve(text.size() + 2);
    out.push_back('\'');
    out.append(text);
    out.push_back('\'');
    return out;
}

template <typename T>
bool parse_whole(std::string_view text, T& value) {
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end;
}

std::string format_range(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

}  // namespace

const std::vector<SettingKey>& setting_keys() {
    static const std::vector<SettingKey> table = build_table();
    return table;
}

const SettingKey* find_setting_key(std::string_view name) {
    const auto& table = setting_keys();
    auto found = std::find_if(table.begin(), table.end(),
                              [&](const SettingKey& k) { return name == k.name; });
    return found == table.end() ? nullptr : &*found;
}

void copy_setting(const SettingKey& key, const PrintSettings& from, PrintSettings& to) {
    std::visit([&](auto member) { to.*member = from.*member; }, key.field);
}

void check_setting_range(const SettingKey& key, double value, const std::string& what) {
    if (!std::isfinite(value) || value < key.min || value > key.max) {
        throw InputError(what + ": " + key.name + " must be between " + format_range(key.min) +
                         " and " + format_range(key.max));
    }
}

void set_setting_from_text(const SettingKey& key, std::string_view text, PrintSettings& settings,
                           const std::string& what) {
    if (auto d = std::get_if<double PrintSettings::*>(&key.field)) {
        double value = 0;
        if (!parse_whole(text, value)) throw InputError(what + ": " + key.name + " expects a number, got " + quoted(text));
        check_setting_range(key, value, what);
        settings.*(*d) = value;
    } else if (auto i = std::get_if<int PrintSettings::*>(&key.field)) {
        int value = 0;
        if (!parse_whole(text, value)) throw InputError(what + ": " + key.name + " expects an integer, got " + quoted(text));
        check_setting_range(key, value, what);
        settings.*(*i) = value;
    } else if (auto b = std::get_if<bool PrintSettings::*>(&key.field)) {
        if (text == "true" || text == "1") settings.*(*b) = true;
        else if (text == "false" || text == "0") settings.*(*b) = false;
        else throw InputError(what + ": " + key.name + " expects true or false, got " + quoted(text));
    } else if (auto s = std::get_if<std::string PrintSettings::*>(&key.field)) {
        if (!key.choices.empty() &&
            std::find(key.choices.begin(), key.choices.end(), text) == key.choices.end()) {
            std::string list;
            for (const std::string& c : key.choices) list += (list.empty() ? "" : ", ") + c;
            throw InputError(what + ": " + key.name + " must be one of " + list + ", got " + quoted(text));
        }
        settings.*(*s) = std::string(text);
    } else {
        throw InputError(what + ": " + key.name + " is a list of G-code lines and can only be set in a printer profile");
    }
}

}  // namespace lamina
