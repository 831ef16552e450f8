// The delivery engine (drivers/link/delivery_engine.hpp) driven with replies
// as strings and a fake clock (support/engine_harness.hpp): stopping: printer reset, fatal replies, emergency stop, pause.
#include "drivers/link/delivery_engine.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "drivers/link/framing.hpp"
#include "tests/drivers/link/support/engine_harness.hpp"

namespace lamina::link {
namespace {

using namespace std::chrono_literals;
using engine_test::Harness;
using engine_test::ListSource;
using engine_test::moves;
using engine_test::window_of;

TEST(DeliveryEngine, StartDuringAStreamFailsWithPrinterReset) {
    Harness h(window_of(3));
    ListSource source(moves(10));
    h.engine.start(source, h.now);
    h.reply("ok");
    h.reply("ok");
    const std::size_t mark = h.wire.size();
    h.reply("start");
    ASSERT_TRUE(h.failure);
    EXPECT_EQ(h.failure->reason, "printer reset");
    EXPECT_EQ(h.failure->last_acknowledged_n, 1);
    EXPECT_EQ(h.resets, 1);
    h.reply("ok");
    EXPECT_EQ(h.wire.size(), mark);
}

TEST(DeliveryEngine, AFatalReplyStopsSendingAtOnce) {
    Harness h(window_of(3));
    ListSource source(moves(10));
    h.engine.start(source, h.now);
    h.reply("ok");
    const std::size_t mark = h.wire.size();
    h.reply("Error:Thermal Runaway, system stopped! Heater_ID: bed");
    ASSERT_TRUE(h.failure);
    EXPECT_NE(h.failure->reason.find("Thermal Runaway"), std::string::npos);
    h.reply("ok");
    h.advance(60s);
    EXPECT_EQ(h.wire.size(), mark);
}

TEST(DeliveryEngine, EmergencyStopGoesAheadOfEverything) {
    Harness h(window_of(3));
    ListSource source(moves(10));
    h.engine.start(source, h.now);
    h.reply("ok");
    const long long next = h.engine.next_line_number();
    h.engine.emergency_stop();
    ASSERT_EQ(h.urgent.size(), 1u);
    EXPECT_EQ(h.urgent[0], "M112\n" + encode_line(next, "M112") + "\n" + encode_line(next + 1, "M104 S0") +
                               "\n" + encode_line(next + 2, "M140 S0") + "\n");
    ASSERT_TRUE(h.failure);
    EXPECT_EQ(h.failure->reason, "emergency stop");
}

TEST(DeliveryEngine, PauseStopsFeedingButStillAnswersResends) {
    Harness h(window_of(2));
    ListSource source(moves(10));
    h.engine.start(source, h.now);
    h.reply("ok");  // N1, N2 in flight
    h.engine.pause();
    EXPECT_EQ(h.engine.state(), StreamState::paused);
    const std::size_t mark = h.wire.size();
    h.reply("ok");
    EXPECT_EQ(h.wire.size(), mark);
    h.reply("Resend: 2");
    h.reply("ok");
    EXPECT_EQ(h.wire.size(), mark + 1);
    EXPECT_EQ(h.wire.back(), encode_line(2, "G1 X2") + "\n");
    h.reply("ok");
    EXPECT_EQ(h.wire.size(), mark + 1);
    h.engine.resume(h.now);
    EXPECT_EQ(h.wire.back(), encode_line(3, "G1 X3") + "\n");
}

}  // namespace
}  // namespace lamina::link
