// The reply classifier (drivers/link/reply.hpp) against a corpus of replies
// real firmware sends (replies/<kind>.txt, one reply per line, \xNN escapes
// for bytes such as NUL), and the fields of each form.
#include "drivers/link/reply.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace lamina::link {
namespace {

std::string unescape(const std::string& line) {
    std::string out;
    for (std::size_t i = 0; i < line.size(); ++i) {
        if (line.compare(i, 2, "\\x") == 0 && i + 3 < line.size() + 0 && i + 4 <= line.size()) {
            out += static_cast<char>(std::stoi(line.substr(i + 2, 2), nullptr, 16));
            i += 3;
        } else {
            out += line[i];
        }
    }
    return out;
}

TEST(ReplyCorpus, EveryReplyIsClassifiedAsItsFileSays) {
    const std::filesystem::path folder = std::filesystem::path(LAMINA_SOURCE_DIR) / "tests/drivers/link/replies";
    int checked = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        const std::string kind = entry.path().stem().string();
        std::ifstream file(entry.path());
        std::string line;
        while (std::getline(file, line)) {
            const std::string reply = unescape(line);
            EXPECT_STREQ(reply_kind(parse_reply(reply)), kind.c_str()) << entry.path().filename() << ": " << line;
            ++checked;
        }
    }
    EXPECT_GE(checked, 75);
}

TEST(ReplyCorpus, CoversEveryKind) {
    const std::filesystem::path folder = std::filesystem::path(LAMINA_SOURCE_DIR) / "tests/drivers/link/replies";
    for (const char* kind : {"ok", "resend", "comm_error", "busy", "wait", "start", "temperature", "position",
                             "firmware", "capability", "unknown_command", "fatal", "host_action", "other"}) {
        EXPECT_TRUE(std::filesystem::exists(folder / (std::string(kind) + ".txt"))) << kind;
    }
}

TEST(ParseReply, OkCarriesAdvancedOkFields) {
    const auto ok = std::get<OkReply>(parse_reply("ok N123 P15 B3"));
    EXPECT_EQ(ok.line, 123);
    EXPECT_EQ(ok.planner_free, 15);
    EXPECT_EQ(ok.buffer_free, 3);
    EXPECT_FALSE(ok.temperatures);
    EXPECT_EQ(std::get<OkReply>(parse_reply("ok 123")).line, 123);
    EXPECT_FALSE(std::get<OkReply>(parse_reply("ok")).line);
}

TEST(ParseReply, OkAnsweringM105CarriesTemperatures) {
    const auto ok = std::get<OkReply>(parse_reply("ok T:21.3 /0.0 B:20.1 /0.0 @:0 B@:0"));
    ASSERT_TRUE(ok.temperatures);
    ASSERT_NE(ok.temperatures->find("T"), nullptr);
    EXPECT_DOUBLE_EQ(ok.temperatures->find("T")->actual, 21.3);
    EXPECT_DOUBLE_EQ(*ok.temperatures->find("T")->target, 0.0);
    EXPECT_DOUBLE_EQ(ok.temperatures->find("B")->actual, 20.1);
    EXPECT_EQ(ok.temperatures->readings.size(), 2u);  // @: and B@: are heater power, not sensors
    EXPECT_FALSE(ok.buffer_free);                     // "B:20.1" is the bed, not ADVANCED_OK's B
}

TEST(ParseReply, ResendNumberInEveryDialect) {
    for (const char* text : {"Resend: 123", "Resend:123", "Resend: N123", "Resend: N:123", "rs 123", "rs N123"}) {
        EXPECT_EQ(std::get<ResendReply>(parse_reply(text)).line, 123) << text;
    }
    EXPECT_EQ(std::get<ResendReply>(parse_reply("Resend: 4294967299")).line, 4294967299LL);
}

TEST(ParseReply, CommErrorKeepsTheLastLine) {
    const auto error = std::get<CommErrorReply>(parse_reply("Error:checksum mismatch, Last Line: 41"));
    EXPECT_EQ(error.last_line, 41);
    EXPECT_EQ(error.message, "checksum mismatch, Last Line: 41");
}

