// Issue 5, test 2: 10,000 lines with 2% of the bytes corrupted in each
// direction, windows 1, 2 and 4: the mock's execution log shows every line
// executed exactly once, in order. The mock runs its wire fast (1 Mbaud) and
// its motion 100x accelerated to keep the sweep short. The default run covers
// seeds 1-2 for every window with 2,000 lines (about a minute);
// DISABLED_FullSweep (CTest drivers_integration_full_sweep_*, LABEL slow) runs
// the 10,000 lines for seeds 1-20 x windows 1, 2, 4.
// LAMINA_TRAFFIC_DUMP=FILE writes the whole exchange of a run, with times.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <tuple>

#include "tests/drivers/integration/support/link_harness.hpp"

namespace lamina::testing {
namespace {

using namespace std::chrono_literals;

class NoisyLine : public ::testing::TestWithParam<std::tuple<int, int, int>> {};

TEST_P(NoisyLine, EveryLineIsExecutedExactlyOnceInOrder) {
    const auto [seed, window, line_count] = GetParam();
    MockOptions mock;
    mock.baud = 1000000;
    mock.speed_factor = 100;
    mock.faults = "seed=" + std::to_string(seed) + ",rx_flip=0.02,tx_flip=0.02";
    link::LinkOptions options;
    options.engine.flow.max_lines = window;
    options.engine.deadlines.ordinary = 2s;
    options.engine.quiet_probe_after = 30ms;
    options.start_wait = 2s;
    // At 2% per byte, 41% of these 27-byte lines arrive corrupted, so the
    // same line failing 10 times in a row (the default cut-off) is expected
    // once in ~7,700 lines: genuine, not a loop. 30 in a row: 2e-12 a line.
    options.engine.resend_loop_limit = 30;  // (the default)
    LinkHarness harness(mock, options);
    ASSERT_EQ(harness.connect(), "");
    const std::vector<std::string> program = short_moves(line_count);
    const auto failure = harness.stream(program, 600s);
    ASSERT_FALSE(failure) << failure->reason << "\n" << harness.recent_traffic(80);
    if (const char* dump = std::getenv("LAMINA_TRAFFIC_DUMP")) {  // for studying where the time goes
        std::ofstream(dump) << harness.recent_traffic(1000000);
    }
    EXPECT_EQ(check_executed_exactly_once(harness.executed_job(), program), "");
    int injected = 0;
    for (const MockLogEntry& entry : harness.mock().log()) injected += entry.is_fault() ? 1 : 0;
    EXPECT_GT(injected, line_count / 20);  // the noise really happened
}

std::string name(const ::testing::TestParamInfo<std::tuple<int, int, int>>& info) {
    return "seed" + std::to_string(std::get<0>(info.param)) + "_window" + std::to_string(std::get<1>(info.param)) +
           "_lines" + std::to_string(std::get<2>(info.param));
}

INSTANTIATE_TEST_SUITE_P(Representative, NoisyLine,
                         ::testing::Combine(::testing::Values(1, 2), ::testing::Values(1, 2, 4), ::testing::Values(2000)),
                         name);
INSTANTIATE_TEST_SUITE_P(DISABLED_FullSweep, NoisyLine,
                         ::testing::Combine(::testing::Range(1, 21), ::testing::Values(1, 2, 4), ::testing::Values(10000)),
                         name);

}  // namespace
}  // namespace lamina::testing
