// Tracking the machine state from the lines the daemon streams.
#include "core/gcode/machine_state.hpp"

#include <gtest/gtest.h>

namespace lamina {
namespace {

TEST(MachineState, FollowsPositionEAndFeedInAbsoluteMode) {
    MachineState s;
    for (const char* line : {"M82", "G92 E0", "G0 X10 Y20 F9000", "G0 Z0.4", "G1 X12 Y20 E0.5 F1800", "G1 E-0.3 F2100"}) {
        track_line(s, line);
    }
    EXPECT_EQ(s.position.x, 12);
    EXPECT_EQ(s.position.y, 20);
    EXPECT_EQ(s.position.z, 0.4);
    EXPECT_DOUBLE_EQ(s.e, -0.3);
    EXPECT_TRUE(s.retracted);
    EXPECT_EQ(s.feed_mm_min, 2100);
}

TEST(MachineState, RelativeEAccumulatesAndUnretractClearsTheFlag) {
    MachineState s;
    for (const char* line : {"M83", "G1 E-5 F2700", "G1 E5", "G1 X1 Y1 E0.25 ; comment"}) track_line(s, line);
    EXPECT_TRUE(s.relative_e);
    EXPECT_FALSE(s.retracted);
    EXPECT_DOUBLE_EQ(s.e, 0.25);
}

TEST(MachineState, CommentsAndOtherCommandsChangeNothing) {
    MachineState s;
    track_line(s, ";G1 X5");
    track_line(s, "M104 S200");
    EXPECT_EQ(s.position.x, 0);
}

}  // namespace
}  // namespace lamina