TEST(ParseReply, TemperatureReportsWithSeveralHotends) {
    const auto t = std::get<TemperatureReply>(
        parse_reply("T0:200.0 /205.0 T1:25.0 /0.0 B:60.0 /60.0 @0:127 @1:0 B@:30")).temperatures;
    ASSERT_EQ(t.readings.size(), 3u);
    EXPECT_EQ(t.readings[0].sensor, "T0");
    EXPECT_DOUBLE_EQ(*t.readings[0].target, 205.0);
    EXPECT_EQ(t.readings[1].sensor, "T1");
    EXPECT_DOUBLE_EQ(t.readings[2].actual, 60.0);
    const auto waiting = std::get<TemperatureReply>(parse_reply("T:180.2 E:0 W:?")).temperatures;
    ASSERT_EQ(waiting.readings.size(), 1u);  // E: is the extruder index, W: the wait countdown
    EXPECT_DOUBLE_EQ(waiting.readings[0].actual, 180.2);
    EXPECT_FALSE(waiting.readings[0].target);
}

TEST(ParseReply, PositionBeforeTheStepCounts) {
    const auto p = std::get<PositionReply>(parse_reply("X:0.00 Y:127.00 Z:145.00 E:0.00 Count X: 0 Y:10160 Z:116000"));
    EXPECT_DOUBLE_EQ(p.x, 0.0);
    EXPECT_DOUBLE_EQ(p.y, 127.0);
    EXPECT_DOUBLE_EQ(p.z, 145.0);
    EXPECT_DOUBLE_EQ(p.e, 0.0);
}

TEST(ParseReply, FirmwareFieldsWithSpacesInValues) {
    const auto f = std::get<FirmwareReply>(parse_reply(
        "FIRMWARE_NAME:Marlin 2.1.2 (Sep 27 2023 12:00:00) SOURCE_CODE_URL:github.com/MarlinFirmware/Marlin "
        "PROTOCOL_VERSION:1.0 MACHINE_TYPE:Ender-3 V2 EXTRUDER_COUNT:1"));
    EXPECT_EQ(f.fields.at("FIRMWARE_NAME"), "Marlin 2.1.2 (Sep 27 2023 12:00:00)");
    EXPECT_EQ(f.fields.at("SOURCE_CODE_URL"), "github.com/MarlinFirmware/Marlin");
    EXPECT_EQ(f.fields.at("PROTOCOL_VERSION"), "1.0");
    EXPECT_EQ(f.fields.at("MACHINE_TYPE"), "Ender-3 V2");
    EXPECT_EQ(f.fields.at("EXTRUDER_COUNT"), "1");
}

TEST(ParseReply, CapabilityNameAndValue) {
    const auto on = std::get<CapabilityReply>(parse_reply("Cap:AUTOREPORT_TEMP:1"));
    EXPECT_EQ(on.name, "AUTOREPORT_TEMP");
    EXPECT_TRUE(on.enabled);
    EXPECT_FALSE(std::get<CapabilityReply>(parse_reply("Cap:SERIAL_XON_XOFF:0")).enabled);
}

TEST(ParseReply, UnknownCommandBusyActionAndFatalDetails) {
    EXPECT_EQ(std::get<UnknownCommandReply>(parse_reply("echo:Unknown command: \"X\"")).command, "X");
    EXPECT_EQ(std::get<BusyReply>(parse_reply("echo:busy: paused for user")).reason, "paused for user");
    const auto action = std::get<HostActionReply>(parse_reply("//action:notification Printing..."));
    EXPECT_EQ(action.action, "notification");
    EXPECT_EQ(action.argument, "Printing...");
    EXPECT_EQ(std::get<FatalReply>(parse_reply("Error:Printer halted. kill() called!")).message,
              "Error:Printer halted. kill() called!");
}

TEST(ParseReply, StartWithLeadingNulIsAReset) {
    EXPECT_TRUE(std::holds_alternative<StartReply>(parse_reply(std::string("\0start", 6))));
}

TEST(ParseReply, AnyBytesAreClassifiedWithoutThrowing) {
    std::string junk;
    for (int i = 0; i < 256; ++i) junk += static_cast<char>(i);
    EXPECT_NO_THROW(parse_reply(junk));
    EXPECT_NO_THROW(parse_reply("ok N99999999999999999999999999"));
    EXPECT_NO_THROW(parse_reply("FIRMWARE_NAME:"));
    EXPECT_NO_THROW(parse_reply("T:/ / / B:"));
}

}  // namespace
}  // namespace lamina::link
