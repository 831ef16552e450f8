// MarlinFirmware, execution side: one command at a time from the front of
// the ring, as GCodeQueue::advance() and process_parsed_command() do. A
// command either completes at once (ok) or waits — for a planner slot (G0/G1),
// an empty planner (M400, G28, G4), a time (G4, G28), or a heater (M109,
// M190, with a temperature line every second) — and Marlin's busy keepalive
// runs while it waits. See marlin_firmware.hpp.
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>

#include "drivers/mock/marlin_firmware.hpp"

namespace lamina {

namespace {

// "g01 x1" → "G1"; "M104.1" → "M104.1"; "T0" → "T0".
std::string command_word(const std::string& text) {
    if (text.empty()) return {};
    const char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
    char* end = nullptr;
    const long number = std::strtol(text.c_str() + 1, &end, 10);
    if (end == text.c_str() + 1) return std::string(1, letter);
    std::string word(1, letter);
    word += std::to_string(number);
    if (*end == '.' && std::isdigit(static_cast<unsigned char>(end[1]))) {
        word += '.';
        word += end[1];
    }
    return word;
}

// Commands a stock Marlin build accepts that change nothing the mock models.
const std::set<std::string>& harmless_commands() {
    static const std::set<std::string> words = {
        "G21",  "M17",  "M18",  "M84",  "M117", "M118", "M201", "M203", "M204",  "M205", "M220",
        "M221", "M300", "M302", "M420", "M500", "M501", "M503", "M900", "M75",   "M76",  "M77",
        "M106", "M107", "M73",  "T0",   "M108", "M410", "M31",  "M42",  "M140.1"};
    return words;
}

}  // namespace

// " T:… B:… @:… B@:…" plus `suffix` (built with += : GCC 12 misreports
// `" " + std::string` under -Wrestrict).
std::string temperature_line(const Heaters& heaters, const char* suffix) {
    std::string line = " ";
    line += heaters.report();
    line += suffix;
    return line;
}

void MarlinFirmware::begin_next(double now) {
    QueuedCommand& command = ring_.front();
    if (command.n && line_fault_fires(config_.faults.fatal_at, *command.n, fatal_done_, "fatal")) {
        send("Error:Thermal Runaway, system stopped! Heater_ID: 0");
        return kill(now);
    }
    events_.log(MockLogEntry{command.n, command.text, now, "", -1});
    Execution execution;
    execution.command = command;
    execution.word = command_word(command.text);
    execution.next_keepalive = now + keepalive_interval_s * config_.report_interval_scale;
    if (line_dice_.chance(config_.faults.busy)) {
        log_fault("busy", command.n ? *command.n : last_n_);
        execution.busy_until = now + busy_fault_s;
    }
    executing_ = std::move(execution);
    begin_command(*executing_, now);
}

void MarlinFirmware::begin_command(Execution& e, double now) {
    const std::string& w = e.word;
    const GcodeWords words = parse_words(e.command.text);
    if (w == "G0" || w == "G1") {
        e.wait = Wait::planner_slot;
    } else if (w == "G28") {
        e.wait = Wait::until_time;
        e.duration = homing_time_s;
    } else if (w == "G4") {
        e.wait = Wait::until_time;
        e.duration = words.get('P', 0) / 1000.0 + words.get('S', 0);
    } else if (w == "M400") {
        e.wait = Wait::planner_empty;
    } else if (w == "M109" || w == "M190") {
        Heater& heater = w == "M109" ? heaters_.hotend : heaters_.bed;
        if (words.has('S') || words.has('R')) heater.target = words.get('S', words.get('R', 0));
        e.heater = &heater;
        e.heating_only = words.has('S');
        e.wait = Wait::heater;
        e.next_report = now + 1.0;
    } else if (w == "G90" || w == "G91") {
        planner_.set_absolute_xyz(w == "G90");
        planner_.set_absolute_e(w == "G90");
    } else if (w == "M82" || w == "M83") {
        planner_.set_absolute_e(w == "M82");
    } else if (w == "G92") {
        planner_.set_position(words);
    } else if (w == "M104") {
        heaters_.hotend.target = words.get('S', 0);
    } else if (w == "M140") {
        heaters_.bed.target = words.get('S', 0);
    } else if (w == "M105") {
        e.send_ok = false;
        send_ok("ok " + heaters_.report(), e.command.n);
    } else if (w == "M155") {
        autoreport_interval_ = std::max(0.0, words.get('S', 0)) * config_.report_interval_scale;
        next_autoreport_ = now + autoreport_interval_;
    } else if (w == "M110") {
        if (words.has('N')) last_n_ = static_cast<long long>(words.get('N', 0));
    } else if (w == "M114") {
        const AxisPosition& p = planner_.position();
        char text[160];
        std::snprintf(text, sizeof text, "X:%.2f Y:%.2f Z:%.2f E:%.2f Count X:%ld Y:%ld Z:%ld", p.x,
                      p.y, p.z, p.e, std::lround(p.x * 80), std::lround(p.y * 80),
                      std::lround(p.z * 400));
        send(text);
    } else if (w == "M115") {
        send_firmware_info();
    } else if (w == "M112") {
        return kill(now);
    } else if (!e.command.text.empty() && !harmless_commands().count(w)) {
        send("echo:Unknown command: \"" + e.command.text + "\"");
    }
}

bool MarlinFirmware::try_finish(Execution& e, double now) {
    if (now < e.busy_until) return false;
    if (e.wait != Wait::none && e.wait != Wait::planner_slot) planner_.expect_pause();
    switch (e.wait) {
        case Wait::none:
            return true;
        case Wait::planner_slot:
            if (planner_.full()) return false;
            planner_.add_move(parse_words(e.command.text), now);
            return true;
        case Wait::planner_empty:
            return planner_.empty();
        case Wait::until_time:
            if (e.until < 0) {
                if (!planner_.empty()) return false;
                e.until = now + e.duration;
                if (e.word == "G28") planner_.home();
            }
            return now >= e.until;
        case Wait::heater:
            if (e.heater->reached(e.heating_only) || e.heater->target <= 0) return true;
            if (now >= e.next_report) {
                send(temperature_line(heaters_, " W:?"));
                e.next_report += 1.0;
            }
            return false;
    }
    return true;
}

void MarlinFirmware::finish(double now) {
    Execution done = std::move(*executing_);
    executing_.reset();
    last_activity_ = now;
    if (done.send_ok) {
        std::string ok = "ok";
        if (config_.advanced_ok) {
            if (done.command.n) ok += " N" + std::to_string(*done.command.n);
            ok += " P" + std::to_string(planner_.moves_free()) + " B" +
                  std::to_string(config_.command_ring - static_cast<int>(ring_.size()));
        }
        send_ok(ok, done.command.n);
    }
    if (!ring_.empty()) ring_.pop_front();
}

void MarlinFirmware::keepalive(Execution& e, double now) {
    if (e.wait == Wait::heater && now >= e.busy_until)
        return;  // M109/M190 report temperatures instead
    while (now >= e.next_keepalive) {
        send("echo:busy: processing");
        e.next_keepalive += keepalive_interval_s * config_.report_interval_scale;
    }
}

double MarlinFirmware::wake_of(const Execution& e) const {
    constexpr double never = std::numeric_limits<double>::infinity();
    double wake = e.next_keepalive;
    if (clock_ < e.busy_until) return std::min(wake, e.busy_until);
    switch (e.wait) {
        case Wait::none:
            return clock_;
        case Wait::planner_slot:
            return std::min(wake, planner_.next_slot_time());
        case Wait::planner_empty:
            return std::min(wake, planner_.drain_time());
        case Wait::until_time:
            return std::min(wake, e.until >= 0 ? e.until : planner_.drain_time());
        case Wait::heater: {
            const Heater& h = *e.heater;
            double reach = never;
            if (h.temperature < h.target - 1.0)
                reach = clock_ + (h.target - 1.0 - h.temperature) / h.heat_rate_per_s;
            else
                reach = clock_ + 0.25;  // cooling towards an R target: look again soon
            return std::min(reach, e.next_report);
        }
    }
    return wake;
}

void MarlinFirmware::send_firmware_info() {
    send(
        "FIRMWARE_NAME:Marlin 2.1.2.1 (Jul 19 2023 12:00:00) "
        "SOURCE_CODE_URL:github.com/MarlinFirmware/Marlin "
        "PROTOCOL_VERSION:1.0 MACHINE_TYPE:Lamina Mock Printer EXTRUDER_COUNT:1 "
        "UUID:cede2a2f-41a2-4748-9b12-c55c62f367ff");
    const char* caps[] = {"SERIAL_XON_XOFF:0",
                          "BINARY_FILE_TRANSFER:0",
                          "EEPROM:0",
                          "VOLUMETRIC:1",
                          "AUTOREPORT_POS:0",
                          "AUTOREPORT_TEMP:1",
                          "PROGRESS:0",
                          "PRINT_JOB:1",
                          "AUTOLEVEL:0",
                          "RUNOUT:0",
                          "Z_PROBE:0",
                          "LEVELING_DATA:0",
                          "BUILD_PERCENT:1",
                          "SOFTWARE_POWER:0",
                          "TOGGLE_LIGHTS:0",
                          "CASE_LIGHT_BRIGHTNESS:0",
                          "EMERGENCY_PARSER:1",
                          "HOST_ACTION_COMMANDS:0",
                          "PROMPT_SUPPORT:0",
                          "SDCARD:0",
                          "THERMAL_PROTECTION:1",
                          "MOTION_MODES:0",
                          "ARCS:1",
                          "BABYSTEPPING:0"};
    for (const char* cap : caps) send(std::string("Cap:") + cap);
    send(std::string("Cap:ADVANCED_OK:") + (config_.advanced_ok ? "1" : "0"));
}

}  // namespace lamina
