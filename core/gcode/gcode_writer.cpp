// G-code generation for moves (see gcode_writer.hpp). Positions are kept as
// the rounded values actually written, and E is computed from those, so a
// reader of the file finds exactly the formula's amounts.
#include "core/gcode/gcode_writer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/gcode/line_rules.hpp"
#include "core/gcode/number_format.hpp"

namespace lamina {

namespace {

constexpr int kXyzDecimals = 3;
constexpr int kEDecimals = 5;

double round_to(double v, int decimals) {
    const double scale = std::pow(10.0, decimals);
    return std::round(v * scale) / scale;
}

}  // namespace

GcodeWriter::GcodeWriter(const PrintSettings& settings, Vec2 offset_xy)
    : settings_(settings),
      offset_(offset_xy),
      xy_speed_limit_mm_s_(std::min(settings.max_feedrate_x_mm_s, settings.max_feedrate_y_mm_s)) {
    state_.relative_e = settings.relative_e;
}

void GcodeWriter::emit(std::string line) {
    validate_gcode_line(line);
    track_line(state_, line);
    lines_.push_back(std::move(line));
}

void GcodeWriter::comment(const std::string& text) { emit(";" + text); }

void GcodeWriter::command(const std::string& line) { emit(line); }

std::vector<std::string> GcodeWriter::take_lines() {
    std::vector<std::string> out = std::move(lines_);
    lines_.clear();
    return out;
}

void GcodeWriter::set_e_mode() {
    emit("G90");
    emit(settings_.relative_e ? "M83" : "M82");
    emit("G92 E0");
    state_.retracted = false;
}

void GcodeWriter::reset_e() {
    if (!settings_.relative_e) emit("G92 E0");
}

std::string GcodeWriter::feed_word(double mm_min) {
    mm_min = std::round(mm_min);
    if (mm_min == state_.feed_mm_min) return "";
    return " F" + format_number(mm_min, 0);
}

std::string GcodeWriter::e_word(double delta) {
    if (settings_.relative_e) return " E" + format_number(round_to(delta, kEDecimals), kEDecimals);
    return " E" + format_number(round_to(state_.e + delta, kEDecimals), kEDecimals);
}

Vec2 GcodeWriter::rounded(Vec2 model_xy) const {
    Vec2 p = model_xy + offset_;
    return {round_to(p.x, kXyzDecimals), round_to(p.y, kXyzDecimals)};
}

std::string GcodeWriter::xy_words(Vec2 xy) const {
    if (xy.x < -1e-9 || xy.y < -1e-9 || xy.x > settings_.bed_x_mm + 1e-9 ||
        xy.y > settings_.bed_y_mm + 1e-9) {
        throw InputError("toolpath leaves the bed at X" + format_number(xy.x, kXyzDecimals) + " Y" +
                         format_number(xy.y, kXyzDecimals));
    }
    return " X" + format_number(xy.x, kXyzDecimals) + " Y" + format_number(xy.y, kXyzDecimals);
}

double GcodeWriter::filament_per_mm(double layer_height_mm) const {
    const double d = settings_.filament_diameter_mm;
    const double filament_area = std::numbers::pi * d * d / 4;
    return settings_.line_width_mm * layer_height_mm / filament_area * settings_.flow;
}

void GcodeWriter::retract() {
    if (state_.retracted || settings_.retract_length_mm <= 0) return;
    const double feed = std::min(settings_.retract_speed_mm_s, settings_.max_feedrate_e_mm_s) * 60;
    emit("G1" + e_word(-settings_.retract_length_mm) + feed_word(feed));
}

void GcodeWriter::unretract() {
    if (!state_.retracted) return;
    const double feed = std::min(settings_.retract_speed_mm_s, settings_.max_feedrate_e_mm_s) * 60;
    emit("G1" + e_word(settings_.retract_length_mm) + feed_word(feed));
    state_.retracted = false;
}

void GcodeWriter::move_to_z(double z_mm) {
    const double feed = settings_.max_feedrate_z_mm_s * 60;
    emit("G0 Z" + format_number(round_to(z_mm, kXyzDecimals), kXyzDecimals) + feed_word(feed));
}

void GcodeWriter::travel_to(Vec2 xy) {
    const Vec2 here = state_.position.xy();
    const double length = distance(here, xy);
    if (length < 1e-9) return;
    const double z = state_.position.z;
    const bool long_travel = length > settings_.retract_min_travel_mm;
    if (long_travel) retract();
    const bool hop = long_travel && settings_.z_hop_mm > 0 &&
                     z + settings_.z_hop_mm <= settings_.max_z_mm;
    if (hop) move_to_z(z + settings_.z_hop_mm);
    const double feed = std::min(settings_.travel_speed_mm_s, xy_speed_limit_mm_s_) * 60;
    emit("G0" + xy_words(xy) + feed_word(feed));
    if (hop) move_to_z(z);
}

void GcodeWriter::extrude(const toolpath::ExtrusionPath& path, double speed_mm_s,
                          double layer_height_mm) {
    if (path.points.size() < 2) return;
    std::vector<Vec2> points;
    points.reserve(path.points.size() + 1);
    for (Vec2 p : path.points) {
        Vec2 q = rounded(p);
        if (points.empty() || q != points.back()) points.push_back(q);
    }
    if (path.closed && points.size() > 1 && points.back() != points.front()) points.push_back(points.front());
    if (points.size() < 2) return;
    travel_to(points.front());
    unretract();
    const double per_mm = filament_per_mm(layer_height_mm);
    const double feed = std::min(speed_mm_s, xy_speed_limit_mm_s_) * 60;
    for (std::size_t i = 1; i < points.size(); ++i) {
        const double delta = distance(points[i - 1], points[i]) * per_mm;
        emit("G1" + xy_words(points[i]) + e_word(delta) + feed_word(feed));
    }
}

}  // namespace lamina
