// Matching serial ports to the USB devices behind them, and flagging known
// printer boards. Pure: takes records, returns records.
//
// A port matches a device by, in order of trust: the same bus and device
// address; the same VID:PID and the same non-empty serial number; or the
// same VID:PID when exactly one port and one device carry it (identical
// CH340 boards have no serial number: only bus/address tells them apart).
#pragma once

#include <vector>

#include "drivers/usb/usb_records.hpp"

namespace lamina {

std::vector<DiscoveredPort> match_ports(const std::vector<SerialPortRecord>& ports,
                                        const std::vector<UsbDeviceRecord>& devices);

// USB devices that look like printer boards but have no serial port
// (bootloaders, DFU, or a tty not yet created).
std::vector<UsbDeviceRecord> boards_without_port(const std::vector<DiscoveredPort>& matched,
                                                 const std::vector<UsbDeviceRecord>& devices);

}  // namespace lamina
