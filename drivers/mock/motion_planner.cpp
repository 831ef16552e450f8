// The planner's queue and the motion-time model (see motion_planner.hpp).
#include "drivers/mock/motion_planner.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace lamina {

bool GcodeWords::has(char letter) const {
    return present[letter - 'A'];
}

double GcodeWords::get(char letter, double fallback) const {
    return present[letter - 'A'] ? values[letter - 'A'] : fallback;
}

GcodeWords parse_words(const std::string& command) {
    GcodeWords words;
    std::size_t pos = command.find(' ');
    while (pos != std::string::npos && pos < command.size()) {
        while (pos < command.size() && command[pos] == ' ') ++pos;
        if (pos >= command.size()) break;
        char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(command[pos])));
        char* end = nullptr;
        double value = std::strtod(command.c_str() + pos + 1, &end);
        if (letter >= 'A' && letter <= 'Z') {
            words.present[letter - 'A'] = true;
            words.values[letter - 'A'] = std::isfinite(value) ? value : 0;
        }
        pos = command.find(' ', pos);
    }
    return words;
}

MotionPlanner::MotionPlanner(int capacity) : capacity_(std::max(1, capacity)) {}

void MotionPlanner::advance(double now) {
    while (!end_times_.empty() && end_times_.front() <= now) end_times_.pop_front();
}

double MotionPlanner::next_slot_time() const {
    return end_times_.empty() ? 0 : end_times_.front();
}
double MotionPlanner::drain_time() const {
    return end_times_.empty() ? 0 : end_times_.back();
}

double MotionPlanner::add_move(const GcodeWords& words, double now) {
    if (words.has('F') && words.get('F', 0) > 0) feed_rate_ = words.get('F', feed_rate_);
    AxisPosition target = position_;
    auto axis = [&](char letter, double current, bool absolute) {
        if (!words.has(letter)) return current;
        return absolute ? words.get(letter, 0) : current + words.get(letter, 0);
    };
    target.x = axis('X', position_.x, absolute_xyz_);
    target.y = axis('Y', position_.y, absolute_xyz_);
    target.z = axis('Z', position_.z, absolute_xyz_);
    target.e = axis('E', position_.e, absolute_e_);
    const double dx = target.x - position_.x, dy = target.y - position_.y,
                 dz = target.z - position_.z;
    double distance = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (distance < 1e-9) distance = std::abs(target.e - position_.e);  // extrude-only move
    position_ = target;
    if (distance < 1e-9) return 0;
    const double duration = distance / (feed_rate_ / 60.0);
    advance(now);
    if (any_move_ && end_times_.empty() && now > last_end_) ++underruns_;
    const double start = std::max(now, last_end_);
    last_end_ = start + duration;
    end_times_.push_back(last_end_);
    any_move_ = true;
    return duration;
}

void MotionPlanner::set_position(const GcodeWords& words) {
    if (words.has('X')) position_.x = words.get('X', 0);
    if (words.has('Y')) position_.y = words.get('Y', 0);
    if (words.has('Z')) position_.z = words.get('Z', 0);
    if (words.has('E')) position_.e = words.get('E', 0);
}

void MotionPlanner::home() {
    position_.x = position_.y = position_.z = 0;
    any_move_ = false;  // a pause after homing is not a starved planner
}

}  // namespace lamina
