// PrinterLink's traffic trace (LinkCallbacks::traffic, set_traffic_trace):
// once switched on, every line written and every line read is reported, in
// order, with the time and, for a written line, how many were in flight.
#include <gtest/gtest.h>

#include <mutex>
#include <string>
#include <vector>

#include "drivers/link/framing.hpp"
#include "tests/drivers/integration/support/link_harness.hpp"

namespace lamina::testing {
namespace {

using namespace std::chrono_literals;

bool contains(const std::vector<std::string>& lines, const std::string& part) {
    for (const std::string& line : lines)
        if (line.find(part) != std::string::npos) return true;
    return false;
}

TEST(TrafficTrace, ReportsEveryLineEachWayOnceSwitchedOn) {
    MockOptions mock;
    mock.speed_factor = 1000;
    link::LinkOptions options;
    options.engine.flow.max_lines = 3;
    LinkHarness harness(mock, options);
    ASSERT_EQ(harness.connect(), "");
    std::mutex mutex;
    std::vector<std::string> trace;
    harness.on_link_thread([&](link::PrinterLink& l) {
        l.set_traffic_trace([&](const std::string& line) {
            std::lock_guard lock(mutex);
            trace.push_back(line);
        });
    });
    ASSERT_FALSE(harness.stream({"G1 X1", "G1 X2"}, 10s));
    std::lock_guard lock(mutex);
    EXPECT_TRUE(contains(trace, " ms -> " + link::encode_line(0, "M110 N0") + " (0 in flight)"));
    EXPECT_TRUE(contains(trace, " ms -> " + link::encode_line(1, "G1 X1") + " (0 in flight)"));
    EXPECT_TRUE(contains(trace, " ms -> " + link::encode_line(2, "G1 X2") + " (1 in flight)"));
    EXPECT_TRUE(contains(trace, " ms <- ok"));
}

}  // namespace
}  // namespace lamina::testing
