// The delivery engine (drivers/link/delivery_engine.hpp) driven with replies
// as strings and a fake clock (support/engine_harness.hpp): exact resends and their coalescing, garbled and implausible requests, ok
// after resend present or absent, resend loops, requests outside the history.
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

TEST(DeliveryEngine, ResendReplaysTheExactBytesFromTheRequestedLine) {
    Harness h(window_of(3));
    ListSource source(moves(10));
    h.engine.start(source, h.now);
    h.reply("ok");  // M110
    h.reply("ok");  // N1; N2, N3 in flight
    const std::size_t mark = h.wire.size();
    h.reply("Error:checksum mismatch, Last Line: 1");
    h.reply("Resend: 2");
    h.reply("ok");
    ASSERT_GT(h.wire.size(), mark);
    EXPECT_EQ(h.wire[mark], encode_line(2, "G1 X2") + "\n");
    EXPECT_EQ(h.resends, (std::vector<long long>{2}));
    EXPECT_EQ(h.engine.lines_in_flight(), 1);  // fell back to one line
    h.reply("ok");
    EXPECT_EQ(h.wire.back(), encode_line(3, "G1 X3") + "\n");
}

// Marlin drains its buffer on an error and asks again for each line that was
// behind the bad one: replay once for all of them.
TEST(DeliveryEngine, CoalescesRequestsForTheSameLineFromLinesInFlight) {
    Harness h(window_of(4));
    ListSource source(moves(20));
    h.engine.start(source, h.now);
    h.reply("ok");  // M110; N1..N4 in flight
    for (int i = 0; i < 4; ++i) {
        h.reply(i == 0 ? "Error:checksum mismatch, Last Line: 0"
                       : "Error:Line Number is not Last Line Number+1, Last Line: 0");
        h.reply("Resend: 1");
        h.reply("ok");
    }
    EXPECT_EQ(h.times_sent(1), 2);
    for (int i = 0; i < 20; ++i) h.reply("ok");
    EXPECT_EQ(h.times_sent(1), 2);
    for (long long n = 2; n <= 20; ++n) EXPECT_EQ(h.times_sent(n), n <= 4 ? 2 : 1) << n;  // N2..N4 were behind it
    h.answer_confirmation();
    EXPECT_EQ(h.engine.state(), StreamState::idle);
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 20);
}

TEST(DeliveryEngine, CoalescesRepetierStyleTripleResends) {
    Harness h(window_of(4));
    ListSource source(moves(8));
    h.engine.start(source, h.now);
    h.reply("ok");
    h.reply("Error:checksum mismatch, Last Line: 0");
    h.reply("Resend: 1");
    h.reply("Resend: 1");
    h.reply("Resend: 1");
    h.reply("ok");
    EXPECT_EQ(h.times_sent(1), 2);
    EXPECT_EQ(h.resends.size(), 1u);
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 0);  // the one ok belongs to the resend
    for (int i = 0; i < 8; ++i) h.reply("ok");
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 8);
}

TEST(DeliveryEngine, AGarbledReplyWithLinesInFlightProbesAtOnce) {
    Harness h(window_of(1));
    ListSource source(moves(3));
    h.engine.start(source, h.now);
    h.reply("ok");    // M110; N1 in flight
    h.reply("o+");    // its ok, garbled
    ASSERT_EQ(h.wire.back(), encode_line(2, "M105") + "\n");
    h.reply("ok T:20.0 /0.0");
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 1);
    EXPECT_EQ(h.wire.back(), encode_line(3, "G1 X2") + "\n");
}

TEST(DeliveryEngine, AnOkRightAfterAnErrorBelongsToTheResendEvenIfTheResendIsGarbled) {
    EngineOptions options = window_of(3);
    options.ok_after_resend = OkAfterResend::yes;
    Harness h(options);
    ListSource source(moves(6));
    h.engine.start(source, h.now);
    h.reply("ok");  // M110; N1..N3 in flight
    h.reply("Error:checksum mismatch, Last Line: 0");
    h.reply("Resend: 1#");  // garbled
    h.reply("ok");
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 0);
}

TEST(DeliveryEngine, AGarbledResendLineIsReadFromTheErrorBeforeIt) {
    EngineOptions options = window_of(1);
    options.ok_after_resend = OkAfterResend::yes;
    Harness h(options);
    ListSource source(moves(3));
    h.engine.start(source, h.now);
    h.reply("ok");  // M110; N1 in flight
    h.reply("Error:checksum mismatch, Last Line: 0");
    h.reply("Rusend: 1");  // garbled
    EXPECT_EQ(h.times_sent(1), 2);
    h.reply("ok");  // the resend's
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 0);
    h.reply("ok");
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 1);
}

