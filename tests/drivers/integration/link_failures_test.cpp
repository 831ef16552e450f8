// Issue 5, tests 4 and 5: a dropped ok is recovered by a numbered probe, a
// silent printer is declared unresponsive after three probes, a reset stops
// sending within 100 ms ("printer reset"), a vanished device fails the stream
// with the last acknowledged line, a fatal reply stops sending within 50 ms.
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/drivers/integration/support/link_harness.hpp"

namespace lamina::testing {
namespace {

using namespace std::chrono_literals;

link::LinkOptions fast_deadlines() {
    link::LinkOptions options;
    options.engine.deadlines.ordinary = 300ms;
    options.engine.quiet_probe_after = 5s;  // only the deadline probes here
    return options;
}

// When the link received the last reply that is exactly `text` (or, with
// `prefix`, starts with it).
std::optional<Clock::time_point> reply_time(const LinkHarness& harness, const std::string& text, bool prefix = false) {
    std::optional<Clock::time_point> at;
    for (const WireRecord& r : harness.replies()) {
        if (prefix ? r.bytes.rfind(text, 0) == 0 : r.bytes == text) at = r.at;
    }
    return at;
}

// The last time a job line (a G1) was written.
Clock::time_point last_move_write(const LinkHarness& harness) {
    Clock::time_point last{};
    for (const WireRecord& w : harness.writes()) {
        if (w.bytes.find(" G1 ") != std::string::npos) last = std::max(last, w.at);
    }
    return last;
}

TEST(LinkFailures, ADroppedOkIsRecoveredByANumberedProbe) {
    MockOptions mock;
    mock.speed_factor = 20;
    mock.faults = "seed=3,ok_drop=0.02";
    link::LinkOptions options = fast_deadlines();
    options.engine.ping_pong = true;
    LinkHarness harness(mock, options);
    ASSERT_EQ(harness.connect(), "");
    const std::vector<std::string> program = short_moves(300);
    const auto failure = harness.stream(program, 60s);
    ASSERT_FALSE(failure) << failure->reason;
    const auto log = harness.mock().log();
    const auto drops = std::count_if(log.begin(), log.end(), [](const MockLogEntry& e) { return e.fault == "ok_drop"; });
    EXPECT_GT(drops, 0);
    EXPECT_EQ(check_executed_exactly_once(harness.executed_job(), program), "");
    const auto executed = harness.executed_job();
    const auto probes = std::count_if(executed.begin(), executed.end(), [](const MockLogEntry& e) { return e.cmd == "M105"; });
    EXPECT_GE(probes, drops);
}

TEST(LinkFailures, ASilentPrinterIsUnresponsiveAfterThreeProbes) {
    MockOptions mock;
    mock.speed_factor = 20;
    mock.faults = "silence_at=40";
    LinkHarness harness(mock, fast_deadlines());
    ASSERT_EQ(harness.connect(), "");
    const auto failure = harness.stream(short_moves(100), 20s);
    ASSERT_TRUE(failure);
    EXPECT_NE(failure->reason.find("printer unresponsive"), std::string::npos) << failure->reason;
    int probes = 0;
    for (const WireRecord& w : harness.writes()) probes += w.bytes.find(" M105*") != std::string::npos ? 1 : 0;
    EXPECT_EQ(probes, 3);
    EXPECT_LT(failure->last_acknowledged_n, 40);
}

TEST(LinkFailures, AResetStopsSendingWithin100msAndFailsWithPrinterReset) {
    MockOptions mock;
    mock.speed_factor = 20;
    mock.faults = "reset_at=120";
    LinkHarness harness(mock, fast_deadlines());
    ASSERT_EQ(harness.connect(), "");
    const auto failure = harness.stream(short_moves(400), 20s);
    ASSERT_TRUE(failure);
    EXPECT_EQ(failure->reason, "printer reset");
    const auto start = reply_time(harness, "start");  // the boot banner after the reset
    ASSERT_TRUE(start);
    const auto stopped_after = last_move_write(harness) - *start;
    EXPECT_LT(stopped_after, 100ms) << std::chrono::duration<double, std::milli>(stopped_after).count() << " ms";
    EXPECT_LT(failure->last_acknowledged_n, 120);
    // The link handshakes again and is ready for the next job.
    bool ready = false;
    for (int i = 0; i < 100 && !ready; ++i) {
        std::this_thread::sleep_for(20ms);
        harness.on_link_thread([&](link::PrinterLink& l) { ready = l.connection_state() == link::ConnectionState::ready; });
    }
    EXPECT_TRUE(ready);
}

TEST(LinkFailures, AVanishedDeviceFailsWithTheLastAcknowledgedLine) {
    MockOptions mock;
    mock.speed_factor = 20;
    mock.faults = "vanish_at=150";
    LinkHarness harness(mock, fast_deadlines());
    ASSERT_EQ(harness.connect(), "");
    const auto failure = harness.stream(short_moves(400), 20s);
    ASSERT_TRUE(failure);
    EXPECT_NE(failure->reason.find("device vanished"), std::string::npos) << failure->reason;
    const auto executed = harness.executed_job();
    ASSERT_FALSE(executed.empty());
    EXPECT_LE(failure->last_acknowledged_n, *executed.back().n);
    EXPECT_GE(failure->last_acknowledged_n, *executed.back().n - 4);
    EXPECT_EQ(failure->job_lines_acknowledged, failure->last_acknowledged_n);  // no probes were needed
}

TEST(LinkFailures, AFatalReplyStopsSendingWithin50ms) {
    MockOptions mock;
    mock.speed_factor = 20;
    mock.faults = "fatal_at=90";
    LinkHarness harness(mock, fast_deadlines());
    ASSERT_EQ(harness.connect(), "");
    const auto failure = harness.stream(short_moves(400), 20s);
    ASSERT_TRUE(failure);
    EXPECT_NE(failure->reason.find("printer halted"), std::string::npos) << failure->reason;
    const auto fatal = reply_time(harness, "Error:Thermal Runaway", true);
    ASSERT_TRUE(fatal);
    const auto stopped_after = last_move_write(harness) - *fatal;
    EXPECT_LT(stopped_after, 50ms) << std::chrono::duration<double, std::milli>(stopped_after).count() << " ms";
}

}  // namespace
}  // namespace lamina::testing
