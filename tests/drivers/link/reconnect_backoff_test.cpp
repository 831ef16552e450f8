// The reconnect back-off (drivers/link/reconnect_backoff.hpp): exponential
// growth from the first delay, capped, and starting over after a success.
#include "drivers/link/reconnect_backoff.hpp"

#include <gtest/gtest.h>

namespace lamina::link {
namespace {

using std::chrono::milliseconds;

TEST(ReconnectBackoff, DoublesTheWaitAfterEachFailedAttemptUpToTheCeiling) {
    ReconnectBackoff backoff({true, milliseconds(250), milliseconds(3000), 2});
    EXPECT_EQ(backoff.next_delay(), milliseconds(250));
    EXPECT_EQ(backoff.next_delay(), milliseconds(500));
    EXPECT_EQ(backoff.next_delay(), milliseconds(1000));
    EXPECT_EQ(backoff.next_delay(), milliseconds(2000));
    EXPECT_EQ(backoff.next_delay(), milliseconds(3000));
    EXPECT_EQ(backoff.next_delay(), milliseconds(3000));
    EXPECT_EQ(backoff.attempts(), 6);
}

TEST(ReconnectBackoff, StartsOverAfterASuccessfulReconnection) {
    ReconnectBackoff backoff({true, milliseconds(100), milliseconds(10000), 3});
    backoff.next_delay();
    backoff.next_delay();
    backoff.reset();
    EXPECT_EQ(backoff.next_delay(), milliseconds(100));
    EXPECT_EQ(backoff.next_delay(), milliseconds(300));
}

TEST(ReconnectBackoff, NeverOverflowsAfterManyAttempts) {
    ReconnectBackoff backoff({true, milliseconds(250), milliseconds(10000), 2});
    for (int i = 0; i < 5000; ++i) backoff.next_delay();
    EXPECT_EQ(backoff.next_delay(), milliseconds(10000));
}

TEST(ReconnectBackoff, AFactorBelowOneIsTakenAsAConstantWait) {
    ReconnectBackoff backoff({true, milliseconds(40), milliseconds(1000), 0.5});
    EXPECT_EQ(backoff.next_delay(), milliseconds(40));
    EXPECT_EQ(backoff.next_delay(), milliseconds(40));
}

}  // namespace
}  // namespace lamina::link
