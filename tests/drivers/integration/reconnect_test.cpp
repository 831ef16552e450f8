// Issue 5 / PROTOCOL.md "Connect, reset, disconnect": after the device
// vanishes (USB unplug) the link goes faulted, keeps retrying to open the
// same port with exponential back-off, and is ready again once the port is
// back — without resuming the job by itself. The port is a symlink to the
// mock's pty, as /dev/serial/by-id/… links are to a board's tty: the first
// mock vanishes mid-job, a second one appears later and the link is re-pointed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <asio/executor_work_guard.hpp>
#include <asio/io_context.hpp>
#include <asio/post.hpp>

#include "drivers/link/printer_link.hpp"
#include "drivers/mock/mock_printer.hpp"
#include "drivers/transport/serial_port.hpp"

namespace lamina::testing {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

// Points `link` at `target` atomically (a new symlink renamed over the old).
void point_link(const fs::path& link, const std::string& target) {
    const fs::path fresh = link.string() + ".new";
    fs::remove(fresh);
    fs::create_symlink(target, fresh);
    fs::rename(fresh, link);
}

struct Recorded {
    std::mutex mutex;
    std::vector<std::chrono::milliseconds> delays;
    std::vector<link::ConnectionState> states;
};

TEST(Reconnect, AVanishedPortIsReopenedWithBackoffAndTheJobIsNotResumed) {
    char dir_template[] = "/tmp/lamina-reconnect-XXXXXX";
    ASSERT_NE(::mkdtemp(dir_template), nullptr);
    const fs::path dir = dir_template;
    const fs::path port = dir / "printer";

    MockOptions first_options;
    first_options.baud = 1000000;
    first_options.speed_factor = 100;
    first_options.faults = "vanish_at=30";
    MockPrinterThread first(first_options);
    first.start();
    point_link(port, first.pty_path());

    asio::io_context io;
    auto work = asio::make_work_guard(io);
    link::LinkOptions options;
    options.start_wait = 1s;
    options.reconnect = {true, 20ms, 160ms, 2};
    Recorded recorded;
    std::promise<void> reconnected;
    link::LinkCallbacks callbacks;
    callbacks.reconnect_scheduled = [&](int, std::chrono::milliseconds delay, const std::string&) {
        std::lock_guard lock(recorded.mutex);
        recorded.delays.push_back(delay);
    };
    callbacks.connection_changed = [&](link::ConnectionState state) {
        std::lock_guard lock(recorded.mutex);
        recorded.states.push_back(state);
    };
    callbacks.reconnected = [&] { reconnected.set_value(); };
    auto printer = std::make_unique<link::PrinterLink>(io, options, callbacks);
    std::thread thread([&] { io.run(); });

    std::promise<std::string> connected;
    std::promise<std::optional<link::StreamFailure>> streamed;
    std::vector<std::string> program;
    for (int i = 1; i <= 200; ++i) program.push_back("G1 X" + std::to_string(i % 50) + " F6000");
    link::VectorLineSource source(program);
    asio::post(io, [&] {
        printer->connect(
            [&]() { return open_serial_port(io, SerialOptions{port.string(), 1000000, DtrPolicy::keep}); },
            [&](const std::string& error) {
                connected.set_value(error);
                if (error.empty()) printer->stream(source, [&](const auto& failure) { streamed.set_value(failure); });
            });
    });
    ASSERT_EQ(connected.get_future().get(), "");
    auto stream_future = streamed.get_future();
    ASSERT_EQ(stream_future.wait_for(10s), std::future_status::ready);
    const auto failure = stream_future.get();
    ASSERT_TRUE(failure);
    EXPECT_NE(failure->reason.find("device vanished"), std::string::npos) << failure->reason;

    // The port stays away for a while: several attempts fail, each waiting longer.
    fs::remove(port);
    std::this_thread::sleep_for(250ms);
    MockOptions second_options = first_options;
    second_options.faults = "";
    MockPrinterThread second(second_options);
    second.start();
    point_link(port, second.pty_path());

    auto reconnected_future = reconnected.get_future();
    ASSERT_EQ(reconnected_future.wait_for(5s), std::future_status::ready);
    std::promise<link::ConnectionState> state;
    asio::post(io, [&] { state.set_value(printer->connection_state()); });
    EXPECT_EQ(state.get_future().get(), link::ConnectionState::ready);
    {
        std::lock_guard lock(recorded.mutex);
        ASSERT_GE(recorded.delays.size(), 3u);
        EXPECT_EQ(recorded.delays[0], 20ms);
        EXPECT_EQ(recorded.delays[1], 40ms);
        EXPECT_EQ(recorded.delays[2], 80ms);
        for (const auto delay : recorded.delays) EXPECT_LE(delay, 160ms);
        bool faulted_then_ready = false;
        for (std::size_t i = 1; i < recorded.states.size(); ++i) {
            faulted_then_ready |= recorded.states[i - 1] == link::ConnectionState::faulted &&
                                  recorded.states[i] == link::ConnectionState::opening;
        }
        EXPECT_TRUE(faulted_then_ready);
    }
    // Only the handshake ran on the new printer: nothing of the job.
    for (const MockLogEntry& entry : second.executed()) {
        EXPECT_EQ(entry.cmd.rfind("G1", 0), std::string::npos) << "job resumed by itself: " << entry.cmd;
    }

    asio::post(io, [&] { printer.reset(); });
    work.reset();
    thread.join();
    fs::remove_all(dir);
}

}  // namespace
}  // namespace lamina::testing
