// The delivery engine (drivers/link/delivery_engine.hpp) driven with replies
// as strings and a fake clock: numbering, windows, exact resends and their
// coalescing, ok-after-resend present or absent, resend loops, deadlines and
// probes, wait, reset, fatal replies, emergency stop.
#include "drivers/link/delivery_engine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <string>
#include <vector>

#include "drivers/link/framing.hpp"

namespace lamina::link {
namespace {

using namespace std::chrono_literals;

class ListSource : public LineSource {
public:
    explicit ListSource(std::vector<std::string> lines) : lines_(lines.begin(), lines.end()) {}
    std::optional<std::string> next() override {
        if (lines_.empty()) return std::nullopt;
        std::string line = lines_.front();
        lines_.pop_front();
        return line;
    }
    bool exhausted() const override { return lines_.empty() && closed; }
    void add(std::string line) { lines_.push_back(std::move(line)); }
    bool closed = true;

private:
    std::deque<std::string> lines_;
};

std::vector<std::string> moves(int count) {
    std::vector<std::string> lines;
    for (int i = 1; i <= count; ++i) lines.push_back("G1 X" + std::to_string(i));
    return lines;
}

struct Harness {
    explicit Harness(EngineOptions options = {}) : engine(options, events()) {}

    EngineEvents events() {
        EngineEvents e;
        e.write = [this](std::string bytes) { wire.push_back(std::move(bytes)); };
        e.write_urgent = [this](std::string bytes) { urgent.push_back(std::move(bytes)); };
        e.failed = [this](const StreamFailure& f) { failure = f; };
        e.resend = [this](long long n) { resends.push_back(n); };
        e.temperatures = [this](const Temperatures&) { ++temperature_reports; };
        e.printer_reset = [this] { ++resets; };
        return e;
    }
    void reply(std::string_view line) { engine.on_line(line, now); }
    // After a fault the stream ends only once the printer answers an M114
    // barrier sent after every line: its position report proves them all.
    void answer_confirmation() {
        ASSERT_EQ(engine.state(), StreamState::draining);
        ASSERT_NE(wire.back().find(" M114*"), std::string::npos) << wire.back();
        reply("X:0.00 Y:0.00 Z:0.00 E:0.00 Count X:0 Y:0 Z:0");
        reply("ok");
    }
    void advance(Duration d) {
        now += d;
        engine.on_tick(now);
    }
    // How often the line numbered n went over the wire.
    int times_sent(long long n) const {
        std::string prefix = "N";
        prefix += std::to_string(n);
        prefix += ' ';
        return static_cast<int>(std::count_if(wire.begin(), wire.end(),
                                              [&](const std::string& w) { return w.rfind(prefix, 0) == 0; }));
    }
    std::vector<std::string> sent_since(std::size_t index) const {
        return {wire.begin() + static_cast<long>(index), wire.end()};
    }

    TimePoint now{};
    std::vector<std::string> wire, urgent;
    std::vector<long long> resends;
    std::optional<StreamFailure> failure;
    int temperature_reports = 0;
    int resets = 0;
    DeliveryEngine engine;
};

EngineOptions window_of(int lines) {
    EngineOptions options;
    options.flow.max_lines = lines;
    options.flow.max_bytes = 1000;
    return options;
}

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
    h.reply("Error:checksum mismatch, Last Line: 0");
    h.reply("Resend: 901");  // "Resend: 1" with a flipped bit: noise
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

TEST(DeliveryEngine, ASilentPrinterAfterAResendIsProbedSoon) {
    EngineOptions options = window_of(4);
    options.quiet_probe_after = 200ms;
    Harness h(options);
    ListSource source(moves(8));
    h.engine.start(source, h.now);
    h.reply("ok");
    h.reply("Error:checksum mismatch, Last Line: 0");  // the resend request itself is lost
    const std::size_t mark = h.wire.size();
    h.advance(199ms);
    EXPECT_EQ(h.wire.size(), mark);
    h.advance(2ms);
    ASSERT_EQ(h.wire.size(), mark + 1);
    EXPECT_NE(h.wire.back().find(" M105*"), std::string::npos);
    h.reply("Error:Line Number is not Last Line Number+1, Last Line: 0");
    h.reply("Resend: 1");
    h.reply("ok");
    EXPECT_EQ(h.times_sent(1), 2);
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
    h.reply("Error:checksum mismatch, Last Line: 299");
    h.reply("Resend: 20");  // "Resend: 300" garbled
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
