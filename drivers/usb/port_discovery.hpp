// Finding printers: serial ports (libserialport) matched to USB devices
// (libusb) and flagged against the known-board table. Without a USB bus or
// libusb (containers), the serial ports are listed alone, with one log line
// saying why. Runs on the caller's thread.
#pragma once

#include <string>
#include <vector>

#include "drivers/usb/usb_records.hpp"

namespace lamina {

struct DiscoveryReport {
    bool usb_available = false;   // libusb saw at least one device (a bus exists)
    std::string fallback_reason;  // set when only serial ports could be listed
    std::vector<DiscoveredPort> ports;
    std::vector<UsbDeviceRecord> boards_without_port;  // known boards with no tty (bootloaders…)
};

// Never throws for a missing bus; throws std::runtime_error only when even
// serial ports cannot be listed.
DiscoveryReport discover_ports();

}  // namespace lamina
