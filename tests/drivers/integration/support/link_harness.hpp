// Test support: a PrinterLink on its own io_context thread, connected through
// the real serial path (open_serial_port on the pty) to a MockPrinterThread.
// Every write the link makes and every line the printer sends is recorded
// with its time, so tests can check what went over the wire and when.
#pragma once

#include <chrono>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <asio/executor_work_guard.hpp>
#include <asio/io_context.hpp>
#include <asio/post.hpp>

#include "drivers/link/printer_link.hpp"
#include "drivers/mock/mock_printer.hpp"

namespace lamina::testing {

using Clock = std::chrono::steady_clock;

struct WireRecord {
    Clock::time_point at;
    std::string bytes;
    bool urgent = false;
};

// Lets a test corrupt one outgoing line (the first time it is written).
struct OutgoingFault {
    long long corrupt_line_n = -1;  // the wire number N of a job line
    bool done = false;
};

class LinkHarness {
public:
    LinkHarness(MockOptions mock_options, link::LinkOptions link_options);
    ~LinkHarness();

    // Connects (blocking); "" on success, else the error.
    std::string connect(std::chrono::milliseconds timeout = std::chrono::seconds(10));
    // Streams `lines` (blocking); the failure, if any. Fails the test's
    // expectations through the returned value only; a timeout is reported as
    // a failure with reason "test timeout".
    std::optional<link::StreamFailure> stream(const std::vector<std::string>& lines,
                                             std::chrono::milliseconds timeout);
    // Begins streaming without waiting; wait_stream() collects the outcome.
    void start_stream(const std::vector<std::string>& lines);
    std::optional<link::StreamFailure> wait_stream(std::chrono::milliseconds timeout);

    // Runs `f` on the link's thread and waits for it.
    void on_link_thread(const std::function<void(link::PrinterLink&)>& f);

    std::vector<WireRecord> writes() const;
    std::vector<WireRecord> replies() const;
    // How many times the line numbered `n` was written during the job.
    int job_writes_of(long long n) const;
    void corrupt_first_write_of(long long n);

    // The last `count` lines each way, merged by time ("> " sent, "< " received,
    // "! " mock faults): what a failed test prints to explain itself.
    std::string recent_traffic(std::size_t count) const;

    MockPrinterThread& mock() { return mock_; }
    link::PrinterLink& link() { return *link_; }

    // The mock's executed commands since the last "M110 N0" (the job's start).
    std::vector<MockLogEntry> executed_job() const;

private:
    MockPrinterThread mock_;
    asio::io_context io_;
    asio::executor_work_guard<asio::io_context::executor_type> work_;
    std::unique_ptr<link::PrinterLink> link_;
    std::unique_ptr<link::VectorLineSource> source_;
    std::promise<std::optional<link::StreamFailure>> stream_done_;
    bool job_running_ = false;
    mutable std::mutex mutex_;
    std::vector<WireRecord> writes_;
    std::vector<WireRecord> replies_;
    std::vector<WireRecord> job_writes_;
    OutgoingFault fault_;
    std::thread thread_;
};

// "G1 X<i % 100>.<i % 7> Y<i % 50> F9000": short, distinct move lines.
std::vector<std::string> short_moves(int count);

// Checks the oracle: the numbered commands the mock executed in the job are
// consecutive (each N exactly once, in order) and, without the link's M105
// probes and M114 barriers, equal `program`. Returns "" or a description of the first problem.
std::string check_executed_exactly_once(const std::vector<MockLogEntry>& executed,
                                        const std::vector<std::string>& program);

}  // namespace lamina::testing
