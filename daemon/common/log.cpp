// See log.hpp. Lines are built whole and written with one write(2) so that
// concurrent writers (and the journal) never see interleaved halves.
#include "daemon/common/log.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <mutex>

namespace lamina {

namespace {
std::atomic<LogLevel> current_level{LogLevel::info};
std::mutex write_mutex;

const char* colour_of(LogLevel level) {
    switch (level) {
        case LogLevel::debug: return "\033[2m";
        case LogLevel::info: return "\033[32m";
        case LogLevel::warning: return "\033[33m";
        case LogLevel::error: return "\033[31m";
    }
    return "";
}

// syslog priorities: 7 debug, 6 info, 4 warning, 3 error.
int syslog_priority(LogLevel level) {
    switch (level) {
        case LogLevel::debug: return 7;
        case LogLevel::info: return 6;
        case LogLevel::warning: return 4;
        case LogLevel::error: return 3;
    }
    return 6;
}

std::string clock_time() {
    auto now = std::chrono::system_clock::now();
    std::time_t seconds = std::chrono::system_clock::to_time_t(now);
    std::tm parts{};
    localtime_r(&seconds, &parts);
    char text[16];
    std::strftime(text, sizeof text, "%H:%M:%S", &parts);
    return text;
}
}  // namespace

std::optional<LogLevel> parse_log_level(std::string_view name) {
    if (name == "debug") return LogLevel::debug;
    if (name == "info") return LogLevel::info;
    if (name == "warning") return LogLevel::warning;
    if (name == "error") return LogLevel::error;
    return std::nullopt;
}

const char* to_string(LogLevel level) {
    switch (level) {
        case LogLevel::debug: return "debug";
        case LogLevel::info: return "info";
        case LogLevel::warning: return "warning";
        case LogLevel::error: return "error";
    }
    return "info";
}

void set_log_level(LogLevel level) { current_level = level; }
LogLevel log_level() { return current_level; }

std::string format_log_line(LogLevel level, std::string_view component, std::string_view message) {
    std::string line = to_string(level);
    line += ' ';
    line += component;
    line += ": ";
    for (char c : message) line += (c == '\n' || c == '\r') ? ' ' : c;  // one line per event
    return line;
}

void log_event(LogLevel level, std::string_view component, std::string_view message) {
    if (level < current_level.load()) return;
    static const bool terminal = isatty(STDERR_FILENO) == 1;
    static const bool journal = std::getenv("JOURNAL_STREAM") != nullptr;
    std::string line;
    if (journal) {
        line.append("<").append(std::to_string(syslog_priority(level))).append(">");
        line.append(format_log_line(level, component, message));
    } else if (terminal) {
        line.append(clock_time()).append(" ").append(colour_of(level)).append(to_string(level));
        line.append("\033[0m ").append(component).append(": ");
        std::string plain = format_log_line(level, component, message);
        line.append(plain, plain.find(": ") + 2);
    } else {
        line = format_log_line(level, component, message);
    }
    line += '\n';
    std::lock_guard lock(write_mutex);
    std::size_t written = 0;
    while (written < line.size()) {
        ssize_t n = ::write(STDERR_FILENO, line.data() + written, line.size() - written);
        if (n <= 0) return;
        written += static_cast<std::size_t>(n);
    }
}

}  // namespace lamina
