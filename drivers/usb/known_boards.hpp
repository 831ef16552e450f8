// The table of printer-controller USB IDs from docs USB_IDS.md. A VID:PID is
// a hint, not an identity: generic bridges (CH340, FT232R, STM32 VCP, …) sit
// on many products, so they are flagged and a connection confirms with M115.
// Pure data and lookup.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace lamina {

enum class BoardConfidence { sure, probable };

struct KnownBoard {
    std::uint16_t vid;
    std::uint16_t pid;
    const char* name;
    BoardConfidence confidence;
    bool generic_bridge;  // a USB-serial chip used on many non-printer products too
    bool has_tty;         // false for bootloaders / DFU / mass storage (no serial port)
};

std::span<const KnownBoard> known_boards();
// nullptr when the ID is not in the table.
const KnownBoard* find_known_board(std::uint16_t vid, std::uint16_t pid);
// "2341:0042"
std::string format_usb_id(std::uint16_t vid, std::uint16_t pid);
const char* to_string(BoardConfidence confidence);

}  // namespace lamina