TEST(DeliveryEngine, TheOkOfAnIgnoredResendRequestIsNotCredit) {
    EngineOptions options = window_of(3);
    options.ok_after_resend = OkAfterResend::yes;
    Harness h(options);
    ListSource source(moves(6));
    h.engine.start(source, h.now);
    h.reply("ok");  // M110; N1..N3 in flight
    h.reply("Error:checksum mismatch, Last Line: 900");  // noise in both lines
    h.reply("Resend: 901");
    h.reply("ok");
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 0);
    EXPECT_EQ(h.engine.lines_in_flight(), 3);
}

TEST(DeliveryEngine, ALateOkAfterResendStillSettlesTheDialect) {
    EngineOptions options = window_of(3);
    options.ok_after_resend_wait = 50ms;
    Harness h(options);
    ListSource source(moves(6));
    h.engine.start(source, h.now);
    h.reply("ok");  // M110; N1..N3 in flight
    h.reply("Error:checksum mismatch, Last Line: 0");
    h.reply("Resend: 1");
    h.reply("ok");  // the very next line: the resend's, whatever the clock says
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 0);
    EXPECT_EQ(h.times_sent(1), 2);
}

TEST(DeliveryEngine, KeepsCreditExactWithoutOkAfterResend) {
    EngineOptions options = window_of(3);
    options.ok_after_resend_wait = 50ms;
    options.ok_after_resend = OkAfterResend::detect;
    Harness h(options);
    ListSource source(moves(6));
    h.engine.start(source, h.now);
    h.reply("ok");  // M110; N1..N3 in flight
    h.reply("Error:checksum mismatch, Last Line: 0");
    h.reply("Resend: 1");
    const std::size_t mark = h.wire.size();
    h.advance(20ms);
    EXPECT_EQ(h.wire.size(), mark);  // waiting briefly for an ok
    h.advance(40ms);
    ASSERT_EQ(h.wire.size(), mark + 1);
    EXPECT_EQ(h.wire.back(), encode_line(1, "G1 X1") + "\n");
    for (int i = 0; i < 6; ++i) h.reply("ok");
    h.answer_confirmation();
    EXPECT_EQ(h.engine.state(), StreamState::idle);
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 6);
    // The next resend does not wait: the dialect is known.
}

TEST(DeliveryEngine, OkAfterResendIsNotCountedAsCredit) {
    Harness h(window_of(3));
    ListSource source(moves(6));
    h.engine.start(source, h.now);
    h.reply("ok");  // M110
    h.reply("Resend: 1");
    h.reply("ok");  // belongs to the resend, not to a line
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 0);
    EXPECT_EQ(h.engine.lines_in_flight(), 1);
    h.reply("ok");
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 1);
}

TEST(DeliveryEngine, AChecksumErrorAfterTheReplayIsAGenuineNewRequest) {
    Harness h(window_of(4));
    ListSource source(moves(8));
    h.engine.start(source, h.now);
    h.reply("ok");  // N1..N4 in flight, N1 is corrupted; N2..N4 were flushed silently
    h.reply("Error:checksum mismatch, Last Line: 0");
    h.reply("Resend: 1");
    h.reply("ok");
    EXPECT_EQ(h.times_sent(1), 2);
    h.reply("Error:checksum mismatch, Last Line: 0");  // the replay was corrupted too
    h.reply("Resend: 1");
    h.reply("ok");
    EXPECT_EQ(h.times_sent(1), 3);
}

TEST(DeliveryEngine, StopsAResendLoop) {
    EngineOptions options = window_of(1);
    options.ok_after_resend = OkAfterResend::yes;
    Harness h(options);
    ListSource source(moves(3));
    h.engine.start(source, h.now);
    h.reply("ok");
    for (int i = 0; i < 30 && !h.failure; ++i) {
        h.reply("Error:checksum mismatch, Last Line: 0");
        h.reply("Resend: 1");
        h.reply("ok");
    }
    ASSERT_TRUE(h.failure);
    EXPECT_EQ(h.failure->reason, "resend loop at line 1");
    EXPECT_EQ(h.times_sent(1), 30);
    EXPECT_EQ(h.engine.state(), StreamState::failed);
}

TEST(DeliveryEngine, ARequestOutsideTheHistoryAbortsWithoutGuessing) {
    Harness h(window_of(3));
    ListSource source(moves(400));
    h.engine.start(source, h.now);
    for (int i = 0; i < 300; ++i) h.reply("ok");
    const std::size_t mark = h.wire.size();
    h.reply("Error:checksum mismatch, Last Line: 4");
    h.reply("Resend: 5");
    EXPECT_FALSE(h.failure) << "an agreeing error line is no evidence: noise can hit both";
    h.reply("Resend: 5");
    h.reply("Resend: 5");
    ASSERT_TRUE(h.failure);
    EXPECT_NE(h.failure->reason.find("resend outside history"), std::string::npos) << h.failure->reason;
    EXPECT_EQ(h.wire.size(), mark);
    h.engine.clear_failure();
    EXPECT_EQ(h.engine.state(), StreamState::idle);
}

