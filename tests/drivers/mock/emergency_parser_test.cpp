// The emergency parser: M112 recognised byte by byte, with or without a
// line number, and nothing else.
#include "drivers/mock/emergency_parser.hpp"

#include <gtest/gtest.h>

namespace lamina {
namespace {

int hits(const std::string& bytes) {
    EmergencyParser parser;
    int count = 0;
    for (char c : bytes) count += parser.feed(c);
    return count;
}

TEST(EmergencyParser, FiresOnRawM112) {
    EXPECT_EQ(hits("M112\n"), 1);
}

TEST(EmergencyParser, FiresOnNumberedM112WithChecksum) {
    EXPECT_EQ(hits("N12 M112*45\n"), 1);
}

TEST(EmergencyParser, FiresOnlyAtTheEndOfTheLine) {
    EmergencyParser parser;
    for (char c : std::string("M112")) EXPECT_FALSE(parser.feed(c));
    EXPECT_TRUE(parser.feed('\n'));
}

TEST(EmergencyParser, IgnoresOtherCommands) {
    EXPECT_EQ(hits("M1120\nG1 X1 M112\nM11\nM105\n"), 0);
}

}  // namespace
}  // namespace lamina
