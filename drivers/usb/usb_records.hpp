// What discovery knows about a USB device (from libusb) and a serial port
// (from libserialport), and the result of matching the two. Plain values,
// so the matching can be tested with fabricated records.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "drivers/usb/known_boards.hpp"

namespace lamina {

struct UsbDeviceRecord {
    std::uint16_t vid = 0;
    std::uint16_t pid = 0;
    std::string serial;        // empty when the device has none (CH340) or it was unreadable
    std::string manufacturer;  // empty when unreadable (no permission to open)
    std::string product;
    int bus = -1;
    int address = -1;
    std::string port_path;  // "1-2.3": bus 1, hub port 2, port 3 — stable for one socket
};

struct SerialPortRecord {
    std::string path;         // "/dev/ttyACM0"
    std::string description;  // libserialport's description
    bool is_usb = false;
    std::uint16_t vid = 0;  // when is_usb
    std::uint16_t pid = 0;
    std::string serial;
    int bus = -1;  // when libserialport knows it
    int address = -1;
};

struct DiscoveredPort {
    SerialPortRecord port;
    std::optional<UsbDeviceRecord> usb;  // the USB device behind the port, if matched
    const KnownBoard* board = nullptr;   // from the port's (or device's) VID:PID
    std::string matched_by;  // "bus address", "VID:PID and serial", "VID:PID (only one)", ""
};

}  // namespace lamina
