// Drives a MarlinFirmware without a pty or clock: bytes are fed at a given
// simulated time, time is advanced wake-up by wake-up, replies and log
// entries are collected.
#pragma once

#include <string>
#include <vector>

#include "drivers/mock/marlin_firmware.hpp"
#include "tests/drivers/mock/support/pty_client.hpp"

namespace lamina::test {

struct FirmwareHarness {
    std::vector<std::string> replies;
    std::vector<MockLogEntry> log;
    bool vanished = false;
    double now = 0;
    MarlinFirmware firmware;

    explicit FirmwareHarness(FirmwareConfig config = {})
        : firmware(config,
                   FirmwareEvents{[this](const std::string& line) { replies.push_back(line); },
                                  [this](const MockLogEntry& entry) { log.push_back(entry); },
                                  [this] { vanished = true; }}) {}

    // Powers on and forgets the banner.
    void boot() {
        firmware.power_on(now);
        replies.clear();
    }
    // All bytes arrive at the current time, one after another.
    void feed(const std::string& bytes) {
        for (char c : bytes) {
            firmware.run(now);
            firmware.receive(c, now);
        }
        firmware.run(now);
    }
    void line(long long n, const std::string& text) { feed(frame_line(n, text)); }
    // Advances the simulated clock to `t`, waking the firmware whenever it asked to.
    void run_until(double t) {
        for (int guard = 0; guard < 1000000; ++guard) {
            const double wake = firmware.next_wake();
            if (!(wake <= t)) break;
            now = std::max(now, wake);
            firmware.run(now);
            if (firmware.next_wake() <= now && wake <= now) {
                // woke without progress: step a little to avoid spinning
                now += 1e-6;
            }
        }
        now = std::max(now, t);
        firmware.run(now);
    }
    std::vector<std::string> take_replies() {
        std::vector<std::string> out;
        out.swap(replies);
        return out;
    }
    std::vector<MockLogEntry> executed() const {
        std::vector<MockLogEntry> out;
        for (const auto& e : log)
            if (!e.is_fault()) out.push_back(e);
        return out;
    }
    std::vector<MockLogEntry> faults() const {
        std::vector<MockLogEntry> out;
        for (const auto& e : log)
            if (e.is_fault()) out.push_back(e);
        return out;
    }
    int count(const std::string& reply) const {
        int n = 0;
        for (const auto& r : replies) n += r == reply;
        return n;
    }
};

}  // namespace lamina::test
