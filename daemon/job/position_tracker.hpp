// Follows the G-code lines actually sent to the printer (not the ones the
// worker produced ahead) to know where the head is: the last X, Y, Z and
// feed rate of G0/G1 moves, and whether E is relative. The pause script
// parks from there and the resume script returns there. Event-loop thread.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace lamina {

struct HeadPosition {
    double x = 0, y = 0, z = 0;
    double feed_mm_min = 1200;
    bool known = false;        // a move with X/Y has been seen
    bool relative_xyz = false; // G91 in effect
    bool relative_e = false;   // M83 in effect
};

class PositionTracker {
public:
    void reset() { position_ = {}; }
    void observe(std::string_view line);
    const HeadPosition& position() const { return position_; }

private:
    HeadPosition position_;
};

struct ParkSettings {
    double park_x_mm = 0;
    double park_y_mm = 0;
    double lift_mm = 10;
    double travel_mm_min = 6000;
    double z_mm_min = 600;
};

// Lift, move to the park position; heaters stay on for the resume.
std::vector<std::string> pause_script(const HeadPosition& at, const ParkSettings& park);
// Back over the print at the lift height, down to z, restore the feed rate and E mode.
std::vector<std::string> resume_script(const HeadPosition& at, const ParkSettings& park);
// Lift, park, heaters and fan off, motors off.
std::vector<std::string> cancel_script(const HeadPosition& at, const ParkSettings& park);
// After a failure, without moving: heaters and fan off, motors off.
std::vector<std::string> safe_stop_script();

}  // namespace lamina
