// LookaheadBudget: the depth the worker keeps ahead of the printed layer is
// the configured one unless the planner's skin window needs more.
#include "daemon/job/lookahead_budget.hpp"

#include <gtest/gtest.h>

namespace lamina {
namespace {

TEST(LookaheadBudget, TheConfiguredDepthIsUsedWhenItCoversThePlannersHold) {
    LookaheadBudget b{8, 4};
    EXPECT_EQ(b.effective(), 8);
    EXPECT_EQ(b.queue_capacity(), 3u);  // 4 in the planner + 1 in the worker + 3 queued = 8
}

TEST(LookaheadBudget, ADepthBelowTheHoldPlusTwoIsRaisedToIt) {
    LookaheadBudget b{4, 4};  // the default lamina.json with 4 top layers
    EXPECT_EQ(b.effective(), 6);
    EXPECT_EQ(b.queue_capacity(), 1u);
    EXPECT_EQ((LookaheadBudget{1, 0}.effective()), 2);
}

TEST(LookaheadBudget, TheQueueAlwaysHasRoomForOneLayer) {
    for (int configured = 1; configured <= 12; ++configured)
        for (int hold = 0; hold <= 8; ++hold) {
            LookaheadBudget b{configured, hold};
            EXPECT_GE(b.queue_capacity(), 1u);
            EXPECT_EQ(static_cast<int>(b.queue_capacity()) + hold + 1, b.effective());
        }
}

}  // namespace
}  // namespace lamina
