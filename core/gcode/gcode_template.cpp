// Placeholder expansion for start/end G-code templates (see gcode_template.hpp).
#include "core/gcode/gcode_template.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "core/error.hpp"
#include "core/gcode/number_format.hpp"

namespace lamina {

namespace {

struct Context {
    const PrintSettings& s;
    double park_z_mm;
};

using Getter = std::function<std::string(const Context&)>;

std::string num(double v) { return format_number(v, 3); }

const std::map<std::string, Getter>& getters() {
    static const std::map<std::string, Getter> table = {
        {"hotend_temp", [](const Context& c) { return num(c.s.hotend_temp_c); }},
        {"bed_temp", [](const Context& c) { return num(c.s.bed_temp_c); }},
        {"first_layer_hotend_temp", [](const Context& c) { return num(c.s.first_layer_hotend_temp_c); }},
        {"first_layer_bed_temp", [](const Context& c) { return num(c.s.first_layer_bed_temp_c); }},
        {"bed_x", [](const Context& c) { return num(c.s.bed_x_mm); }},
        {"bed_y", [](const Context& c) { return num(c.s.bed_y_mm); }},
        {"max_z", [](const Context& c) { return num(c.s.max_z_mm); }},
        {"park_x", [](const Context& c) { return num(c.s.park_x_mm); }},
        {"park_y", [](const Context& c) { return num(c.s.park_y_mm); }},
        {"park_z", [](const Context& c) { return num(c.park_z_mm); }},
        {"park_lift", [](const Context& c) { return num(c.s.park_lift_mm); }},
        {"nozzle_diameter", [](const Context& c) { return num(c.s.nozzle_diameter_mm); }},
        {"filament_diameter", [](const Context& c) { return num(c.s.filament_diameter_mm); }},
        {"layer_height", [](const Context& c) { return num(c.s.layer_height_mm); }},
        {"fan_speed", [](const Context& c) { return num(std::round(c.s.fan_percent * 2.55)); }},
        {"travel_feed", [](const Context& c) { return num(std::round(c.s.travel_speed_mm_s * 60)); }},
        {"z_feed", [](const Context& c) { return num(std::round(c.s.max_feedrate_z_mm_s * 60)); }},
        {"retract_length", [](const Context& c) { return format_number(c.s.retract_length_mm, 5); }},
        {"retract_feed", [](const Context& c) { return num(std::round(c.s.retract_speed_mm_s * 60)); }},
        {"printer", [](const Context& c) { return c.s.printer_name; }},
        {"material", [](const Context& c) { return c.s.material_name; }},
    };
    return table;
}

// Calls `on_text` for literal pieces and `on_name` for each placeholder.
template <typename Text, typename Name>
void scan_line(const std::string& line, const std::string& where, Text on_text, Name on_name) {
    std::size_t pos = 0;
    while (pos < line.size()) {
        std::size_t open = line.find_first_of("{}", pos);
        if (open == std::string::npos) {
            on_text(line.substr(pos));
            return;
        }
        if (line[open] == '}') throw InputError(where + ": '}' without '{' in '" + line + "'");
        std::size_t close = line.find_first_of("{}", open + 1);
        if (close == std::string::npos || line[close] == '{') {
            throw InputError(where + ": unclosed placeholder in '" + line + "'");
        }
        on_text(line.substr(pos, open - pos));
        std::string name = line.substr(open + 1, close - open - 1);
        if (getters().count(name) == 0) {
            throw InputError(where + ": unknown placeholder {" + name + "} in '" + line + "'");
        }
        on_name(name);
        pos = close + 1;
    }
}

std::string line_label(const std::string& what, std::size_t index) {
    return what + " line " + std::to_string(index + 1);
}

}  // namespace

void check_template(const std::vector<std::string>& lines, const std::string& what) {
    for (std::size_t i = 0; i < lines.size(); ++i) {
        scan_line(lines[i], line_label(what, i), [](const std::string&) {}, [](const std::string&) {});
    }
}

std::vector<std::string> expand_template(const std::vector<std::string>& lines,
                                         const PrintSettings& settings, double park_z_mm,
                                         const std::string& what) {
    const Context context{settings, park_z_mm};
    std::vector<std::string> out;
    out.reserve(lines.size());
    for (std::size_t i = 0; i < lines.size(); ++i) {
        std::string expanded;
        scan_line(lines[i], line_label(what, i), [&](const std::string& t) { expanded += t; },
                  [&](const std::string& name) { expanded += getters().at(name)(context); });
        out.push_back(std::move(expanded));
    }
    return out;
}

const std::vector<std::string>& template_placeholders() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> list;
        for (const auto& entry : getters()) list.push_back(entry.first);
        return list;
    }();
    return names;
}

}  // namespace lamina
