// The delivery engine (drivers/link/delivery_engine.hpp) driven with replies
// as strings and a fake clock (support/engine_harness.hpp): numbering and framing from the source, the M110 renumbering going alone until
// proven, the line window, ping-pong, extra oks.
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

TEST(DeliveryEngine, StartsWithM110AndNumbersTheSourceFromOne) {
    Harness h(window_of(1));
    ListSource source({"G28", "G1 X1"});
    h.engine.start(source, h.now);
    ASSERT_EQ(h.wire, (std::vector<std::string>{"N0 M110 N0*125\n"}));
    h.reply("ok");
    h.reply("ok");
    h.reply("ok");
    EXPECT_EQ(h.wire.at(1), encode_line(1, "G28") + "\n");
    EXPECT_EQ(h.wire.at(2), encode_line(2, "G1 X1") + "\n");
    EXPECT_EQ(h.engine.state(), StreamState::idle);
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 2);
    EXPECT_EQ(h.engine.last_acknowledged_n(), 2);
}

TEST(DeliveryEngine, KeepsExactlyTheWindowInFlight) {
    Harness h(window_of(3));
    ListSource source(moves(10));
    h.engine.start(source, h.now);
    h.reply("ok");  // M110
    EXPECT_EQ(h.wire.size(), 4u);
    EXPECT_EQ(h.engine.lines_in_flight(), 3);
    h.reply("ok");
    EXPECT_EQ(h.wire.size(), 5u);
    EXPECT_EQ(h.engine.lines_in_flight(), 3);
}

// While the M110 is unanswered, "Resend: <old counter + 1>" means it was lost;
// a job line numbered like that must not be on its way at the same time.
TEST(DeliveryEngine, TheRenumberingGoesAloneUntilAcknowledged) {
    Harness h(window_of(3));
    ListSource source(moves(10));
    h.engine.start(source, h.now);
    EXPECT_EQ(h.wire, (std::vector<std::string>{"N0 M110 N0*125\n"}));
    h.reply("ok");
    EXPECT_EQ(h.wire.size(), 4u);
}

TEST(DeliveryEngine, AGarbledLineBeforeTheRenumberingsOkIsSettledByAProbe) {
    Harness h(window_of(3));
    ListSource first(moves(2));
    h.engine.start(first, h.now);
    for (int i = 0; i < 3; ++i) h.reply("ok");
    ASSERT_EQ(h.engine.state(), StreamState::idle);  // the printer's counter is at 2
    ListSource source(moves(10));
    const std::size_t mark = h.wire.size();
    h.engine.start(source, h.now);
    h.reply("Rese#d: 3");  // garbled: perhaps the M110 was refused
    ASSERT_EQ(h.wire.back(), encode_line(1, "M105") + "\n");  // probed at once
    h.reply("Resend: 3");  // the old counter: the M110 was lost
    h.reply("ok");
    h.reply("ok");         // the replayed M110, with nothing garbled since: proven
    h.reply("ok T:20.0 /0.0");  // the replayed probe
    EXPECT_EQ(h.sent_since(mark),
              (std::vector<std::string>{"N0 M110 N0*125\n", encode_line(1, "M105") + "\n", "N0 M110 N0*125\n",
                                        encode_line(1, "M105") + "\n", encode_line(2, "G1 X1") + "\n"}));
}

TEST(DeliveryEngine, PingPongSendsOneLineAtATime) {
    EngineOptions options = window_of(4);
    options.ping_pong = true;
    Harness h(options);
    ListSource source(moves(5));
    h.engine.start(source, h.now);
    EXPECT_EQ(h.wire.size(), 1u);
    h.reply("ok");
    EXPECT_EQ(h.wire.size(), 2u);
}

TEST(DeliveryEngine, ExtraOksNeverRaiseCreditAboveTheWindow) {
    Harness h(window_of(2));
    ListSource source(moves(1));
    source.closed = false;
    h.engine.start(source, h.now);  // M110 and N1 in flight
    for (int i = 0; i < 5; ++i) h.reply("ok");  // three more oks than lines
    EXPECT_EQ(h.engine.lines_in_flight(), 0);
    for (int i = 2; i <= 6; ++i) source.add("G1 X" + std::to_string(i));
    h.engine.pump(h.now);
    EXPECT_EQ(h.engine.lines_in_flight(), 2);
}

TEST(DeliveryEngine, PullsFromTheSourceAsSoonAsLinesArrive) {
    Harness h(window_of(3));
    ListSource source({});
    source.closed = false;
    h.engine.start(source, h.now);
    h.reply("ok");
    EXPECT_EQ(h.engine.state(), StreamState::streaming);
    source.add("G1 X1");
    source.add("G1 X2");
    h.engine.pump(h.now);
    EXPECT_EQ(h.engine.lines_in_flight(), 2);
    source.closed = true;
    h.reply("ok");
    h.reply("ok");
    EXPECT_EQ(h.engine.state(), StreamState::idle);
}

TEST(DeliveryEngine, AnInvalidLineFailsTheStreamNamingIt) {
    Harness h(window_of(3));
    ListSource source({"G1 X1", "G1 X2 (oops)"});
    h.engine.start(source, h.now);
    h.reply("ok");  // M110
    ASSERT_TRUE(h.failure);
    EXPECT_NE(h.failure->reason.find("G1 X2 (oops)"), std::string::npos) << h.failure->reason;
}

TEST(DeliveryEngine, ALostRenumberingIsReplayed) {
    Harness h(window_of(1));
    ListSource first(moves(2));
    h.engine.start(first, h.now);
    for (int i = 0; i < 3; ++i) h.reply("ok");
    ASSERT_EQ(h.engine.state(), StreamState::idle);
    ListSource second(moves(1));
    h.engine.start(second, h.now);  // N0 M110 N0 again; the printer expects 3
    h.reply("Error:checksum mismatch, Last Line: 2");
    h.reply("Resend: 3");
    h.reply("ok");
    EXPECT_FALSE(h.failure);
    EXPECT_EQ(h.times_sent(0), 3);  // twice in the first stream's numbering? no: once there, twice here
}

// The last stream's trailing barrier was refused, so the printer wants 8
// while the link's counter is at 9: until the M110 is answered, any request
// replays from it (only the M110 and probes are out, so nothing runs twice).
TEST(DeliveryEngine, WhileTheRenumberingIsUnprovenAnyRequestReplaysTheM110) {
    Harness h(window_of(3));
    ListSource first(moves(8));
    h.engine.start(first, h.now);
    while (h.engine.state() != StreamState::idle) h.reply("ok");
    ListSource source(moves(4));
    const std::size_t mark = h.wire.size();
    h.engine.start(source, h.now);
    h.reply("Error:checksum mismatch, Last Line: 7");
    h.reply("Resend: 8");
    h.reply("ok");
    EXPECT_FALSE(h.failure);
    EXPECT_EQ(h.sent_since(mark), (std::vector<std::string>{"N0 M110 N0*125\n", "N0 M110 N0*125\n"}));
    h.reply("ok");  // the replayed M110: job lines follow (one at a time after a resend)
    EXPECT_EQ(h.wire.back(), encode_line(1, "G1 X1") + "\n");
}

TEST(DeliveryEngine, NumbersPastSixteenBitsStayConsecutive) {
    EngineOptions options = window_of(3);
    Harness h(options);
    ListSource source(moves(70000));
    h.engine.start(source, h.now);
    while (h.engine.state() != StreamState::idle) h.reply("ok");
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 70000);
    EXPECT_EQ(h.wire.back(), encode_line(70000, "G1 X70000") + "\n");
}

}  // namespace
}  // namespace lamina::link
