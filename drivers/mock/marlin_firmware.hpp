// The Marlin firmware model behind the mock printer: the receive buffer in
// bytes, the emergency parser, the line checks, the command ring (BUFSIZE),
// command execution with the planner, heaters, busy keepalive, temperature
// autoreport, and the line-level faults of the fault spec (ok lost /
// duplicated / garbled, repeated resends, no ok after resend, busy periods,
// spontaneous resends, reset, vanish, fatal, silence).
//
// It has no clock and no I/O: the caller (MockEngine, on the io_context
// thread; or a test) passes the simulated time with every call, hands it the
// bytes that reach the serial receiver, and gets reply lines and log entries
// through callbacks. Between calls it sleeps until next_wake().
#pragma once

#include <deque>
#include <functional>
#include <optional>
#include <string>

#include "drivers/mock/emergency_parser.hpp"
#include "drivers/mock/fault_spec.hpp"
#include "drivers/mock/heater_model.hpp"
#include "drivers/mock/marlin_line_checks.hpp"
#include "drivers/mock/mock_printer.hpp"
#include "drivers/mock/motion_planner.hpp"

namespace lamina {

struct FirmwareConfig {
    std::size_t rx_buffer_bytes = 128;  // RX_BUFFER_SIZE; the ring holds one byte less
    int command_ring = 4;               // BUFSIZE, the executing command included
    int planner_moves = 16;             // BLOCK_BUFFER_SIZE
    bool advanced_ok = false;
    // Simulated seconds per second on the wire (the mock's speed factor).
    // Reports the host sees at intervals (M155 autoreport, busy keepalive)
    // keep their real-time spacing: accelerated motion must not also flood
    // the serial line, which runs in real time at the emulated baud rate.
    double report_interval_scale = 1;
    FaultSpec faults;
};

struct FirmwareEvents {
    std::function<void(const std::string& line)> send;  // a reply line, without "\n"
    std::function<void(const MockLogEntry& entry)> log;
    std::function<void()> vanish;  // the device disappears
};

// " T:21.00 /0.00 B:20.50 /0.00 @:0 B@:0" + suffix, as Marlin prints it.
std::string temperature_line(const Heaters& heaters, const char* suffix);

class MarlinFirmware {
  public:
    static constexpr double keepalive_interval_s = 2.0;  // DEFAULT_KEEPALIVE_INTERVAL
    static constexpr double busy_fault_s = 5.0;
    static constexpr double homing_time_s = 2.0;

    MarlinFirmware(FirmwareConfig config, FirmwareEvents events);

    // Boot (or reboot): state cleared, line counter 0, banner sent.
    void power_on(double now);
    // The host closed the port: nothing is received or sent until power_on.
    void power_off();
    // One byte reached the serial receiver at time `now`.
    void receive(char c, double now);
    // Runs the main loop up to `now`: reads lines, executes, reports.
    void run(double now);
    // When run() has something to do again without new input (+inf: nothing).
    double next_wake() const;

    bool powered() const { return powered_; }
    bool halted() const { return halted_; }
    long long last_line_number() const { return last_n_; }
    const MotionPlanner& planner() const { return planner_; }
    const Heaters& heaters() const { return heaters_; }
    long long overflowed_bytes() const { return overflowed_bytes_; }
    long long planner_underruns() const { return underruns_before_boot_ + planner_.underruns(); }

  private:
    struct QueuedCommand {
        std::optional<long long> n;
        std::string text;
    };
    enum class Wait { none, planner_slot, planner_empty, until_time, heater };
    struct Execution {
        QueuedCommand command;
        std::string word;  // "G1", "M109", …
        Wait wait = Wait::none;
        double busy_until = 0;     // a busy-period fault holds the command first
        double until = -1;         // for Wait::until_time, once the planner is empty
        double duration = 0;       // G4 dwell / G28 homing time
        Heater* heater = nullptr;  // for Wait::heater
        bool heating_only = true;
        double next_report = 0;     // temperature line while waiting for a heater
        double next_keepalive = 0;  // "echo:busy: processing"
        bool send_ok = true;
    };

    // Receive side (marlin_firmware.cpp).
    void read_serial_lines(double now);
    void handle_line(const std::string& line, double now);
    bool line_fault_fires(const std::optional<long long>& at, long long n, bool& done,
                          const char* name);
    void line_error(LineCheck::Verdict verdict);
    void kill(double now);
    void send(const std::string& line);
    void log_fault(const char* name, long long at);
    void send_ok(const std::string& text, const std::optional<long long>& n);
    void advance_clock(double now);
    void autoreport(double now);
    void idle_wait(double now);

    // Execution (marlin_commands.cpp).
    void begin_next(double now);
    void begin_command(Execution& execution, double now);
    bool try_finish(Execution& execution, double now);
    void finish(double now);
    void keepalive(Execution& execution, double now);
    void send_firmware_info();
    double wake_of(const Execution& execution) const;

    FirmwareConfig config_;
    FirmwareEvents events_;
    FaultDice ok_dice_;
    FaultDice line_dice_;
    bool powered_ = false;
    bool halted_ = false;
    bool silent_ = false;
    bool reset_done_ = false, vanish_done_ = false, fatal_done_ = false, silence_done_ = false;
    double clock_ = 0;
    std::deque<char> rx_ring_;
    bool overflowing_ = false;
    long long overflowed_bytes_ = 0;
    MarlinLineReader reader_;
    EmergencyParser emergency_;
    long long last_n_ = 0;
    std::deque<QueuedCommand> ring_;  // front() is the executing command, if any
    std::optional<Execution> executing_;
    MotionPlanner planner_;
    long long underruns_before_boot_ = 0;
    Heaters heaters_;
    double last_activity_ = 0;  // for NO_TIMEOUTS "wait"
    double autoreport_interval_ = 0;
    double next_autoreport_ = 0;
};

}  // namespace lamina
