// The planner's motion-time model: distance over feed rate, queued moves run
// back to back, modes and G92.
#include "drivers/mock/motion_planner.hpp"

#include <gtest/gtest.h>

namespace lamina {
namespace {

TEST(MotionPlanner, MoveTimeIsDistanceOverFeedRate) {
    MotionPlanner planner(16);
    // 30-40-50 triangle: 50 mm at 6000 mm/min = 100 mm/s → 0.5 s.
    EXPECT_DOUBLE_EQ(planner.add_move(parse_words("G1 X30 Y40 F6000"), 0), 0.5);
    EXPECT_DOUBLE_EQ(planner.drain_time(), 0.5);
}

TEST(MotionPlanner, QueuedMovesRunBackToBack) {
    MotionPlanner planner(16);
    planner.add_move(parse_words("G1 X100 F6000"), 0);  // 1 s
    planner.add_move(parse_words("G1 X0"), 0.2);        // feed rate is modal: 1 s more
    EXPECT_DOUBLE_EQ(planner.next_slot_time(), 1.0);
    EXPECT_DOUBLE_EQ(planner.drain_time(), 2.0);
    planner.advance(1.0);
    EXPECT_EQ(planner.moves_free(), 15);
    planner.advance(2.0);
    EXPECT_TRUE(planner.empty());
}

TEST(MotionPlanner, IsFullAtItsCapacity) {
    MotionPlanner planner(2);
    planner.add_move(parse_words("G1 X10 F600"), 0);
    EXPECT_FALSE(planner.full());
    planner.add_move(parse_words("G1 X20"), 0);
    EXPECT_TRUE(planner.full());
}

TEST(MotionPlanner, RelativeModeAndExtrudeOnlyMoves) {
    MotionPlanner planner(16);
    planner.set_absolute_xyz(false);
    planner.set_absolute_e(false);
    planner.add_move(parse_words("G1 X10 F600"), 0);
    planner.add_move(parse_words("G1 X10"), 0);
    EXPECT_DOUBLE_EQ(planner.position().x, 20);
    // 5 mm of filament at 300 mm/min = 1 s.
    EXPECT_DOUBLE_EQ(planner.add_move(parse_words("G1 E5 F300"), 0), 1.0);
    EXPECT_DOUBLE_EQ(planner.position().e, 5);
}

TEST(MotionPlanner, ZeroLengthMovesAreNotQueuedAndG92SetsPosition) {
    MotionPlanner planner(16);
    planner.set_position(parse_words("G92 X5 E2"));
    EXPECT_DOUBLE_EQ(planner.position().x, 5);
    EXPECT_DOUBLE_EQ(planner.position().e, 2);
    EXPECT_DOUBLE_EQ(planner.add_move(parse_words("G1 X5"), 0), 0);
    EXPECT_TRUE(planner.empty());
}

TEST(MotionPlanner, CountsUnderrunsWhenItRunsDryBetweenMoves) {
    MotionPlanner planner(16);
    planner.add_move(parse_words("G1 X10 F600"), 0);  // ends at 1 s
    planner.add_move(parse_words("G1 X20"), 0.5);     // queued in time
    EXPECT_EQ(planner.underruns(), 0);
    planner.add_move(parse_words("G1 X30"), 3.0);  // the planner was empty from 2 s
    EXPECT_EQ(planner.underruns(), 1);
}

}  // namespace
}  // namespace lamina
