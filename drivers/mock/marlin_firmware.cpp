// MarlinFirmware, receive side and main loop: bytes into the RX ring (or
// dropped when it is full), the emergency parser, lines into the command
// ring with Marlin's checks and error replies, kill(), oks and their faults.
// See marlin_firmware.hpp; marlin_commands.cpp executes the commands.
#include "drivers/mock/marlin_firmware.hpp"

#include <limits>

namespace lamina {

MarlinFirmware::MarlinFirmware(FirmwareConfig config, FirmwareEvents events)
    : config_(std::move(config)),
      events_(std::move(events)),
      ok_dice_(config_.faults.seed, "ok"),
      line_dice_(config_.faults.seed, "line"),
      planner_(config_.planner_moves) {
    if (config_.faults.advanced_ok) config_.advanced_ok = true;
}

void MarlinFirmware::power_on(double now) {
    advance_clock(now);
    powered_ = true;
    halted_ = false;
    silent_ = false;
    rx_ring_.clear();
    reader_ = MarlinLineReader{};
    emergency_ = EmergencyParser{};
    last_n_ = 0;
    ring_.clear();
    executing_.reset();
    underruns_before_boot_ += planner_.underruns();
    planner_ = MotionPlanner(config_.planner_moves);
    heaters_.hotend.target = 0;
    heaters_.bed.target = 0;
    autoreport_interval_ = 0;
    last_activity_ = clock_;
    send("start");
    send("echo:Marlin 2.1.2.1");
    send("echo: Last Updated: 2023-07-19 | Author: (Lamina mock printer)");
    send("echo:Compiled: Jul 19 2023");
    send("echo: Free Memory: 2853  PlannerBufferBytes: 1312");
}

void MarlinFirmware::power_off() {
    powered_ = false;
    ring_.clear();
    executing_.reset();
    rx_ring_.clear();
}

void MarlinFirmware::advance_clock(double now) {
    if (now > clock_) {
        heaters_.advance(now - clock_);
        clock_ = now;
    }
    planner_.advance(clock_);
}

void MarlinFirmware::receive(char c, double now) {
    if (!powered_ || halted_ || silent_) return;
    advance_clock(now);
    if (emergency_.feed(c)) {
        events_.log(MockLogEntry{std::nullopt, "M112", clock_, "", -1});
        kill(clock_);
        return;
    }
    const std::size_t capacity = config_.rx_buffer_bytes > 1 ? config_.rx_buffer_bytes - 1 : 1;
    if (rx_ring_.size() >= capacity) {
        ++overflowed_bytes_;
        if (!overflowing_) log_fault("rx_overflow", last_n_ + 1);
        overflowing_ = true;
        return;
    }
    overflowing_ = false;
    rx_ring_.push_back(c);
    last_activity_ = clock_;
}

void MarlinFirmware::run(double now) {
    advance_clock(now);
    if (!powered_ || halted_ || silent_) return;
    autoreport(clock_);
    for (int guard = 0; guard < 10000 && powered_ && !halted_ && !silent_; ++guard) {
        if (executing_) {
            if (!try_finish(*executing_, clock_)) {
                keepalive(*executing_, clock_);
                return;
            }
            finish(clock_);
            continue;
        }
        read_serial_lines(clock_);
        if (ring_.empty()) idle_wait(clock_);
        if (ring_.empty() || halted_ || silent_ || !powered_) return;
        begin_next(clock_);
    }
}

double MarlinFirmware::next_wake() const {
    constexpr double never = std::numeric_limits<double>::infinity();
    if (!powered_ || halted_ || silent_) return never;
    double wake = autoreport_interval_ > 0 ? next_autoreport_ : never;
    if (executing_)
        wake = std::min(wake, wake_of(*executing_));
    else if (!ring_.empty())
        wake = clock_;
    else if (config_.faults.no_timeouts_ms > 0)
        wake = std::min(wake, last_activity_ + config_.faults.no_timeouts_ms / 1000.0);
    return wake;
}

void MarlinFirmware::autoreport(double now) {
    if (autoreport_interval_ <= 0) return;
    if (now >= next_autoreport_) {
        send(temperature_line(heaters_, ""));
        next_autoreport_ = std::max(next_autoreport_ + autoreport_interval_, now);
    }
}

void MarlinFirmware::idle_wait(double now) {
    // Marlin with NO_TIMEOUTS: nothing queued, nothing arriving for that long.
    const double timeout = config_.faults.no_timeouts_ms / 1000.0;
    if (timeout <= 0 || !rx_ring_.empty() || now < last_activity_ + timeout) return;
    send("wait");
    last_activity_ = now;
}

void MarlinFirmware::read_serial_lines(double now) {
    // Marlin reads while the ring has room; a full ring leaves bytes waiting
    // in the RX buffer, and the ISR drops what does not fit there.
    while (static_cast<int>(ring_.size()) < config_.command_ring && !rx_ring_.empty() && powered_ &&
           !halted_ && !silent_) {
        const char c = rx_ring_.front();
        rx_ring_.pop_front();
        if (auto line = reader_.feed(c)) handle_line(*line, now);
    }
}

bool MarlinFirmware::line_fault_fires(const std::optional<long long>& at, long long n, bool& done,
                                      const char* name) {
    if (!at || done || *at != n) return false;
    done = true;
    log_fault(name, n);
    return true;
}

void MarlinFirmware::handle_line(const std::string& line, double now) {
    LineCheck check = check_marlin_line(line, last_n_);
    if (check.verdict != LineCheck::Verdict::accepted) return line_error(check.verdict);
    if (check.n) {
        const FaultSpec& f = config_.faults;
        if (line_fault_fires(f.vanish_at, *check.n, vanish_done_, "vanish")) {
            powered_ = false;
            events_.vanish();
            return;
        }
        if (line_fault_fires(f.silence_at, *check.n, silence_done_, "silence")) {
            silent_ = true;
            return;
        }
        if (line_fault_fires(f.reset_at, *check.n, reset_done_, "reset")) return power_on(now);
        if (!check.is_m110 && line_dice_.chance(f.resend)) {
            log_fault("resend", *check.n);
            return line_error(LineCheck::Verdict::checksum_mismatch);
        }
        last_n_ = check.new_last_n;
    }
    ring_.push_back(QueuedCommand{check.n, check.command});
}

void MarlinFirmware::line_error(LineCheck::Verdict verdict) {
    // gcode_line_error(): report, drain the RX buffer, flush_and_request_resend().
    send(std::string("Error:") + marlin_error_text(verdict) + std::to_string(last_n_));
    rx_ring_.clear();
    reader_.clear();
    const long long wanted = last_n_ + 1;
    const int repeats = std::max(1, config_.faults.resend_repeat);
    if (repeats > 1) log_fault("resend_repeat", wanted);
    for (int i = 0; i < repeats; ++i) send("Resend: " + std::to_string(wanted));
    if (config_.faults.no_ok_after_resend) {
        log_fault("no_ok_after_resend", wanted);
    } else {
        send("ok");
    }
}

void MarlinFirmware::kill(double now) {
    (void)now;
    send("Error:Printer halted. kill() called!");
    halted_ = true;
    heaters_.hotend.target = 0;
    heaters_.bed.target = 0;
    ring_.clear();
    executing_.reset();
    rx_ring_.clear();
}

void MarlinFirmware::send(const std::string& line) {
    if (!silent_ && events_.send) events_.send(line);
}

void MarlinFirmware::log_fault(const char* name, long long at) {
    if (events_.log) events_.log(MockLogEntry{std::nullopt, "", clock_, name, at});
}

void MarlinFirmware::send_ok(const std::string& text, const std::optional<long long>& n) {
    const long long at = n ? *n : last_n_;
    const FaultSpec& f = config_.faults;
    if (ok_dice_.chance(f.ok_drop)) {
        log_fault("ok_drop", at);
        return;
    }
    std::string reply = text;
    if (ok_dice_.chance(f.ok_garble)) {
        // One of "ok" turned into another printable character.
        const std::size_t index = ok_dice_.pick(2);
        char c = static_cast<char>(reply[index] ^ (1 << ok_dice_.pick(4)));
        reply[index] = c;
        log_fault("ok_garble", at);
    }
    send(reply);
    if (ok_dice_.chance(f.ok_dup)) {
        log_fault("ok_dup", at);
        send(reply);
    }
}

}  // namespace lamina
