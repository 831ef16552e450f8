// Issue 5, test 3: one corrupted line with window 4 goes over the wire
// exactly twice — with Marlin's resend + ok, with Repetier-style triple
// resends, and with no ok after the resend. The corruption is one flipped bit
// in the link's first write of line N=50 (made by the test's recording
// transport), so it is exactly one.
#include <gtest/gtest.h>

#include "tests/drivers/integration/support/link_harness.hpp"

namespace lamina::testing {
namespace {

using namespace std::chrono_literals;

void expect_corrupted_line_sent_twice(const std::string& faults) {
    MockOptions mock;
    mock.speed_factor = 20;
    mock.faults = faults;
    link::LinkOptions options;
    options.engine.flow.max_lines = 4;
    options.engine.flow.max_bytes = 200;  // four lines really in flight
    options.engine.quiet_probe_after = 2s;
    LinkHarness harness(mock, options);
    ASSERT_EQ(harness.connect(), "");
    harness.corrupt_first_write_of(50);
    const std::vector<std::string> program = short_moves(200);
    const auto failure = harness.stream(program, 60s);
    ASSERT_FALSE(failure) << failure->reason;
    EXPECT_EQ(harness.job_writes_of(50), 2);
    EXPECT_EQ(check_executed_exactly_once(harness.executed_job(), program), "");
}

TEST(ResendCoalescing, ACorruptedLineGoesOverTheWireExactlyTwice) {
    expect_corrupted_line_sent_twice("");
}

TEST(ResendCoalescing, RepetierStyleTripleResendsAreAnsweredOnce) {
    expect_corrupted_line_sent_twice("resend_repeat=3");
}

TEST(ResendCoalescing, NoOkAfterResendKeepsCreditExact) {
    expect_corrupted_line_sent_twice("no_ok_after_resend");
}

}  // namespace
}  // namespace lamina::testing
