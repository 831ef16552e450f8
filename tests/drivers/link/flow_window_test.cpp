// Lines-and-bytes flow control (drivers/link/flow_window.hpp).
#include "drivers/link/flow_window.hpp"

#include <gtest/gtest.h>

namespace lamina::link {
namespace {

TEST(FlowWindow, BoundedByLines) {
    FlowWindow window({.max_lines = 3, .max_bytes = 1000, .recovery_acks = 8});
    for (int n = 1; n <= 3; ++n) {
        ASSERT_TRUE(window.may_send(20));
        window.on_sent(n, 20);
    }
    EXPECT_FALSE(window.may_send(20));
    EXPECT_EQ(window.acknowledge_oldest(), 1);
    EXPECT_TRUE(window.may_send(20));
}

TEST(FlowWindow, BoundedByBytes) {
    FlowWindow window({.max_lines = 8, .max_bytes = 128, .recovery_acks = 8});
    window.on_sent(1, 60);
    window.on_sent(2, 60);
    EXPECT_FALSE(window.may_send(9));
    EXPECT_TRUE(window.may_send(8));
    EXPECT_EQ(window.bytes_in_flight(), 120u);
}

TEST(FlowWindow, AnEmptyWindowTakesOneLineHoweverLong) {
    FlowWindow window({.max_lines = 3, .max_bytes = 10, .recovery_acks = 8});
    EXPECT_TRUE(window.may_send(96));
}

TEST(FlowWindow, PingPongIsAWindowOfOne) {
    FlowWindow window({.max_lines = 1, .max_bytes = 128, .recovery_acks = 8});
    window.on_sent(1, 10);
    EXPECT_FALSE(window.may_send(10));
}

TEST(FlowWindow, ExtraOksNeverRaiseCreditAboveTheWindow) {
    FlowWindow window({.max_lines = 2, .max_bytes = 1000, .recovery_acks = 8});
    EXPECT_EQ(window.acknowledge_oldest(), std::nullopt);
    EXPECT_EQ(window.acknowledge_oldest(), std::nullopt);
    window.on_sent(1, 10);
    window.on_sent(2, 10);
    EXPECT_FALSE(window.may_send(10));
}

TEST(FlowWindow, AdvancedOkBufferFieldCapsTheWindow) {
    FlowWindow window({.max_lines = 3, .max_bytes = 1000, .recovery_acks = 8});
    window.on_buffer_free(1);
    EXPECT_EQ(window.effective_lines(), 1);
    window.on_buffer_free(7);
    EXPECT_EQ(window.effective_lines(), 3);
}

TEST(FlowWindow, FallsBackToOneLineAfterAResendAndStepsBackUp) {
    FlowWindow window({.max_lines = 3, .max_bytes = 1000, .recovery_acks = 2});
    window.fall_back();
    EXPECT_EQ(window.effective_lines(), 1);
    long long n = 0;
    auto clean_ack = [&] {
        window.on_sent(++n, 10);
        window.acknowledge_oldest();
    };
    clean_ack();
    EXPECT_EQ(window.effective_lines(), 1);
    clean_ack();
    EXPECT_EQ(window.effective_lines(), 2);
    clean_ack();
    clean_ack();
    EXPECT_EQ(window.effective_lines(), 3);
    clean_ack();
    clean_ack();
    EXPECT_EQ(window.effective_lines(), 3);
}

TEST(FlowWindow, ForgetFromDropsTheLinesToBeResent) {
    FlowWindow window({.max_lines = 4, .max_bytes = 1000, .recovery_acks = 8});
    for (int n = 5; n <= 8; ++n) window.on_sent(n, 10);
    EXPECT_EQ(window.forget_from(6), 3);
    EXPECT_EQ(window.lines_in_flight(), 0);
    EXPECT_EQ(window.bytes_in_flight(), 0u);
}

TEST(FlowWindow, AcknowledgeThroughALineNumber) {
    FlowWindow window({.max_lines = 4, .max_bytes = 1000, .recovery_acks = 8});
    for (int n = 1; n <= 4; ++n) window.on_sent(n, 10);
    EXPECT_EQ(window.acknowledge_through(3), 3);
    EXPECT_EQ(window.in_flight().front().n, 4);
}

}  // namespace
}  // namespace lamina::link
