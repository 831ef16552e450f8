// Framing and validation of host → printer lines (drivers/link/framing.hpp).
#include "drivers/link/framing.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"

namespace lamina::link {
namespace {

TEST(LineFraming, MatchesTheProtocolVectors) {
    EXPECT_EQ(encode_line(0, "M110 N0"), "N0 M110 N0*125");
    EXPECT_EQ(encode_line(0, "G0 X0"), "N0 G0 X0*97");
}

TEST(LineFraming, ChecksumIsTheXorOfEveryByteBeforeTheStar) {
    const std::string framed = encode_line(4711, "G1 X10.5 Y-3 E0.42 F1800");
    const std::size_t star = framed.rfind('*');
    ASSERT_NE(star, std::string::npos);
    int expected = 0;
    for (std::size_t i = 0; i < star; ++i) expected ^= static_cast<unsigned char>(framed[i]);
    EXPECT_EQ(framed.substr(star + 1), std::to_string(expected));
    EXPECT_EQ(framed.substr(0, star), "N4711 G1 X10.5 Y-3 E0.42 F1800");
}

TEST(LineFraming, NumbersStayExactFarPastSixteenBits) {
    for (long long n : {65535LL, 65536LL, 65537LL, 1000000LL, 4294967296LL, 99999999LL}) {
        const std::string framed = encode_line(n, "G1 X1");
        std::string prefix = "N";
        prefix += std::to_string(n);
        prefix += " G1 X1*";
        ASSERT_EQ(framed.substr(0, prefix.size()), prefix);
        EXPECT_EQ(std::stoi(framed.substr(prefix.size())), line_checksum(prefix.substr(0, prefix.size() - 1)));
    }
}

TEST(LineFraming, RefusesBodiesFirmwareWouldMisread) {
    for (const char* bad : {"", "G1 X1*3", "G1 (comment) X1", "M117 a\\b", "G1 X1\n", "G1\rX1",
                            "G1 X1 ;c", "M117 caf\xc3\xa9", "G1\tX1", " G1 X1"}) {
        EXPECT_THROW(encode_line(7, bad), InputError) << bad;
    }
}

TEST(LineFraming, RefusesAFramedLineLongerThanNinetyFiveBytes) {
    const std::string body = "M117 " + std::string(85, 'a');  // "N1 " + 90 + "*" + cs ≥ 96
    try {
        encode_line(1, body);
        FAIL() << "no error";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("more than Marlin's 95"), std::string::npos) << error.what();
    }
    EXPECT_LE(encode_line(1, "M117 " + std::string(83, 'a')).size(), kMaxFramedLineBytes);
}

TEST(LineValidation, StripsCommentsAndBlanks) {
    EXPECT_EQ(strip_comment("G1 X1 Y2 ; move to the corner"), "G1 X1 Y2");
    EXPECT_EQ(strip_comment("   ;LAYER:3"), "");
    EXPECT_EQ(strip_comment("M104 S200\r\n"), "M104 S200");
    EXPECT_EQ(prepare_gcode_line(";only a comment", "f line 1"), std::nullopt);
    EXPECT_EQ(prepare_gcode_line("", "f line 2"), std::nullopt);
    EXPECT_EQ(prepare_gcode_line("G28 ; home", "f line 3"), "G28");
}

TEST(LineValidation, ErrorNamesTheLineAndTheReason) {
    try {
        prepare_gcode_line("G1 X1 (inline)", "part.gcode line 17");
        FAIL() << "no error";
    } catch (const InputError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("part.gcode line 17"), std::string::npos) << message;
        EXPECT_NE(message.find("'('"), std::string::npos) << message;
    }
}

TEST(LineValidation, BudgetsForAnyLineNumberUpToEightDigits) {
    const std::string longest(kMaxBodyBytes, 'a');
    const std::string body = "M117 " + longest.substr(5);
    EXPECT_NO_THROW(validate_body(body, "x"));
    EXPECT_LE(encode_line(99999999, body).size(), kMaxFramedLineBytes);
    EXPECT_THROW(validate_body(body + "a", "x"), InputError);
}

}  // namespace
}  // namespace lamina::link
