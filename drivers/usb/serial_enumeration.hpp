// Listing serial ports with libserialport (sp_list_ports) and their USB
// metadata: VID:PID, serial number, description, bus and address. Runs on
// the caller's thread; reads sysfs, never opens a port.
#pragma once

#include <vector>

#include "drivers/usb/usb_records.hpp"

namespace lamina {

// Throws std::runtime_error when libserialport cannot list ports at all.
std::vector<SerialPortRecord> list_serial_ports();

}  // namespace lamina
