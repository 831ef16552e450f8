// The known-board table (transcribed from USB_IDS.md; "sure" rows are from
// usb.ids or firmware sources, "probable" from one source or common use).
#include "drivers/usb/known_boards.hpp"

#include <array>
#include <cstdio>

namespace lamina {

namespace {
constexpr BoardConfidence sure = BoardConfidence::sure;
constexpr BoardConfidence probable = BoardConfidence::probable;

constexpr std::array<KnownBoard, 42> table{{
    {0x2341, 0x0042, "Arduino Mega 2560 R3 (RAMPS, Ultimaker 2, most 8-bit printers)", sure, false,
     true},
    {0x2341, 0x0010, "Arduino Mega 2560 (original)", sure, false, true},
    {0x2a03, 0x0042, "Arduino Mega 2560 R3 (dog hunter AG)", sure, false, true},
    {0x2341, 0x0043, "Arduino Uno R3 (GRBL machines)", sure, false, true},
    {0x2341, 0x003d, "Arduino Due programming port (RADDS, RAMPS-FD)", sure, false, true},
    {0x2341, 0x003e, "Arduino Due native port (RADDS, RAMPS-FD)", sure, false, true},
    {0x2341, 0x8036, "Arduino Leonardo (32U4)", sure, false, true},
    {0x1a86, 0x7523, "WCH CH340 bridge (Creality, Anet, MKS and many clones)", sure, true, true},
    {0x1a86, 0x5523, "WCH CH341 bridge in serial mode", sure, true, true},
    {0x1a86, 0x55d4, "WCH CH9102 bridge (newer boards)", probable, true, true},
    {0x1a86, 0x55d3, "WCH CH343 bridge (newer boards)", probable, true, true},
    {0x0403, 0x6001, "FTDI FT232R bridge (older RAMBo, Printrboard variants)", sure, true, true},
    {0x0403, 0x6010, "FTDI FT2232 bridge", sure, true, true},
    {0x0403, 0x6014, "FTDI FT232H bridge", sure, true, true},
    {0x0403, 0x6015, "FTDI FT-X bridge", sure, true, true},
    {0x10c4, 0xea60, "Silicon Labs CP210x bridge", sure, true, true},
    {0x0483, 0x5740, "STM32 Virtual COM Port (Marlin on STM32: SKR Mini E3 etc.)", sure, true,
     true},
    {0x0483, 0xdf11, "STM32 in DFU mode (flashing)", sure, false, false},
    {0x1d50, 0x6029, "Marlin 2.0 serial (LPC176x boards such as SKR 1.3/1.4)", sure, false, true},
    {0x1d50, 0x602a, "Marlin 2.0 mass storage", sure, false, false},
    {0x1d50, 0x6015, "Smoothieboard", sure, false, true},
    {0x1d50, 0x614e, "Klipper firmware (any MCU with USB, RP2040 included)", sure, false, true},
    {0x1d50, 0x60ec, "Duet 2 WiFi/Ethernet", sure, false, true},
    {0x1d50, 0x60ed, "Duet 2 Maestro", sure, false, true},
    {0x1d50, 0x60ee, "Duet 3", sure, false, true},
    {0x2c99, 0x0001, "Prusa i3 MK2/MK2S", sure, false, true},
    {0x2c99, 0x0002, "Prusa i3 MK3/MK3S (Einsy)", sure, false, true},
    {0x2c99, 0x0003, "Prusa MMU2 bootloader", probable, false, true},
    {0x2c99, 0x0004, "Prusa MMU2", probable, false, true},
    {0x2c99, 0x000c, "Prusa MINI/MINI+ (Buddy)", sure, false, true},
    {0x2c99, 0x000d, "Prusa MK4 / MK3.5", sure, false, true},
    {0x2c99, 0x0010, "Prusa iX", sure, false, true},
    {0x2c99, 0x0011, "Prusa XL", sure, false, true},
    {0x28c7, 0x0001, "Ultimaker 3D printer serial interface", sure, false, true},
    {0x16c0, 0x0483, "Teensyduino serial (Printrboard with Teensy-style firmware)", sure, false,
     true},
    {0x03eb, 0x2044, "LUFA CDC (AT90USB-based boards)", sure, false, true},
    {0x1eaf, 0x0004, "Leaflabs Maple serial (old STM32F1 Marlin builds)", sure, false, true},
    {0x2e8a, 0x0003, "RP2040 BOOTSEL ROM (no serial port)", sure, false, false},
    {0x2e8a, 0x000f, "RP2350 BOOTSEL (no serial port)", probable, false, false},
    {0x2e8a, 0x000a, "pico-sdk stdio_usb CDC on RP2040", sure, false, true},
    {0x2e8a, 0x0009, "pico-sdk stdio_usb CDC on RP2350", sure, false, true},
    {0x2e8a, 0x0005, "MicroPython on RP2040", sure, false, true},
}};
}  // namespace

std::span<const KnownBoard> known_boards() {
    return {table.data(), table.size()};
}

const KnownBoard* find_known_board(std::uint16_t vid, std::uint16_t pid) {
    for (const KnownBoard& board : table)
        if (board.vid == vid && board.pid == pid) return &board;
    return nullptr;
}

std::string format_usb_id(std::uint16_t vid, std::uint16_t pid) {
    char text[16];
    std::snprintf(text, sizeof text, "%04x:%04x", vid, pid);
    return text;
}

const char* to_string(BoardConfidence confidence) {
    return confidence == BoardConfidence::sure ? "sure" : "probable";
}

}  // namespace lamina
