// Pause and resume scripts (see pause_script.hpp). The E moves are done in
// relative mode (M83) so they work whatever mode the print uses; resume puts
// the print's own mode back and, for absolute E, the E value with G92.
#include "core/gcode/pause_script.hpp"

#include <algorithm>
#include <cmath>

#include "core/gcode/line_rules.hpp"
#include "core/gcode/number_format.hpp"

namespace lamina {

namespace {

std::string mm(double v) { return format_number(v, 3); }
std::string feed(double mm_s) { return format_number(std::round(mm_s * 60), 0); }

std::vector<std::string> validated(std::vector<std::string> lines) {
    for (const std::string& line : lines) validate_gcode_line(line);
    return lines;
}

double retract_feed(const PrintSettings& s) { return std::min(s.retract_speed_mm_s, s.max_feedrate_e_mm_s); }

}  // namespace

std::vector<std::string> pause_gcode(const PrintSettings& s, const MachineState& at) {
    const double park_z = std::min(s.max_z_mm, at.position.z + s.park_lift_mm);
    std::vector<std::string> lines{";PAUSE", "M83"};
    if (!at.retracted && s.retract_length_mm > 0) {
        lines.push_back("G1 E-" + format_number(s.retract_length_mm, 5) + " F" + feed(retract_feed(s)));
    }
    lines.push_back("G0 Z" + mm(park_z) + " F" + feed(s.max_feedrate_z_mm_s));
    lines.push_back("G0 X" + mm(s.park_x_mm) + " Y" + mm(s.park_y_mm) + " F" + feed(s.travel_speed_mm_s));
    lines.push_back("M400");
    return validated(std::move(lines));
}

std::vector<std::string> resume_gcode(const PrintSettings& s, const MachineState& at) {
    std::vector<std::string> lines{";RESUME"};
    lines.push_back("G0 X" + mm(at.position.x) + " Y" + mm(at.position.y) + " F" + feed(s.travel_speed_mm_s));
    lines.push_back("G0 Z" + mm(at.position.z) + " F" + feed(s.max_feedrate_z_mm_s));
    lines.push_back("M83");
    if (!at.retracted && s.retract_length_mm > 0) {
        lines.push_back("G1 E" + format_number(s.retract_length_mm, 5) + " F" + feed(retract_feed(s)));
    }
    if (!at.relative_e) {
        lines.push_back("M82");
        lines.push_back("G92 E" + format_number(at.e, 5));
    }
    if (at.feed_mm_min > 0) lines.push_back("G1 F" + format_number(at.feed_mm_min, 0));
    return validated(std::move(lines));
}

}  // namespace lamina
