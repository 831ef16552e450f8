// Pause parks the head above the print; resume returns exactly to where the
// print stopped with the E axis as the interrupted program expects.
#include "core/gcode/pause_script.hpp"

#include <gtest/gtest.h>

#include "tests/core/gcode/support/gcode_interpreter.hpp"

namespace lamina {
namespace {

PrintSettings park_settings() {
    PrintSettings s;
    s.park_x_mm = 5;
    s.park_y_mm = 200;
    s.park_lift_mm = 10;
    s.max_z_mm = 210;
    s.retract_length_mm = 0.8;
    return s;
}

TEST(PauseScript, PauseRetractsLiftsAndParks) {
    MachineState at;
    at.position = {100, 80, 12.2};
    at.e = 33.5;
    std::vector<std::string> program{"G90", "M82", "G92 E33.5", "G0 X100 Y80 Z12.2"};
    for (const std::string& line : pause_gcode(park_settings(), at)) program.push_back(line);
    testing::Program run = testing::interpret(program);
    ASSERT_TRUE(run.errors.empty()) << run.errors.front();
    EXPECT_EQ(run.moves.back().to.x, 5);
    EXPECT_EQ(run.moves.back().to.y, 200);
    EXPECT_NEAR(run.moves.back().to.z, 22.2, 1e-9);
    double e = 0;
    for (std::size_t i = 1; i < run.moves.size(); ++i) e += run.moves[i].e_delta;
    EXPECT_NEAR(e, -0.8, 1e-9);
}

TEST(PauseScript, LiftIsCappedAtTheTopOfTheVolume) {
    MachineState at;
    at.position = {100, 80, 205};
    bool capped = false;
    for (const std::string& line : pause_gcode(park_settings(), at)) capped = capped || line.rfind("G0 Z210 ", 0) == 0;
    EXPECT_TRUE(capped);
}

TEST(PauseScript, ResumeReturnsToThePositionAndRestoresAbsoluteE) {
    MachineState at;
    at.position = {100, 80, 12.2};
    at.e = 33.5;
    at.feed_mm_min = 1800;
    auto lines = resume_gcode(park_settings(), at);
    std::vector<std::string> program{"G90", "M82", "G92 E0", "G0 X5 Y200 Z22.2"};
    program.insert(program.end(), lines.begin(), lines.end());
    program.push_back("G1 X101 Y80 E33.6");  // the interrupted program continues
    testing::Program run = testing::interpret(program);
    ASSERT_TRUE(run.errors.empty()) << run.errors.front();
    EXPECT_NEAR(run.moves.back().from.x, 100, 1e-9);
    EXPECT_NEAR(run.moves.back().from.z, 12.2, 1e-9);
    EXPECT_NEAR(run.moves.back().e_delta, 0.1, 1e-9);
}

}  // namespace
}  // namespace lamina
