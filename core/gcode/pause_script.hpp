// What the daemon sends to pause a running print and to resume it: retract,
// lift by park_lift_mm (capped at the top of the volume), park the head at
// (park_x_mm, park_y_mm) and wait for the moves to finish; on resume, go
// back over the print, down to the exact height, unretract, and restore the
// E mode and E value the interrupted G-code expects. `at` is the machine
// state after the last line that was sent (track it with track_line).
#pragma once

#include <string>
#include <vector>

#include "core/gcode/machine_state.hpp"
#include "core/gcode/print_settings.hpp"

namespace lamina {

std::vector<std::string> pause_gcode(const PrintSettings& settings, const MachineState& at);
std::vector<std::string> resume_gcode(const PrintSettings& settings, const MachineState& at);

}  // namespace lamina
