// The delivery engine (drivers/link/delivery_engine.hpp) driven with replies
// as strings and a fake clock (support/engine_harness.hpp): deadlines and probes: quiet probes (short when the credit count is in doubt),
// missed deadlines, lost oks repaired, busy and temperature reports, wait.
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

// An error line puts the credit count in doubt: the short quiet time applies.
TEST(DeliveryEngine, ASilentPrinterAfterAResendIsProbedSoon) {
    EngineOptions options = window_of(4);
    options.quiet_probe_after = 1000ms;
    options.doubtful_quiet_probe_after = 150ms;
    Harness h(options);
    ListSource source(moves(8));
    h.engine.start(source, h.now);
    h.reply("ok");
    h.reply("Error:checksum mismatch, Last Line: 0");  // the resend request itself is lost
    const std::size_t mark = h.wire.size();
    h.advance(149ms);
    EXPECT_EQ(h.wire.size(), mark);
    h.advance(2ms);
    ASSERT_EQ(h.wire.size(), mark + 1);
    EXPECT_NE(h.wire.back().find(" M105*"), std::string::npos);
    h.reply("Error:Line Number is not Last Line Number+1, Last Line: 0");
    h.reply("Resend: 1");
    h.reply("ok");
    EXPECT_EQ(h.times_sent(1), 2);
}

TEST(DeliveryEngine, MissedDeadlineProbesWithANumberedM105ThreeTimesThenGivesUp) {
    EngineOptions options = window_of(3);
    options.deadlines.ordinary = 100ms;
    Harness h(options);
    ListSource source(moves(10));
    h.engine.start(source, h.now);
    h.reply("ok");
    const std::size_t mark = h.wire.size();
    h.advance(99ms);
    EXPECT_EQ(h.wire.size(), mark);
    for (int probe = 1; probe <= 3; ++probe) {
        h.advance(2ms);
        ASSERT_EQ(h.wire.size(), mark + static_cast<std::size_t>(probe));
        EXPECT_NE(h.wire.back().find(" M105*"), std::string::npos) << h.wire.back();
        EXPECT_EQ(h.wire.back()[0], 'N');
        h.advance(98ms);
    }
    EXPECT_FALSE(h.failure);
    h.advance(5ms);
    ASSERT_TRUE(h.failure);
    EXPECT_NE(h.failure->reason.find("printer unresponsive"), std::string::npos);
    EXPECT_EQ(h.failure->last_acknowledged_n, 0);  // only the M110 was answered
}

TEST(DeliveryEngine, AProbeAnswerRecoversALostOkWithoutSkippingOrDoubling) {
    EngineOptions options = window_of(1);
    options.deadlines.ordinary = 100ms;
    Harness h(options);
    ListSource source(moves(3));
    h.engine.start(source, h.now);
    h.reply("ok");  // M110; N1 in flight, its ok is lost
    h.advance(150ms);
    const std::string probe = h.wire.back();
    ASSERT_EQ(probe, encode_line(2, "M105") + "\n");
    h.reply("ok T:20.0 /0.0 B:20.0 /0.0 @:0 B@:0");
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 1);
    EXPECT_EQ(h.wire.back(), encode_line(3, "G1 X2") + "\n");
    h.reply("ok");
    h.reply("ok");
    h.answer_confirmation();
    EXPECT_EQ(h.engine.state(), StreamState::idle);
    EXPECT_EQ(h.times_sent(1), 1);
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 3);
}

TEST(DeliveryEngine, AdvancedOkLineNumberRepairsALostOk) {
    Harness h(window_of(3));
    ListSource source(moves(6));
    h.engine.start(source, h.now);
    h.reply("ok N0 P15 B3");
    h.reply("ok N2 P15 B3");  // the ok of N1 was lost
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 2);
    EXPECT_EQ(h.engine.lines_in_flight(), 3);
}

TEST(DeliveryEngine, HomingGetsItsLongDeadline) {
    EngineOptions options = window_of(1);
    options.deadlines.ordinary = 100ms;
    options.deadlines.homing = 1000ms;
    options.quiet_probe_after = 10s;
    Harness h(options);
    ListSource source({"G28", "G1 X1"});
    h.engine.start(source, h.now);
    h.reply("ok");
    const std::size_t mark = h.wire.size();
    h.advance(900ms);
    EXPECT_EQ(h.wire.size(), mark);
    h.advance(200ms);
    EXPECT_EQ(h.wire.size(), mark + 1);  // the probe
}

