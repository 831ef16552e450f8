// Capabilities from M115 (drivers/link/capabilities.hpp).
#include "drivers/link/capabilities.hpp"

#include <gtest/gtest.h>

namespace lamina::link {
namespace {

TEST(PrinterCapabilities, CollectsFirmwareFieldsAndCapLines) {
    PrinterCapabilities caps;
    for (const char* line : {"FIRMWARE_NAME:Marlin 2.1.2 (Sep 27 2023) PROTOCOL_VERSION:1.0 EXTRUDER_COUNT:1",
                             "Cap:AUTOREPORT_TEMP:1", "Cap:EEPROM:0", "Cap:EMERGENCY_PARSER:1"}) {
        EXPECT_TRUE(caps.absorb(parse_reply(line))) << line;
    }
    EXPECT_FALSE(caps.absorb(parse_reply("ok")));
    EXPECT_EQ(caps.firmware_name(), "Marlin 2.1.2 (Sep 27 2023)");
    EXPECT_EQ(caps.firmware.at("EXTRUDER_COUNT"), "1");
    EXPECT_TRUE(caps.autoreport_temperatures());
    EXPECT_TRUE(caps.has("EMERGENCY_PARSER"));
    EXPECT_FALSE(caps.has("EEPROM"));
    EXPECT_FALSE(caps.has("AUTOREPORT_POS"));
}

TEST(PrinterCapabilities, NoAutoreportWithoutTheCapLine) {
    PrinterCapabilities caps;
    caps.absorb(parse_reply("Cap:AUTOREPORT_TEMP:0"));
    EXPECT_FALSE(caps.autoreport_temperatures());
    EXPECT_EQ(caps.firmware_name(), "");
}

}  // namespace
}  // namespace lamina::link
