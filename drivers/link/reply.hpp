// The reply classifier (PROTOCOL.md, "Replies"): parse_reply turns one line
// the printer sent into a variant, accepting the forms real Marlin, Prusa,
// Repetier, RepRapFirmware and Klipper send, verbatim. Pure code, any thread;
// it never throws, whatever the bytes (it is fuzzed).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace lamina::link {

// One heater or sensor reading: "T:210.0 /215.0" → {"T", 210, 215}.
struct TemperatureReading {
    std::string sensor;  // "T", "T0", "T1", "B", "C" (chamber), "P" (probe) …
    double actual = 0;
    std::optional<double> target;
};

struct Temperatures {
    std::vector<TemperatureReading> readings;
    const TemperatureReading* find(std::string_view sensor) const;
};

// `ok`, with what some firmware appends: temperatures (reply to M105), the
// acknowledged line number (ADVANCED_OK `ok N123 P15 B3`, or `ok 123`), and
// ADVANCED_OK's free planner (P) and command-ring (B) slots.
struct OkReply {
    std::optional<long long> line;
    std::optional<int> planner_free;
    std::optional<int> buffer_free;
    std::optional<Temperatures> temperatures;
};
struct ResendReply { long long line = 0; };
// `Error:checksum mismatch, Last Line: 41`: a resend follows.
struct CommErrorReply {
    std::string message;
    std::optional<long long> last_line;
};
struct BusyReply { std::string reason; };  // "processing", "paused for user" …
struct WaitReply {};
struct StartReply {};                       // the firmware (re)booted
struct TemperatureReply { Temperatures temperatures; };
struct PositionReply { double x = 0, y = 0, z = 0, e = 0; };
// `FIRMWARE_NAME:Marlin 2.1.2 (…) SOURCE_CODE_URL:… PROTOCOL_VERSION:1.0 …`
struct FirmwareReply { std::map<std::string, std::string> fields; };
struct CapabilityReply { std::string name; bool enabled = false; };  // `Cap:AUTOREPORT_TEMP:1`
struct UnknownCommandReply { std::string command; };  // an `ok` follows and counts
struct FatalReply { std::string message; };           // the printer halted
struct HostActionReply { std::string action; std::string argument; };  // `//action:pause`
struct OtherReply { std::string text; };              // logged and otherwise ignored

using Reply = std::variant<OkReply, ResendReply, CommErrorReply, BusyReply, WaitReply,
                           StartReply, TemperatureReply, PositionReply, FirmwareReply,
                           CapabilityReply, UnknownCommandReply, FatalReply, HostActionReply,
                           OtherReply>;

Reply parse_reply(std::string_view line);

// "ok", "resend", "comm_error", "busy", "wait", "start", "temperature",
// "position", "firmware", "capability", "unknown_command", "fatal",
// "host_action", "other": the names used by the reply corpus and logs.
const char* reply_kind(const Reply& reply);

// Temperatures in a line such as " T:210.0 /210.0 B:60.0 /60.0 @:64 B@:127";
// nullopt if it carries none.
std::optional<Temperatures> parse_temperatures(std::string_view text);

}  // namespace lamina::link
