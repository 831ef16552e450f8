// History of framed lines for exact resends (drivers/link/send_history.hpp).
#include "drivers/link/send_history.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace lamina::link {
namespace {

TEST(SendHistory, CapacityIsAtLeast256AndFourWindows) {
    EXPECT_EQ(SendHistory::capacity_for_window(1), 256u);
    EXPECT_EQ(SendHistory::capacity_for_window(3), 256u);
    EXPECT_EQ(SendHistory::capacity_for_window(100), 400u);
}

TEST(SendHistory, ReturnsLinesByteForByteAndForgetsTheOldest) {
    SendHistory history(4);
    for (long long n = 10; n < 16; ++n) history.record(n, std::to_string(n).insert(0, 1, 'N').append(" G1*1"), n % 2 == 0 ? 1 : 0);
    EXPECT_EQ(history.oldest(), 12);
    EXPECT_EQ(history.newest(), 15);
    EXPECT_FALSE(history.contains(11));
    EXPECT_EQ(history.line(13), "N13 G1*1");
    EXPECT_EQ(history.tag(14), 1);
    EXPECT_THROW(history.line(16), std::out_of_range);
}

TEST(SendHistory, RenumberingStartsAFreshHistory) {
    SendHistory history(8);
    history.record(5, "a");
    history.record(6, "b");
    history.record(0, "N0 M110 N0*125");
    EXPECT_FALSE(history.contains(5));
    EXPECT_EQ(history.oldest(), 0);
    EXPECT_EQ(history.size(), 1u);
}

TEST(SendHistory, KeepsNumbersPastSixteenBits) {
    SendHistory history(256);
    for (long long n = 70000; n < 70300; ++n) history.record(n, std::to_string(n));
    EXPECT_EQ(history.line(70299), "70299");
    EXPECT_EQ(history.oldest(), 70044);
}

}  // namespace
}  // namespace lamina::link
