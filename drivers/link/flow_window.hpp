// Windowed flow control (PROTOCOL.md, "Flow control"): which numbered lines
// are in flight (sent, not yet acknowledged), and whether one more may go.
// The window is bounded by lines AND bytes; ADVANCED_OK's `B` (free command
// slots) caps it; extra `ok`s never raise credit above the window; after a
// resend or overflow report it falls back to one line and steps back up one
// line per `recovery_acks` clean acknowledgements. Ping-pong is a window of 1.
// Pure; the link's thread runs it.
#pragma once

#include <chrono>
#include <cstddef>
#include <deque>
#include <optional>

namespace lamina::link {

struct FlowLimits {
    // Marlin's BUFSIZE − 1: one command slot stays free for the one executing.
    int max_lines = 3;
    // Bytes (framed + newline) in flight. Marlin's AVR UART receive buffer is
    // 128 bytes; a line is only ever sent when the bytes in flight plus its
    // own fit in it, so the buffer cannot overflow even if the printer reads
    // nothing until all of them arrived.
    std::size_t max_bytes = 128;
    // Clean acknowledgements after a fallback before the window grows by one.
    int recovery_acks = 8;
};

struct InFlightLine {
    long long n = 0;
    std::size_t bytes = 0;
    std::chrono::steady_clock::time_point sent_at{};
};

class FlowWindow {
public:
    explicit FlowWindow(FlowLimits limits = {});

    // Whether a line of `bytes` (framed + newline) may be sent now. An empty
    // window always accepts one line, however long.
    bool may_send(std::size_t bytes) const;
    void on_sent(long long n, std::size_t bytes, std::chrono::steady_clock::time_point sent_at = {});
    // Acknowledges the oldest line in flight; returns its number, or nullopt
    // for an extra `ok` (nothing in flight: credit stays at the window).
    std::optional<long long> acknowledge_oldest();
    // Acknowledges every line up to and including `n` (ADVANCED_OK `ok N…`,
    // a probe's answer); returns how many were in flight.
    int acknowledge_through(long long n);
    // Drops every line numbered ≥ n from flight (they will be resent) after
    // acknowledging those below n; returns how many were dropped.
    int forget_from(long long n);
    // ADVANCED_OK `B<free>`: the printer has this many free command slots.
    void on_buffer_free(int free_slots);
    // After a resend or overflow report: one line at a time for a while.
    void fall_back();
    void clear() { in_flight_.clear(); bytes_in_flight_ = 0; }

    int lines_in_flight() const { return static_cast<int>(in_flight_.size()); }
    std::size_t bytes_in_flight() const { return bytes_in_flight_; }
    const std::deque<InFlightLine>& in_flight() const { return in_flight_; }
    // The window in effect now (≤ limits.max_lines).
    int effective_lines() const;
    const FlowLimits& limits() const { return limits_; }

private:
    void count_clean_ack();

    FlowLimits limits_;
    std::deque<InFlightLine> in_flight_;
    std::size_t bytes_in_flight_ = 0;
    int fallback_lines_;       // the reduced window after a resend, grows back
    int clean_acks_ = 0;
    std::optional<int> advanced_cap_;
};

}  // namespace lamina::link
