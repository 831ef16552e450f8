// The PROTOCOL framing rules are enforced when a line is produced, and the
// error names the line.
#include "core/gcode/line_rules.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace lamina {
namespace {

std::string error_of(const std::string& line) {
    try {
        validate_gcode_line(line);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(LineRules, OrdinaryCommandsAndCommentLinesPass) {
    EXPECT_EQ(error_of("G1 X10.5 Y3 E0.12345 F1800"), "");
    EXPECT_EQ(error_of(";LAYER:3"), "");
    EXPECT_EQ(error_of("M104 S210 ; heat"), "");
}

TEST(LineRules, AsteriskIsRejectedNamingTheLine) {
    EXPECT_EQ(error_of("M117 a*b"), "G-code line 'M117 a*b': contains '*' (the checksum separator)");
}

TEST(LineRules, NonPrintableBytesAndLineBreaksAreRejected) {
    EXPECT_NE(error_of("M117 caf\xc3\xa9"), "");
    EXPECT_NE(error_of("G1 X1\r"), "");
    EXPECT_NE(error_of("G1 X1\nG1 X2"), "");
    EXPECT_NE(error_of("M117 (x)"), "");
}

TEST(LineRules, EmptyOrBlankCommandIsRejected) {
    EXPECT_NE(error_of(""), "");
    EXPECT_NE(error_of("   ; only a comment after blanks"), "");
}

TEST(LineRules, FramedLengthIsCheckedForTheWidestLineNumber) {
    // N + 10 digits + ' ' + command + '*' + 3 digits + '\n' = command + 17 bytes.
    const std::string longest = "M117 " + std::string(78 - 5, 'a');
    EXPECT_EQ(worst_case_framed_length(longest), 95u);
    EXPECT_EQ(error_of(longest), "");
    const std::string too_long = longest + "a";
    EXPECT_EQ(error_of(too_long), "G-code line '" + too_long + "': framed length 96 bytes exceeds 95");
}

TEST(LineRules, CommentIsNotPartOfTheFramedCommand) {
    EXPECT_EQ(command_text("G1 X1   ; a comment"), "G1 X1");
    EXPECT_EQ(error_of("G1 X1 ;" + std::string(200, 'c')), "");
}

}  // namespace
}  // namespace lamina
