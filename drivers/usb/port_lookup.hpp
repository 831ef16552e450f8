// Finding a printer's port again after it re-enumerated (USB unplug and
// replug: /dev/ttyACM0 may come back as /dev/ttyACM1): the port whose USB
// device has the same VID:PID and serial number. The reconnecting link's
// opener (PrinterLink::connect(TransportOpener)) calls it with a fresh
// discover_ports() list. Pure.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "drivers/usb/usb_records.hpp"

namespace lamina {

struct UsbIdentity {
    std::uint16_t vid = 0;
    std::uint16_t pid = 0;
    std::string serial;  // must not be empty: without one, a port cannot be told apart
};

// The identity of a discovered port, if it has a USB serial number.
std::optional<UsbIdentity> usb_identity(const DiscoveredPort& port);

// The path of the one port with this identity; nullopt if none (or, which
// would be a broken device table, several) carry it.
std::optional<std::string> find_port_by_identity(const std::vector<DiscoveredPort>& ports,
                                                 const UsbIdentity& identity);

}  // namespace lamina
