// Per-command deadlines (see command_deadline.hpp).
#include "drivers/link/command_deadline.hpp"

#include <charconv>

namespace lamina::link {

namespace {

// The numeric value of parameter `letter` ("P500" → 500), or a negative number.
double parameter(std::string_view command, char letter) {
    std::size_t pos = 0;
    while ((pos = command.find(' ', pos)) != std::string_view::npos) {
        ++pos;
        if (pos < command.size() && command[pos] == letter) {
            double value = 0;
            const char* begin = command.data() + pos + 1;
            auto [ptr, ec] = std::from_chars(begin, command.data() + command.size(), value);
            if (ec == std::errc() && ptr != begin) return value;
        }
    }
    return -1;
}

}  // namespace

std::string_view command_word(std::string_view command) {
    const std::string_view word = command.substr(0, command.find(' '));
    if (word.size() < 2 || (word[0] != 'G' && word[0] != 'M' && word[0] != 'T')) return {};
    return word;
}

CommandDeadline deadline_for(std::string_view command, const DeadlineOptions& options) {
    const std::string_view word = command_word(command);
    CommandDeadline deadline{options.ordinary};
    if (word == "G28") {
        deadline.budget = options.homing;
    } else if (word == "G29") {
        deadline.budget = options.leveling;
    } else if (word == "G4") {
        // G4 P<milliseconds> or S<seconds>.
        double seconds = 0;
        if (const double p = parameter(command, 'P'); p >= 0) seconds = p / 1000.0;
        if (const double s = parameter(command, 'S'); s >= 0) seconds = s;
        deadline.budget = options.dwell_margin +
                          std::chrono::duration_cast<Duration>(std::chrono::duration<double>(seconds));
    } else if (word == "M109" || word == "M190" || word == "M191") {
        deadline.temperature_reports_extend = true;
    } else if (word == "M400") {
        deadline.any_report_extends = true;
    }
    return deadline;
}

}  // namespace lamina::link
