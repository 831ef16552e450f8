// Issue 5, test 6: with a full window outstanding (slow moves fill the mock's
// planner, so nothing is acknowledged), emergency_stop() puts M112 on the wire
// within 20 ms: the mock's emergency parser sees it that fast. Also checks the
// numbered M112 and heaters-off lines follow.
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/drivers/integration/support/link_harness.hpp"

namespace lamina::testing {
namespace {

using namespace std::chrono_literals;

TEST(EmergencyStop, M112IsOnTheWireWithin20msWhileAFullWindowIsOutstanding) {
    MockOptions mock;  // real time: slow moves keep the planner full
    link::LinkOptions options;
    options.engine.flow.max_lines = 3;
    LinkHarness harness(mock, options);
    ASSERT_EQ(harness.connect(), "");
    std::vector<std::string> program;
    for (int i = 0; i < 60; ++i) program.push_back("G1 X" + std::to_string(i % 2 ? 100 : 0) + " F600");
    harness.start_stream(program);
    bool full = false;
    for (int i = 0; i < 400 && !full; ++i) {
        std::this_thread::sleep_for(10ms);
        harness.on_link_thread([&](link::PrinterLink& l) {
            // The planner (16 moves) is full and the window is outstanding.
            full = l.engine().lines_in_flight() == 3 && l.engine().job_lines_acknowledged() >= 16;
        });
    }
    ASSERT_TRUE(full);
    const auto called = Clock::now();
    harness.link().emergency_stop();  // from this (non-link) thread
    std::optional<Clock::time_point> seen;
    while (!seen && Clock::now() - called < 1s) {
        const auto log = harness.mock().log();
        if (std::any_of(log.begin(), log.end(), [](const MockLogEntry& e) { return e.cmd == "M112" && !e.n; })) {
            seen = Clock::now();
        } else {
            std::this_thread::sleep_for(1ms);
        }
    }
    ASSERT_TRUE(seen) << "the mock never saw M112";
    EXPECT_LT(*seen - called, 20ms) << std::chrono::duration<double, std::milli>(*seen - called).count() << " ms";
    const auto failure = harness.wait_stream(2s);
    ASSERT_TRUE(failure);
    EXPECT_EQ(failure->reason, "emergency stop");
    const auto writes = harness.writes();
    const auto urgent = std::find_if(writes.begin(), writes.end(), [](const WireRecord& w) { return w.urgent; });
    ASSERT_NE(urgent, writes.end());
    EXPECT_EQ(urgent->bytes.rfind("M112\nN", 0), 0u) << urgent->bytes;
    EXPECT_NE(urgent->bytes.find(" M104 S0*"), std::string::npos);
    EXPECT_NE(urgent->bytes.find(" M140 S0*"), std::string::npos);
}

}  // namespace
}  // namespace lamina::testing
