// What the printer said about itself in reply to M115: the FIRMWARE_NAME line's
// fields and each `Cap:NAME:0/1` line. The link enables temperature autoreport
// (M155) only when Cap:AUTOREPORT_TEMP:1 was reported. Pure.
#pragma once

#include <map>
#include <string>

#include "drivers/link/reply.hpp"

namespace lamina::link {

struct PrinterCapabilities {
    std::map<std::string, std::string> firmware;  // FIRMWARE_NAME, PROTOCOL_VERSION, …
    std::map<std::string, bool> capabilities;     // AUTOREPORT_TEMP → true, …

    // Takes in a FirmwareReply or CapabilityReply; ignores every other reply.
    // Returns whether the reply was one of those.
    bool absorb(const Reply& reply);
    bool has(const std::string& capability) const;
    bool autoreport_temperatures() const { return has("AUTOREPORT_TEMP"); }
    // "Marlin 2.1.2 (Sep 1 2023)" or "" if M115 was not answered.
    std::string firmware_name() const;
};

}  // namespace lamina::link
