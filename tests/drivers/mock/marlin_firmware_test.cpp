// The Marlin firmware model, driven without a pty: exact replies for every
// check, the receive buffer and command ring, planner timing, keepalive,
// heaters, M112 through the emergency parser, M115, ADVANCED_OK and the
// line-level faults.
#include "drivers/mock/marlin_firmware.hpp"

#include <gtest/gtest.h>

#include "tests/drivers/mock/support/firmware_harness.hpp"

namespace lamina {
namespace {

using test::FirmwareHarness;
using test::frame_line;
using Lines = std::vector<std::string>;

FirmwareConfig with_faults(const std::string& spec) {
    FirmwareConfig config;
    config.faults = parse_fault_spec(spec);
    return config;
}

TEST(MarlinFirmware, BootsWithTheStartBanner) {
    FirmwareHarness h;
    h.firmware.power_on(0);
    ASSERT_GE(h.replies.size(), 2u);
    EXPECT_EQ(h.replies[0], "start");
    EXPECT_EQ(h.replies[1].rfind("echo:Marlin ", 0), 0u);
}

TEST(MarlinFirmware, AcknowledgesEachCommandWithOkAndLogsIt) {
    FirmwareHarness h;
    h.boot();
    h.feed("N0 M110 N0*125\n");
    h.line(1, "G90");
    h.feed("G92 E0\n");
    EXPECT_EQ(h.take_replies(), (Lines{"ok", "ok", "ok"}));
    auto executed = h.executed();
    ASSERT_EQ(executed.size(), 3u);
    EXPECT_EQ(executed[0].n, 0);
    EXPECT_EQ(executed[0].cmd, "M110 N0");
    EXPECT_EQ(executed[1].n, 1);
    EXPECT_EQ(executed[1].cmd, "G90");
    EXPECT_FALSE(executed[2].n.has_value());
    EXPECT_EQ(executed[2].cmd, "G92 E0");
}

TEST(MarlinFirmware, ChecksumMismatchAsksForTheLineAgain) {
    FirmwareHarness h;
    h.boot();
    h.line(1, "G90");
    h.take_replies();
    h.feed("N2 G91*0\n");
    EXPECT_EQ(h.take_replies(),
              (Lines{"Error:checksum mismatch, Last Line: 1", "Resend: 2", "ok"}));
    h.line(2, "G91");
    EXPECT_EQ(h.take_replies(), (Lines{"ok"}));
}

TEST(MarlinFirmware, WrongLineNumberAsksForLastPlusOne) {
    FirmwareHarness h;
    h.boot();
    h.line(1, "G90");
    h.take_replies();
    h.line(3, "G91");
    EXPECT_EQ(h.take_replies(), (Lines{"Error:Line Number is not Last Line Number+1, Last Line: 1",
                                       "Resend: 2", "ok"}));
}

TEST(MarlinFirmware, NumberedLineWithoutChecksumIsRefused) {
    FirmwareHarness h;
    h.boot();
    h.feed("N1 G90\n");
    EXPECT_EQ(h.take_replies(),
              (Lines{"Error:No Checksum with line number, Last Line: 0", "Resend: 1", "ok"}));
    EXPECT_TRUE(h.executed().empty());
}

TEST(MarlinFirmware, M110SetsTheLineNumber) {
    FirmwareHarness h;
    h.boot();
    h.line(0, "M110 N500");
    h.line(501, "G90");
    EXPECT_EQ(h.take_replies(), (Lines{"ok", "ok"}));
    EXPECT_EQ(h.firmware.last_line_number(), 501);
}

TEST(MarlinFirmware, UnknownCommandIsEchoedThenAcknowledged) {
    FirmwareHarness h;
    h.boot();
    h.line(1, "M9999 S1");
    EXPECT_EQ(h.take_replies(), (Lines{"echo:Unknown command: \"M9999 S1\"", "ok"}));
}

TEST(MarlinFirmware, AnErrorDrainsTheReceiveBufferSoEveryLineInFlightAsksAgain) {
    // Planner of one and a long move: line 2 blocks, lines behind it wait in
    // the ring and the receive buffer. A corrupted line 3 then makes every
    // later line in flight fail its line-number check.
    FirmwareConfig config;
    config.planner_moves = 1;
    FirmwareHarness h(config);
    h.boot();
    h.feed(frame_line(1, "G1 X100 F600") + frame_line(2, "G1 X0") + "N3 G1 X5*0\n" +
           frame_line(4, "G1 X1") + frame_line(5, "G1 X2"));
    EXPECT_EQ(h.take_replies(),
              (Lines{"ok"}));  // line 1 is in the planner; line 2 waits for a slot
    h.run_until(10.0);         // move 1 done (10 s): line 2 enters the planner
    Lines replies;
    for (const std::string& r : h.take_replies())
        if (r != "echo:busy: processing") replies.push_back(r);  // keepalive while line 2 waited
    ASSERT_GE(replies.size(), 4u);
    EXPECT_EQ(replies[0], "ok");
    EXPECT_EQ(replies[1], "Error:checksum mismatch, Last Line: 2");
    EXPECT_EQ(replies[2], "Resend: 3");
    EXPECT_EQ(replies[3], "ok");
}

TEST(MarlinFirmware, ReceiveBufferHoldsRxBufferMinusOneBytesAndDropsTheRest) {
    FirmwareConfig config;
    config.planner_moves = 1;
    config.rx_buffer_bytes = 128;
    FirmwareHarness h(config);
    h.boot();
    // Line 1 runs, line 2 waits for a planner slot: while a command runs,
    // Marlin reads no lines, so 300 more bytes meet the receive buffer alone:
    // 127 fit.
    h.feed(frame_line(1, "G1 X10 F60") + frame_line(2, "G1 X20"));
    h.feed(std::string(300, 'G'));
    EXPECT_EQ(h.firmware.overflowed_bytes(), 300 - 127);
    auto faults = h.faults();
    ASSERT_EQ(faults.size(), 1u);
    EXPECT_EQ(faults[0].fault, "rx_overflow");
}

TEST(MarlinFirmware, CommandRingHoldsBufsizeLinesIncludingTheExecutingOne) {
    FirmwareConfig config;
    config.planner_moves = 1;
    FirmwareHarness h(config);
    h.boot();
    std::string bytes;
    for (int n = 1; n <= 8; ++n) bytes += frame_line(n, "G1 X" + std::to_string(n) + " F60");
    h.feed(bytes);
    // Executed so far: line 1 (in the planner) and line 2 (waiting); the
    // rest waits in the receive buffer, since Marlin reads no lines while a
    // command runs.
    EXPECT_EQ(h.executed().size(), 2u);
    h.run_until(1.0 +
                1e-9);  // move 1 (1 mm at 1 mm/s) ends; line 2 enters the planner; line 3 waits
    EXPECT_EQ(h.executed().size(), 3u);
    h.run_until(100);
    EXPECT_EQ(h.executed().size(), 8u);
    EXPECT_EQ(h.count("ok"), 8);
}

TEST(MarlinFirmware, M400AcknowledgesWhenThePlannerHasFinished) {
    FirmwareHarness h;
    h.boot();
    for (int n = 1; n <= 3; ++n) h.line(n, n % 2 ? "G1 X100 F6000" : "G1 X0");  // 3 × 1 s
    h.line(4, "M400");
    EXPECT_EQ(h.count("ok"), 3);
    h.run_until(2.99);
    EXPECT_EQ(h.count("ok"), 3);
    h.run_until(3.0);
    EXPECT_EQ(h.count("ok"), 4);
}

TEST(MarlinFirmware, PlannerFullBlocksTheNextMoveUntilASlotFrees) {
    FirmwareConfig config;
    config.planner_moves = 16;
    FirmwareHarness h(config);
    h.boot();
    std::string bytes;
    for (int n = 1; n <= 17; ++n) {
        h.line(n, n % 2 ? "G1 X60 F3600" : "G1 X0");  // 1 s each
    }
    (void)bytes;
    EXPECT_EQ(h.count("ok"), 16);
    h.run_until(0.999);
    EXPECT_EQ(h.count("ok"), 16);
    h.run_until(1.0);
    EXPECT_EQ(h.count("ok"), 17);
}

TEST(MarlinFirmware, CountsPlannerUnderrunsButNotIntendedPauses) {
    FirmwareHarness h;
    h.boot();
    h.line(1, "G1 X60 F3600");  // 1 s
    h.run_until(2.0);
    h.line(2, "G1 X0");  // the planner had run dry: a starved print
    EXPECT_EQ(h.firmware.planner_underruns(), 1);
    h.line(3, "M400");
    h.run_until(5.0);
    h.line(4, "G1 X60");  // after M400 the pause was asked for
    EXPECT_EQ(h.firmware.planner_underruns(), 1);
}

TEST(MarlinFirmware, BusyKeepaliveEveryTwoSecondsWhileBlocked) {
    FirmwareHarness h;
    h.boot();
    h.line(1, "G4 S5");
    h.run_until(1.9);
    EXPECT_TRUE(h.replies.empty());
    h.run_until(4.5);
    EXPECT_EQ(h.take_replies(), (Lines{"echo:busy: processing", "echo:busy: processing"}));
    h.run_until(5.0);
    EXPECT_EQ(h.take_replies(), (Lines{"ok"}));
}

TEST(MarlinFirmware, M105ReportsTemperaturesOnTheOkLine) {
    FirmwareHarness h;
    h.boot();
    h.line(1, "M105");
    EXPECT_EQ(h.take_replies(), (Lines{"ok T:21.00 /0.00 B:20.50 /0.00 @:0 B@:0"}));
}

TEST(MarlinFirmware, M104HeatsWithoutWaiting) {
    FirmwareHarness h;
    h.boot();
    h.line(1, "M104 S200");
    EXPECT_EQ(h.take_replies(), (Lines{"ok"}));
    h.run_until(10);
    h.line(2, "M105");
    EXPECT_EQ(h.take_replies(), (Lines{"ok T:61.00 /200.00 B:20.50 /0.00 @:127 B@:0"}));
}

TEST(MarlinFirmware, M109WaitsForTheHotEndWithTemperatureLines) {
    FirmwareHarness h;
    h.boot();
    h.line(1, "M109 S210");
    // 21 → 209 (within TEMP_WINDOW) at 4 °C/s takes 47 s.
    h.run_until(46.9);
    EXPECT_EQ(h.count("ok"), 0);
    EXPECT_EQ(h.replies.size(), 46u);
    EXPECT_EQ(h.replies[0], " T:25.00 /210.00 B:20.50 /0.00 @:127 B@:0 W:?");
    h.run_until(47.0);
    EXPECT_EQ(h.replies.back(), "ok");
}

TEST(MarlinFirmware, M190WaitsForTheBed) {
    FirmwareHarness h;
    h.boot();
    h.line(1, "M190 S60");
    // 20.5 → 59 at 1.5 °C/s: 25.67 s.
    h.run_until(25.6);
    EXPECT_EQ(h.count("ok"), 0);
    h.run_until(25.7);
    EXPECT_EQ(h.replies.back(), "ok");
}

TEST(MarlinFirmware, M155AutoreportsAtItsInterval) {
    FirmwareHarness h;
    h.boot();
    h.line(1, "M155 S2");
    h.take_replies();
    h.run_until(6.0);
    EXPECT_EQ(h.take_replies(), (Lines{" T:21.00 /0.00 B:20.50 /0.00 @:0 B@:0",
                                       " T:21.00 /0.00 B:20.50 /0.00 @:0 B@:0",
                                       " T:21.00 /0.00 B:20.50 /0.00 @:0 B@:0"}));
}

TEST(MarlinFirmware, M112ActsAtOnceEvenWithFullBuffers) {
    FirmwareConfig config;
    config.planner_moves = 1;
    FirmwareHarness h(config);
    h.boot();
    std::string bytes;
    for (int n = 1; n <= 20; ++n) bytes += frame_line(n, "G1 X" + std::to_string(n) + " F6");
    h.feed(bytes);
    ASSERT_GT(h.firmware.overflowed_bytes(), 0);
    h.take_replies();
    h.feed("M112\n");
    EXPECT_EQ(h.take_replies(), (Lines{"Error:Printer halted. kill() called!"}));
    EXPECT_TRUE(h.firmware.halted());
    EXPECT_EQ(h.executed().back().cmd, "M112");
    h.feed(frame_line(21, "M105"));
    h.run_until(100);
    EXPECT_TRUE(h.replies.empty());
}

TEST(MarlinFirmware, M115ReportsFirmwareAndCapabilities) {
    FirmwareConfig config;
    config.advanced_ok = true;
    FirmwareHarness h(config);
    h.boot();
    h.line(1, "M115");
    Lines replies = h.take_replies();
    ASSERT_GE(replies.size(), 3u);
    EXPECT_EQ(replies.front().rfind("FIRMWARE_NAME:Marlin 2.1.2.1", 0), 0u);
    EXPECT_NE(replies.front().find("PROTOCOL_VERSION:1.0"), std::string::npos);
    auto has = [&](const std::string& line) {
        return std::find(replies.begin(), replies.end(), line) != replies.end();
    };
    EXPECT_TRUE(has("Cap:AUTOREPORT_TEMP:1"));
    EXPECT_TRUE(has("Cap:EMERGENCY_PARSER:1"));
    EXPECT_TRUE(has("Cap:ADVANCED_OK:1"));
    EXPECT_EQ(replies.back().rfind("ok N1 ", 0), 0u);
}

TEST(MarlinFirmware, AdvancedOkReportsLinePlannerAndRingSpace) {
    FirmwareConfig config;
    config.advanced_ok = true;
    FirmwareHarness h(config);
    h.boot();
    h.line(123, "M110 N122");  // renumber, then a move
    h.take_replies();
    h.line(123, "G1 X10 F600");
    EXPECT_EQ(h.take_replies(), (Lines{"ok N123 P15 B3"}));
    h.feed("G90\n");
    EXPECT_EQ(h.take_replies(), (Lines{"ok P15 B3"}));
}

TEST(MarlinFirmware, RepeatedResendsAndNoOkAfterResend) {
    FirmwareHarness h(with_faults("resend_repeat=3,no_ok_after_resend"));
    h.boot();
    h.feed("N1 G90*0\n");
    EXPECT_EQ(h.take_replies(), (Lines{"Error:checksum mismatch, Last Line: 0", "Resend: 1",
                                       "Resend: 1", "Resend: 1"}));
    auto faults = h.faults();
    ASSERT_EQ(faults.size(), 2u);
    EXPECT_EQ(faults[0].fault, "resend_repeat");
    EXPECT_EQ(faults[0].at, 1);
    EXPECT_EQ(faults[1].fault, "no_ok_after_resend");
}

TEST(MarlinFirmware, ResetAtLineRebootsAndForgetsTheLineNumber) {
    FirmwareHarness h(with_faults("reset_at=3"));
    h.boot();
    h.line(1, "G90");
    h.line(2, "G90");
    h.take_replies();
    h.line(3, "G90");
    Lines replies = h.take_replies();
    ASSERT_FALSE(replies.empty());
    EXPECT_EQ(replies[0], "start");
    h.line(4, "G90");
    EXPECT_EQ(h.take_replies().front(),
              "Error:Line Number is not Last Line Number+1, Last Line: 0");
    EXPECT_EQ(h.executed().size(), 2u);
    EXPECT_EQ(h.faults().at(0).fault, "reset");
    EXPECT_EQ(h.faults().at(0).at, 3);
}

TEST(MarlinFirmware, FatalAtLineReportsThermalRunawayAndHalts) {
    FirmwareHarness h(with_faults("fatal_at=2"));
    h.boot();
    h.line(1, "G90");
    h.line(2, "G1 X1");
    EXPECT_EQ(h.take_replies(), (Lines{"ok", "Error:Thermal Runaway, system stopped! Heater_ID: 0",
                                       "Error:Printer halted. kill() called!"}));
    EXPECT_EQ(h.executed().size(), 1u);
    EXPECT_TRUE(h.firmware.halted());
}

TEST(MarlinFirmware, SilenceAtLineStopsAnswering) {
    FirmwareHarness h(with_faults("silence_at=2"));
    h.boot();
    h.line(1, "G90");
    h.line(2, "G90");
    h.line(3, "M105");
    h.run_until(60);
    EXPECT_EQ(h.take_replies(), (Lines{"ok"}));
}

TEST(MarlinFirmware, VanishAtLineAsksForTheDeviceToDisappear) {
    FirmwareHarness h(with_faults("vanish_at=2"));
    h.boot();
    h.line(1, "G90");
    EXPECT_FALSE(h.vanished);
    h.line(2, "G90");
    EXPECT_TRUE(h.vanished);
    EXPECT_EQ(h.faults().at(0).fault, "vanish");
}

TEST(MarlinFirmware, OkFaultsDropDuplicateOrGarble) {
    FirmwareHarness dropped(with_faults("ok_drop=1"));
    dropped.boot();
    dropped.line(1, "G90");
    EXPECT_TRUE(dropped.replies.empty());
    EXPECT_EQ(dropped.faults().at(0).fault, "ok_drop");
    EXPECT_EQ(dropped.faults().at(0).at, 1);

    FirmwareHarness doubled(with_faults("ok_dup=1"));
    doubled.boot();
    doubled.line(1, "G90");
    EXPECT_EQ(doubled.take_replies(), (Lines{"ok", "ok"}));

    FirmwareHarness garbled(with_faults("ok_garble=1"));
    garbled.boot();
    garbled.line(1, "G90");
    ASSERT_EQ(garbled.replies.size(), 1u);
    EXPECT_NE(garbled.replies[0], "ok");
    EXPECT_EQ(garbled.replies[0].size(), 2u);
}

TEST(MarlinFirmware, BusyFaultHoldsACommandWithKeepalives) {
    FirmwareHarness h(with_faults("busy=1"));
    h.boot();
    h.line(1, "G90");
    EXPECT_TRUE(h.replies.empty());
    h.run_until(MarlinFirmware::busy_fault_s);
    EXPECT_EQ(h.take_replies(), (Lines{"echo:busy: processing", "echo:busy: processing", "ok"}));
}

TEST(MarlinFirmware, NoTimeoutsSendsWaitWhenIdle) {
    FirmwareHarness h(with_faults("no_timeouts=1000"));
    h.boot();
    h.line(1, "G90");
    EXPECT_EQ(h.take_replies(), (Lines{"ok"}));
    h.run_until(0.99);
    EXPECT_TRUE(h.replies.empty());
    h.run_until(2.5);
    EXPECT_EQ(h.take_replies(), (Lines{"wait", "wait"}));
}

Lines faults_of(const FirmwareHarness& h) {
    Lines out;
    for (const auto& f : h.faults()) out.push_back(f.fault + "@" + std::to_string(f.at));
    return out;
}

void run_program(FirmwareHarness& h) {
    h.boot();
    long long n = 1;
    for (int step = 0; step < 2000 && n <= 300; ++step) {
        h.line(n, "G1 X" + std::to_string(n % 50) + " F60000");
        h.run_until(h.now + 1.0);
        bool resend = false;
        for (const auto& r : h.take_replies())
            if (r.rfind("Resend: ", 0) == 0) {
                n = std::stoll(r.substr(8));
                resend = true;
            }
        if (!resend) ++n;
    }
    h.run_until(h.now + 100);
}

TEST(MarlinFirmware, TheSameSeedGivesTheSameFaults) {
    const std::string spec = "ok_drop=0.05,ok_dup=0.05,resend=0.05,busy=0.02";
    FirmwareHarness a(with_faults("seed=11," + spec)), b(with_faults("seed=11," + spec)),
        c(with_faults("seed=12," + spec));
    run_program(a);
    run_program(b);
    run_program(c);
    EXPECT_FALSE(faults_of(a).empty());
    EXPECT_EQ(faults_of(a), faults_of(b));
    EXPECT_NE(faults_of(a), faults_of(c));
    // Whatever the faults, every line ran exactly once, in order.
    auto executed = a.executed();
    ASSERT_EQ(executed.size(), 300u);
    for (std::size_t i = 0; i < executed.size(); ++i)
        EXPECT_EQ(executed[i].n, static_cast<long long>(i + 1));
}

}  // namespace
}  // namespace lamina
