// The state of the printer as the G-code so far leaves it: position, the E
// axis value and mode, whether the filament is retracted, the feed rate.
// The writer keeps one while it generates; the daemon can keep one by feeding
// it every line it streams (track_line), so a pause can park the head and
// come back to exactly where the print stopped (core/gcode/pause_script.hpp).
#pragma once

#include <string_view>

#include "core/geometry/vec.hpp"

namespace lamina {

struct MachineState {
    Vec3 position;             // machine coordinates, mm
    double e = 0;              // the E axis value (absolute mode) in mm of filament
    bool relative_e = false;   // M83 in effect
    bool retracted = false;    // the last E move pulled filament back
    double feed_mm_min = 0;
};

// Updates `state` from one G-code line (G0/G1 X Y Z E F, G92 E, M82/M83);
// other lines and comments leave it unchanged.
void track_line(MachineState& state, std::string_view line);

}  // namespace lamina
