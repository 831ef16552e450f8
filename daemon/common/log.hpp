// One line per event on standard error, for the systemd journal or a terminal.
// Each line is "LEVEL component: message". When stderr is a terminal the level
// is coloured and a time is shown; otherwise no ANSI codes are written, and
// under systemd (JOURNAL_STREAM set) each line starts with the syslog priority
// prefix "<N>" so the journal records the level. Safe to call from any thread
// (a mutex keeps lines whole), though in laminad only the event loop logs.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace lamina {

enum class LogLevel { debug, info, warning, error };

// "debug", "info", "warning", "error" (or nullopt for anything else).
std::optional<LogLevel> parse_log_level(std::string_view name);
const char* to_string(LogLevel level);

// Events below this level are dropped. Default: info.
void set_log_level(LogLevel level);
LogLevel log_level();

void log_event(LogLevel level, std::string_view component, std::string_view message);

inline void log_debug(std::string_view component, std::string_view message) {
    log_event(LogLevel::debug, component, message);
}
inline void log_info(std::string_view component, std::string_view message) {
    log_event(LogLevel::info, component, message);
}
inline void log_warning(std::string_view component, std::string_view message) {
    log_event(LogLevel::warning, component, message);
}
inline void log_error(std::string_view component, std::string_view message) {
    log_event(LogLevel::error, component, message);
}

// The text of one log line without colour or journal prefix (for tests and
// for the `log` notification topic).
std::string format_log_line(LogLevel level, std::string_view component, std::string_view message);

}  // namespace lamina
