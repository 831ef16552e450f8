// Tracking the machine state from G-code lines (see machine_state.hpp). Only
// the words the writer emits are understood; this is not a general G-code
// interpreter.
#include "core/gcode/machine_state.hpp"

#include <charconv>
#include <optional>

#include "core/gcode/line_rules.hpp"

namespace lamina {

namespace {

std::optional<double> word(std::string_view command, char letter) {
    for (std::size_t i = 0; i < command.size(); ++i) {
        if (command[i] != letter || (i > 0 && command[i - 1] != ' ')) continue;
        double value = 0;
        const char* begin = command.data() + i + 1;
        auto [ptr, ec] = std::from_chars(begin, command.data() + command.size(), value);
        if (ec == std::errc() && ptr != begin) return value;
    }
    return std::nullopt;
}

bool starts_with_code(std::string_view command, std::string_view code) {
    return command.substr(0, code.size()) == code &&
           (command.size() == code.size() || command[code.size()] == ' ');
}

}  // namespace

void track_line(MachineState& state, std::string_view line) {
    const std::string_view command = command_text(line);
    if (starts_with_code(command, "M82")) {
        state.relative_e = false;
    } else if (starts_with_code(command, "M83")) {
        state.relative_e = true;
    } else if (starts_with_code(command, "G92")) {
        if (auto e = word(command, 'E')) state.e = *e;
    } else if (starts_with_code(command, "G0") || starts_with_code(command, "G1")) {
        if (auto x = word(command, 'X')) state.position.x = *x;
        if (auto y = word(command, 'Y')) state.position.y = *y;
        if (auto z = word(command, 'Z')) state.position.z = *z;
        if (auto f = word(command, 'F')) state.feed_mm_min = *f;
        if (auto e = word(command, 'E')) {
            const double delta = state.relative_e ? *e : *e - state.e;
            state.e = state.relative_e ? state.e + *e : *e;
            const bool moves_xy = word(command, 'X') || word(command, 'Y');
            if (delta < 0 && !moves_xy) state.retracted = true;
            else if (delta > 0) state.retracted = false;
        }
    }
}

}  // namespace lamina
