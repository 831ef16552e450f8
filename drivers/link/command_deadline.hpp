// How long the printer may take to acknowledge a command (PROTOCOL.md,
// "Timeouts"): ordinary commands 10 s, G28 180 s, G29 600 s, G4 its dwell +
// 10 s, M109/M190 unbounded while temperature reports keep arriving, M400
// until the moves finish (unbounded while the printer shows signs of life).
// Each budget restarts whenever the printer proves it is alive in the way
// that command allows (`busy:` for all). Pure; times are plain durations.
#pragma once

#include <chrono>
#include <string_view>

namespace lamina::link {

using Duration = std::chrono::steady_clock::duration;

struct DeadlineOptions {
    Duration ordinary = std::chrono::seconds(10);
    Duration homing = std::chrono::seconds(180);      // G28
    Duration leveling = std::chrono::seconds(600);    // G29
    Duration dwell_margin = std::chrono::seconds(10); // added to G4's own time
};

struct CommandDeadline {
    Duration budget{};
    // M109/M190: temperature reports restart the budget (heating may take
    // many minutes, but the printer reports while it heats).
    bool temperature_reports_extend = false;
    // M400: any report (temperature, busy) restarts it; the moves may take long.
    bool any_report_extends = false;
};

// The deadline for one command body ("G28 X", "G4 P500", "M109 S210" …).
CommandDeadline deadline_for(std::string_view command, const DeadlineOptions& options);

// "G28" of "G28 X Y"; "M109" of "M109 S210"; "" if the body has no G/M word.
std::string_view command_word(std::string_view command);

}  // namespace lamina::link
