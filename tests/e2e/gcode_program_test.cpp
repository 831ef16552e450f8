// The e2e oracle's reduction of a G-code file to what the printer executes
// (support/gcode_program.hpp): comments, blank lines, line numbers and
// checksums never reach the mock's execution log.
#include "tests/e2e/support/gcode_program.hpp"

#include <gtest/gtest.h>

namespace lamina::e2e {
namespace {

TEST(GcodeProgram, CommentsAndBlankLinesAreNotCommands) {
    EXPECT_EQ(executable_command(";LAYER:3"), "");
    EXPECT_EQ(executable_command("   "), "");
    EXPECT_EQ(executable_command("G1 X5 Y2 E0.3 ; perimeter"), "G1 X5 Y2 E0.3");
}

TEST(GcodeProgram, LineNumbersAndChecksumsAreStripped) {
    EXPECT_EQ(executable_command("N12 G1 X5*71"), "G1 X5");
    EXPECT_EQ(executable_command("N0 M110 N0*125"), "M110 N0");
    EXPECT_EQ(executable_command("M117 3*4 done"), "M117 3*4 done") << "a '*' inside a message is kept";
}

TEST(GcodeProgram, AProgramKeepsTheCommandsInOrder) {
    EXPECT_EQ(executable_program(";FLAVOR:Marlin\nM140 S60\n\nG28 ; home\r\nN3 G1 Z0.2*9\n"),
              (std::vector<std::string>{"M140 S60", "G28", "G1 Z0.2"}));
}

}  // namespace
}  // namespace lamina::e2e
