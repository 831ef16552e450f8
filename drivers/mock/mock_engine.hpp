// The mock printer's I/O and clock: it serves the master side of a pty on an
// io_context thread, notices the host opening the slave (the printer then
// "resets" and sends its banner, as an auto-reset board does) and closing it,
// delivers received bytes to the firmware model at the emulated baud rate
// (plus any added latency), applies the byte-level faults (rx flips, drops,
// insertions; tx flips), paces replies at the baud rate, and keeps the
// execution log. Private to drivers/mock; MockPrinter is the public face.
#pragma once

#include <array>
#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <asio/io_context.hpp>
#include <asio/posix/stream_descriptor.hpp>
#include <asio/steady_timer.hpp>

#include "drivers/mock/fault_spec.hpp"
#include "drivers/mock/marlin_firmware.hpp"
#include "drivers/mock/mock_printer.hpp"

namespace lamina {

class MockEngine : public std::enable_shared_from_this<MockEngine> {
  public:
    MockEngine(asio::io_context& io, MockOptions options);  // creates the pty
    void begin();                                           // starts watching for the host
    void stop();

    const std::string& pty_path() const { return slave_path_; }
    std::vector<MockLogEntry> log() const;
    void on_log(std::function<void(const MockLogEntry&)> callback);
    MockStats stats() const;

  private:
    using Clock = std::chrono::steady_clock;
    struct Chunk {
        double arrival;  // real seconds since start
        std::string bytes;
        std::size_t offset = 0;
    };
    struct Outgoing {
        double due;
        std::string bytes;
    };

    double real_now() const;
    double sim(double real_seconds) const { return real_seconds * options_.speed_factor; }

    void watch_for_host();
    void host_opened();
    void host_closed();
    void read_more();
    void tick();
    void schedule();
    double next_line_end_landing() const;
    void land_bytes(double now);
    void land_byte(char c, double when);
    void note_wire_fault(const char* name);
    void queue_reply(const std::string& line);
    void flush_replies(double now);
    void append_log(const MockLogEntry& entry);
    void vanish();

    asio::io_context& io_;
    MockOptions options_;
    FaultSpec faults_;
    FaultDice rx_dice_;
    FaultDice tx_dice_;
    asio::posix::stream_descriptor master_;
    std::string slave_path_;
    asio::steady_timer timer_;
    asio::steady_timer host_timer_;
    Clock::time_point start_;
    double byte_time_;  // real seconds per byte on the emulated wire
    double latency_;    // real seconds added in each direction
    MarlinFirmware firmware_;

    bool stopped_ = false;
    bool vanishing_ = false;  // vanish fault: closing in a moment, nothing more happens
    bool host_connected_ = false;
    double boot_at_ = -1;
    double event_time_ =
        0;  // real time of what the firmware is reacting to (replies leave from here)
    std::array<char, 4096> read_buffer_{};
    std::deque<Chunk> wire_in_;
    double last_landing_ = 0;
    std::string wire_line_;           // the current line as the host sent it
    bool wire_line_faulted_ = false;  // at most one rx fault per line
    std::vector<const char*> wire_faults_;
    std::deque<Outgoing> replies_;
    double reply_clock_ = 0;
    std::string write_buffer_;
    std::string write_pending_;
    bool writing_ = false;

    mutable std::mutex log_mutex_;
    std::vector<MockLogEntry> log_;
    MockStats stats_;
    std::function<void(const MockLogEntry&)> log_callback_;
};

}  // namespace lamina