TEST(DeliveryEngine, AnUncorroboratedImplausibleRequestIsTakenForNoise) {
    Harness h(window_of(3));
    ListSource source(moves(400));
    h.engine.start(source, h.now);
    for (int i = 0; i < 300; ++i) h.reply("ok");
    const std::size_t mark = h.wire.size();
    h.reply("Error:checksum mismatch, Last Line: 19");  // "299" and "300" garbled alike
    h.reply("Resend: 20");
    EXPECT_FALSE(h.failure);
    EXPECT_EQ(h.wire.size(), mark);
    h.reply("Resend: 20");
    EXPECT_FALSE(h.failure);
    h.reply("Resend: 20");  // three times in a row: the printer means it
    ASSERT_TRUE(h.failure);
    EXPECT_NE(h.failure->reason.find("resend outside history"), std::string::npos);
}

TEST(DeliveryEngine, ARequestForALineNeverSentIsOutsideTheHistory) {
    Harness h(window_of(3));
    ListSource source(moves(10));
    h.engine.start(source, h.now);
    h.reply("ok");  // M110
    h.reply("Resend: 50");
    EXPECT_FALSE(h.failure);
    h.reply("Error:Line Number is not Last Line Number+1, Last Line: 49");
    h.reply("Resend: 50");
    EXPECT_FALSE(h.failure) << "a never-sent line needs three requests in a row";
    h.reply("Resend: 50");
    ASSERT_TRUE(h.failure);
    EXPECT_NE(h.failure->reason.find("resend outside history"), std::string::npos);
}

// Marlin's Resend is always its Last Line + 1: when the number is garbled out
// of the plausible range, the error line just before it still says it.
TEST(DeliveryEngine, AResendNumberGarbledOutOfRangeIsReadFromTheErrorsLastLine) {
    EngineOptions options = window_of(3);
    options.ok_after_resend = OkAfterResend::yes;
    Harness h(options);
    ListSource source(moves(6));
    h.engine.start(source, h.now);
    h.reply("ok");  // M110; N1..N3 in flight
    h.reply("ok");  // N1; N4 goes
    h.reply("Error:checksum mismatch, Last Line: 1");
    h.reply("Resend: 902");  // "Resend: 2" with a flipped bit
    EXPECT_EQ(h.resends, (std::vector<long long>{2}));
    EXPECT_EQ(h.times_sent(2), 2);
    h.reply("ok");  // the resend's
    h.reply("ok");  // N2
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 2);
}

TEST(DeliveryEngine, AGarbledErrorLineLendsNoNumberToAnImplausibleRequest) {
    EngineOptions options = window_of(3);
    options.ok_after_resend = OkAfterResend::yes;
    Harness h(options);
    ListSource source(moves(6));
    h.engine.start(source, h.now);
    h.reply("ok");  // M110; N1..N3 in flight
    h.reply("Error:checksum mismatch, Last Line: 70");  // 70 + 1 is out of range too
    h.reply("Resend: 902");
    EXPECT_TRUE(h.resends.empty());
    EXPECT_EQ(h.times_sent(1), 1);
}

// N2 and N3 were taken out of flight by the request for 1 (stale: the
// printer had them), and only N1 went again: the request for 3 that follows
// says N2 got through, so the job counts it; it is not sent again.
TEST(DeliveryEngine, ALineTakenOutOfFlightIsCountedWhenALaterRequestPassesIt) {
    EngineOptions options = window_of(3);
    options.ok_after_resend = OkAfterResend::yes;
    Harness h(options);
    ListSource source(moves(3));
    h.engine.start(source, h.now);
    h.reply("ok");  // M110; N1..N3 in flight
    h.reply("Error:checksum mismatch, Last Line: 0");
    h.reply("Resend: 1");
    h.reply("ok");
    ASSERT_EQ(h.times_sent(1), 2);
    ASSERT_EQ(h.times_sent(2), 1);  // one line at a time after a resend
    h.reply("Error:Line Number is not Last Line Number+1, Last Line: 2");
    h.reply("Resend: 3");
    h.reply("ok");
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 2);
    h.reply("ok");  // N3
    EXPECT_EQ(h.engine.job_lines_acknowledged(), 3);
    EXPECT_EQ(h.times_sent(2), 1);
    h.answer_confirmation();
    EXPECT_EQ(h.engine.state(), StreamState::idle);
}

}  // namespace
}  // namespace lamina::link
