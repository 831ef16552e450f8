// Numbers in G-code are trimmed: no trailing zeros, no bare point, no "-0".
#include "core/gcode/number_format.hpp"

#include <gtest/gtest.h>

namespace lamina {
namespace {

TEST(NumberFormat, TrailingZerosAndPointAreTrimmed) {
    EXPECT_EQ(format_number(10.0, 3), "10");
    EXPECT_EQ(format_number(10.5, 3), "10.5");
    EXPECT_EQ(format_number(0.12345, 3), "0.123");
    EXPECT_EQ(format_number(-0.25, 3), "-0.25");
    EXPECT_EQ(format_number(1800, 0), "1800");
}

TEST(NumberFormat, NegativeZeroIsZero) {
    EXPECT_EQ(format_number(-0.0001, 3), "0");
    EXPECT_EQ(format_number(-0.0, 5), "0");
}

}  // namespace
}  // namespace lamina