TEST(DeliveryEngine, BusyAndTemperatureReportsExtendTheDeadlines) {
    EngineOptions options = window_of(1);
    options.deadlines.ordinary = 100ms;
    Harness h(options);
    ListSource source({"M109 S210", "G1 X1"});
    h.engine.start(source, h.now);
    h.reply("ok");
    const std::size_t mark = h.wire.size();
    for (int i = 0; i < 20; ++i) {
        h.advance(80ms);
        h.reply(i % 2 ? " T:100.0 /210.0 B:20.0 /0.0 @:127 B@:0" : "T:101.0 E:0 W:?");
    }
    EXPECT_EQ(h.wire.size(), mark);  // 1.6 s of heating, no probe
    h.reply("ok");
    for (int i = 0; i < 5; ++i) {
        h.advance(80ms);
        h.reply("echo:busy: processing");
    }
    EXPECT_FALSE(h.failure);
    EXPECT_EQ(h.temperature_reports, 20);
}

TEST(DeliveryEngine, TemperatureReportsDoNotExtendAnOrdinaryCommand) {
    EngineOptions options = window_of(1);
    options.deadlines.ordinary = 100ms;
    Harness h(options);
    ListSource source({"G1 X1"});
    h.engine.start(source, h.now);
    h.reply("ok");
    const std::size_t mark = h.wire.size();
    h.advance(60ms);
    h.reply("T:20.0 /0.0");
    h.advance(60ms);
    EXPECT_EQ(h.wire.size(), mark + 1);
}

TEST(DeliveryEngine, WaitWithLinesInFlightMeansALostOkAndProbes) {
    Harness h(window_of(3));
    ListSource source(moves(2));
    h.engine.start(source, h.now);
    h.reply("ok");
    h.reply("ok");  // N1; the ok of N2 is lost
    h.reply("wait");
    EXPECT_EQ(h.wire.back(), encode_line(3, "M105") + "\n");
    h.reply("wait");  // one probe at a time
    EXPECT_EQ(h.times_sent(3), 1);
    h.reply("ok T:20.0 /0.0");
    h.answer_confirmation();
    EXPECT_EQ(h.engine.state(), StreamState::idle);
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 2);
}

// Nothing suspicious: a printer with a full planner may take long to ok.
TEST(DeliveryEngine, AQuietPrinterWithNothingSuspiciousIsProbedAfterTheLongQuietTime) {
    EngineOptions options = window_of(1);
    options.quiet_probe_after = 1000ms;
    options.doubtful_quiet_probe_after = 150ms;
    Harness h(options);
    ListSource source(moves(3));
    h.engine.start(source, h.now);
    h.reply("ok");  // M110; N1 in flight
    const std::size_t mark = h.wire.size();
    h.advance(999ms);
    EXPECT_EQ(h.wire.size(), mark);
    h.advance(2ms);
    ASSERT_EQ(h.wire.size(), mark + 1);
    EXPECT_EQ(h.wire.back(), encode_line(2, "M105") + "\n");
}

// An ignored (implausible) request: the printer asked for something, and the
// host does not know what; silence after it is probed soon.
TEST(DeliveryEngine, AfterAnIgnoredResendRequestTheShortQuietTimeApplies) {
    EngineOptions options = window_of(1);
    options.quiet_probe_after = 1000ms;
    options.doubtful_quiet_probe_after = 150ms;
    Harness h(options);
    ListSource source(moves(3));
    h.engine.start(source, h.now);
    h.reply("ok");  // M110; N1 in flight
    h.reply("Resend: 977");
    const std::size_t mark = h.wire.size();
    h.advance(149ms);
    EXPECT_EQ(h.wire.size(), mark);
    h.advance(2ms);
    ASSERT_EQ(h.wire.size(), mark + 1);
    EXPECT_EQ(h.wire.back(), encode_line(2, "M105") + "\n");
}

// The short quiet time is at least four acknowledgement latencies: a slow or
// loaded link is not probed before its oks could have come.
TEST(DeliveryEngine, TheShortQuietTimeFollowsTheObservedAcknowledgementLatency) {
    EngineOptions options = window_of(1);
    options.quiet_probe_after = 1000ms;
    options.doubtful_quiet_probe_after = 150ms;
    Harness h(options);
    ListSource source(moves(10));
    h.engine.start(source, h.now);
    for (int i = 0; i < 4; ++i) {  // every ok 100 ms after its line
        h.advance(100ms);
        h.reply("ok");
    }
    h.reply("Resend: 977");
    const std::size_t mark = h.wire.size();
    h.advance(399ms);
    EXPECT_EQ(h.wire.size(), mark);
    h.advance(2ms);
    ASSERT_EQ(h.wire.size(), mark + 1);
    EXPECT_NE(h.wire.back().find(" M105*"), std::string::npos);
}

}  // namespace
}  // namespace lamina::link
