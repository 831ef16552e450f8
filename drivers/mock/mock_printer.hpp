// The mock printer: a Marlin 2.x emulator on a pty pair that tests the printer
// link as real firmware would, and breaks on purpose (PROTOCOL.md, "The mock
// printer"). The host opens pty_path() like any serial port; the mock serves
// the master side on the io_context it was given (MockPrinter) or on its own
// thread (MockPrinterThread, for tests). It emulates Marlin's line checks with
// Marlin's exact strings, its receive buffer in bytes, the command ring
// (BUFSIZE), the planner with a motion-time model, heaters, M112 through the
// emergency parser, M115 capabilities and the boot banner, and injects faults
// from a seeded schedule (fault_spec.hpp). Everything it executed and every
// fault it injected is kept in an execution log: the oracle for tests.
//
// Like an auto-reset board, the printer boots (sends "start" and its banner)
// about 40 ms after the host opens the pty, and powers off when the host
// closes it; a reopen within a few milliseconds of closing may go unnoticed.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include <asio/io_context.hpp>

namespace lamina {

struct MockOptions {
    unsigned baud = 115200;   // emulated wire rate (10 bits per byte), both directions
    double speed_factor = 1;  // motion, dwell, heating and busy timing run this much faster
                              // (periodic reports keep their real-time spacing)
    std::string faults;       // fault spec, e.g. "seed=7,rx_flip=0.02" (see fault_spec.hpp)
    std::size_t rx_buffer_bytes = 128;  // Marlin RX_BUFFER_SIZE: bytes beyond it are dropped
    int command_ring = 4;               // Marlin BUFSIZE
    int planner_moves = 16;             // Marlin BLOCK_BUFFER_SIZE
    double added_latency_ms = 0;        // extra one-way delay (USB latency) in each direction
    bool advanced_ok =
        false;  // `ok N<line> P<planner free> B<ring free>` (also fault key advanced_ok)
};

// One line of the execution log. A command: n (nullopt when it was sent
// unnumbered), cmd (its text without N and checksum), t (simulated seconds
// since the mock started). A fault: fault (its key, e.g. "rx_flip") and at
// (the line number it hit, or the last accepted line number).
struct MockLogEntry {
    std::optional<long long> n;
    std::string cmd;
    double t = 0;
    std::string fault;
    long long at = -1;

    bool is_fault() const { return !fault.empty(); }
};

// Counters for benchmarks and tests.
struct MockStats {
    long long commands_executed = 0;
    long long faults_logged = 0;  // rx_overflow included
    long long planner_underruns =
        0;  // the planner ran dry between two moves (a pause in the print)
    long long rx_overflow_bytes = 0;  // dropped because the host overran the receive buffer
};

// `{"n": 17, "cmd": "G1 X10", "t": 1.234}` or `{"fault": "rx_flip", "at": 17}`.
std::string to_json_line(const MockLogEntry& entry);

class MockEngine;

class MockPrinter {
  public:
    // Creates the pty pair and starts serving at once. Throws
    // std::invalid_argument for a bad fault spec and TransportError when no
    // pty can be made.
    MockPrinter(asio::io_context& io, MockOptions options);
    ~MockPrinter();
    MockPrinter(const MockPrinter&) = delete;
    MockPrinter& operator=(const MockPrinter&) = delete;

    // The slave path the host opens, e.g. "/dev/pts/7".
    const std::string& pty_path() const;
    // A copy of the execution log so far (safe from any thread).
    std::vector<MockLogEntry> log() const;
    void write_log_jsonl(std::ostream& out) const;
    // Called on the io_context thread for every new log entry.
    void on_log(std::function<void(const MockLogEntry&)> callback);
    MockStats stats() const;  // safe from any thread
    // Stops serving and closes the pty (on the io_context thread).
    void stop();

  private:
    std::shared_ptr<MockEngine> engine_;
};

// A MockPrinter on its own io_context and thread, for tests.
class MockPrinterThread {
  public:
    explicit MockPrinterThread(MockOptions options = {});
    ~MockPrinterThread();  // stops
    MockPrinterThread(const MockPrinterThread&) = delete;
    MockPrinterThread& operator=(const MockPrinterThread&) = delete;

    void start();  // creates the pty and begins serving; throws as MockPrinter does
    const std::string& pty_path() const;
    void stop();
    std::vector<MockLogEntry> log() const;
    // Waits until `done(log)` holds or the timeout passes; returns whether it held.
    bool wait_until(const std::function<bool(const std::vector<MockLogEntry>&)>& done,
                    std::chrono::milliseconds timeout) const;
    // The commands executed so far (entries that are not faults), in order.
    std::vector<MockLogEntry> executed() const;
    MockStats stats() const;

  private:
    MockOptions options_;
    asio::io_context io_;
    std::unique_ptr<MockPrinter> printer_;
    std::thread thread_;
};

}  // namespace lamina
