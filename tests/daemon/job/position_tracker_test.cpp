// PositionTracker and the park scripts: pause lifts and parks from where the
// head is, resume returns there.
#include "daemon/job/position_tracker.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace lamina {
namespace {

TEST(PositionTracker, FollowsAbsoluteAndRelativeMoves) {
    PositionTracker t;
    for (const char* line : {"G28", "G90", "G1 X10 Y20 Z0.3 F1800", "G1 X12.5 E0.4", "G91", "G1 Z1", "G90"})
        t.observe(line);
    EXPECT_DOUBLE_EQ(t.position().x, 12.5);
    EXPECT_DOUBLE_EQ(t.position().y, 20);
    EXPECT_DOUBLE_EQ(t.position().z, 1.3);
    EXPECT_DOUBLE_EQ(t.position().feed_mm_min, 1800);
    EXPECT_TRUE(t.position().known);
    EXPECT_FALSE(t.position().relative_xyz);
}

TEST(PositionTracker, IgnoresWordsInsideOtherWords) {
    PositionTracker t;
    t.observe("G1 X5 Y6");
    t.observe("M117 XY");  // not a move
    EXPECT_DOUBLE_EQ(t.position().x, 5);
}

TEST(ParkScripts, PauseLiftsThenParksAndResumeComesBack) {
    HeadPosition at;
    at.x = 50;
    at.y = 60;
    at.z = 2.2;
    at.feed_mm_min = 2400;
    at.known = true;
    ParkSettings park;
    park.park_x_mm = 0;
    park.park_y_mm = 200;
    park.lift_mm = 10;
    EXPECT_EQ(pause_script(at, park),
              (std::vector<std::string>{"M400", "G91", "G1 Z10 F600", "G90", "G1 X0 Y200 F6000"}));
    EXPECT_EQ(resume_script(at, park), (std::vector<std::string>{"G1 X50 Y60 F6000", "G1 Z2.2 F600", "G1 F2400"}));
}

TEST(ParkScripts, RelativeExtrusionIsRestoredAfterG90) {
    HeadPosition at;
    at.relative_e = true;
    auto script = pause_script(at, ParkSettings{});
    auto g90 = std::find(script.begin(), script.end(), "G90");
    ASSERT_NE(g90, script.end());
    EXPECT_EQ(*(g90 + 1), "M83");
}

TEST(ParkScripts, CancelTurnsTheHeatersAndMotorsOff) {
    auto script = cancel_script(HeadPosition{}, ParkSettings{});
    for (const char* line : {"M104 S0", "M140 S0", "M84"})
        EXPECT_NE(std::find(script.begin(), script.end(), line), script.end()) << line;
}

}  // namespace
}  // namespace lamina
