// The back-off between attempts to reopen a printer's port after it vanished
// (USB unplug, PROTOCOL.md "Connect, reset, disconnect"): the first retry
// comes quickly (a board that re-enumerates is back within a second), each
// failed attempt doubles the wait up to a ceiling, and a successful
// reconnection starts the sequence over. Pure; PrinterLink runs it on the
// io_context thread.
#pragma once

#include <chrono>

namespace lamina::link {

struct ReconnectOptions {
    bool enabled = false;  // off: a vanished port leaves the link faulted
    std::chrono::milliseconds first_delay{250};
    std::chrono::milliseconds max_delay{10000};
    double factor = 2;  // ≥ 1
};

class ReconnectBackoff {
public:
    explicit ReconnectBackoff(ReconnectOptions options);

    // The wait before the next attempt; each call counts one attempt.
    std::chrono::milliseconds next_delay();
    // A connection came up: the next outage starts with the first delay again.
    void reset() { attempts_ = 0; }
    int attempts() const { return attempts_; }

private:
    ReconnectOptions options_;
    int attempts_ = 0;
};

}  // namespace lamina::link
