// See position_tracker.hpp.
#include "daemon/job/position_tracker.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace lamina {

namespace {
// The number after `letter` in a G-code line ("G1 X10.5 Y3" → X: 10.5).
bool word(std::string_view line, char letter, double& value) {
    for (std::size_t i = 0; i < line.size(); ++i) {
        if (line[i] != letter || (i > 0 && line[i - 1] != ' ')) continue;
        std::string number(line.substr(i + 1, line.find(' ', i + 1) - i - 1));
        char* end = nullptr;
        double v = std::strtod(number.c_str(), &end);
        if (end == number.c_str()) return false;
        value = v;
        return true;
    }
    return false;
}

std::string fmt(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", std::abs(v) < 5e-4 ? 0.0 : v);
    std::string s = text;
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
}

std::string command_of(std::string_view line) {
    std::size_t end = line.find(' ');
    return std::string(line.substr(0, end));
}

void lift_and_park(std::vector<std::string>& out, const HeadPosition& at, const ParkSettings& park) {
    out.push_back("G91");
    out.push_back("G1 Z" + fmt(park.lift_mm) + " F" + fmt(park.z_mm_min));
    out.push_back("G90");
    if (at.relative_e) out.push_back("M83");
    out.push_back("G1 X" + fmt(park.park_x_mm) + " Y" + fmt(park.park_y_mm) + " F" + fmt(park.travel_mm_min));
}
}  // namespace

void PositionTracker::observe(std::string_view line) {
    std::string command = command_of(line);
    if (command == "G90") position_.relative_xyz = false;
    else if (command == "G91") position_.relative_xyz = true;
    else if (command == "M82") position_.relative_e = false;
    else if (command == "M83") position_.relative_e = true;
    else if (command == "G28") {
        position_.x = position_.y = position_.z = 0;
    } else if (command == "G0" || command == "G1") {
        double v = 0;
        auto apply = [&](char letter, double& axis) {
            if (!word(line, letter, v)) return false;
            axis = position_.relative_xyz ? axis + v : v;
            return true;
        };
        bool x = apply('X', position_.x);
        bool y = apply('Y', position_.y);
        apply('Z', position_.z);
        if (word(line, 'F', v)) position_.feed_mm_min = v;
        if (x || y) position_.known = true;
    }
}

std::vector<std::string> pause_script(const HeadPosition& at, const ParkSettings& park) {
    std::vector<std::string> out{"M400"};
    lift_and_park(out, at, park);
    return out;
}

std::vector<std::string> resume_script(const HeadPosition& at, const ParkSettings& park) {
    std::vector<std::string> out;
    if (at.known)
        out.push_back("G1 X" + fmt(at.x) + " Y" + fmt(at.y) + " F" + fmt(park.travel_mm_min));
    out.push_back("G1 Z" + fmt(at.z) + " F" + fmt(park.z_mm_min));
    out.push_back("G1 F" + fmt(at.feed_mm_min));
    return out;
}

std::vector<std::string> cancel_script(const HeadPosition& at, const ParkSettings& park) {
    std::vector<std::string> out{"M400"};
    lift_and_park(out, at, park);
    for (const char* line : {"M104 S0", "M140 S0", "M107", "M84"}) out.emplace_back(line);
    return out;
}

std::vector<std::string> safe_stop_script() { return {"M104 S0", "M140 S0", "M107", "M84"}; }

}  // namespace lamina
