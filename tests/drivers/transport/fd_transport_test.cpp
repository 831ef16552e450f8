// The fd transport over a pty: bytes both ways, ordered writes, the urgent
// lane overtaking the queue, and the device vanishing as an event.
#include "drivers/transport/fd_transport.hpp"

#include <poll.h>
#include <unistd.h>

#include <chrono>

#include <gtest/gtest.h>

#include <asio/io_context.hpp>

#include "drivers/transport/pty_pair.hpp"
#include "drivers/transport/serial_port.hpp"

namespace lamina {
namespace {

using namespace std::chrono_literals;

// Runs the loop until `done` or a second passes.
template <typename Predicate>
bool run_until(asio::io_context& io, Predicate done) {
    const auto deadline = std::chrono::steady_clock::now() + 1s;
    while (!done() && std::chrono::steady_clock::now() < deadline) {
        io.restart();
        io.run_for(5ms);
    }
    return done();
}

std::string drain(int fd, std::size_t expected) {
    std::string out;
    const auto deadline = std::chrono::steady_clock::now() + 2s;
    while (out.size() < expected && std::chrono::steady_clock::now() < deadline) {
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, 10) <= 0) continue;
        char buffer[65536];
        ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n > 0) out.append(buffer, static_cast<std::size_t>(n));
    }
    return out;
}

struct Fixture : ::testing::Test {
    asio::io_context io;
    PtyPair pair = open_pty_pair();
    std::unique_ptr<Transport> port =
        open_serial_port(io, {pair.slave_path, 250000, DtrPolicy::keep});
    std::string received;
    std::optional<std::string> closed_reason;

    void start() {
        port->start([this](std::string_view bytes) { received.append(bytes); },
                    [this](const std::string& reason) { closed_reason = reason; });
    }
};

using FdTransportTest = Fixture;

TEST_F(FdTransportTest, DeliversBytesFromTheDevice) {
    start();
    ASSERT_EQ(::write(pair.master.get(), "start\nok\n", 9), 9);
    EXPECT_TRUE(run_until(io, [&] { return received == "start\nok\n"; }));
}

TEST_F(FdTransportTest, WritesInOrder) {
    start();
    port->write("N1 G28*18\n");
    port->write("N2 M105*37\n");
    run_until(io, [&] { return port->pending_bytes() == 0; });
    EXPECT_EQ(drain(pair.master.get(), 21), "N1 G28*18\nN2 M105*37\n");
}

TEST_F(FdTransportTest, UrgentBytesOvertakeTheQueueButNeverSplitAChunk) {
    start();
    // Nobody reads the master yet, so the pty fills and the queue backs up.
    for (char c = 'a'; c < 'a' + 12; ++c) port->write(std::string(16384, c));
    io.restart();
    io.run_for(20ms);
    ASSERT_GT(port->pending_bytes(), 16384u);
    port->write_urgent("M112\n");
    std::string seen;
    const std::size_t total = 12 * 16384 + 5;
    const auto deadline = std::chrono::steady_clock::now() + 3s;
    while (seen.size() < total && std::chrono::steady_clock::now() < deadline) {
        io.restart();
        io.run_for(2ms);
        seen += drain(pair.master.get(), 1);
    }
    ASSERT_EQ(seen.size(), total);
    const std::size_t urgent = seen.find("M112\n");
    ASSERT_NE(urgent, std::string::npos);
    EXPECT_EQ(urgent % 16384, 0u) << "the urgent bytes went into the middle of a chunk";
    EXPECT_LT(urgent, 11u * 16384) << "the urgent bytes did not overtake the queue";
    std::string rest = seen.substr(0, urgent) + seen.substr(urgent + 5);
    std::string expected;
    for (char c = 'a'; c < 'a' + 12; ++c) expected.append(16384, c);
    EXPECT_EQ(rest, expected);
}

TEST_F(FdTransportTest, CountsPendingBytes) {
    port->write("abc");
    port->write("de");
    EXPECT_EQ(port->pending_bytes(), 5u);
}

TEST_F(FdTransportTest, DeviceVanishingIsReportedOnceWithAReason) {
    start();
    pair.slave.reset();
    pair.master.reset();  // the "USB cable" is pulled
    EXPECT_TRUE(run_until(io, [&] { return closed_reason.has_value(); }));
    ASSERT_TRUE(closed_reason);
    EXPECT_NE(closed_reason->find("device vanished"), std::string::npos) << *closed_reason;
    EXPECT_FALSE(port->is_open());
    port->write("after\n");  // no crash, no effect
    EXPECT_EQ(port->pending_bytes(), 0u);
}

TEST_F(FdTransportTest, ClosingDoesNotReportAVanishedDevice) {
    start();
    port->close();
    io.restart();
    io.run_for(20ms);
    EXPECT_FALSE(closed_reason.has_value());
    EXPECT_FALSE(port->is_open());
}

TEST_F(FdTransportTest, MayBeDestroyedInsideItsOwnCallback) {
    port->start([&](std::string_view) { port.reset(); }, [](const std::string&) {});
    ASSERT_EQ(::write(pair.master.get(), "x", 1), 1);
    EXPECT_TRUE(run_until(io, [&] { return port == nullptr; }));
    io.restart();
    io.run_for(10ms);
}

}  // namespace
}  // namespace lamina
