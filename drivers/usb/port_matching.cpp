// Port ↔ device matching (see port_matching.hpp).
#include "drivers/usb/port_matching.hpp"

#include <algorithm>

namespace lamina {

namespace {

bool same_id(const SerialPortRecord& port, const UsbDeviceRecord& device) {
    return port.is_usb && port.vid == device.vid && port.pid == device.pid;
}

const UsbDeviceRecord* find_match(const SerialPortRecord& port,
                                  const std::vector<SerialPortRecord>& ports,
                                  const std::vector<UsbDeviceRecord>& devices,
                                  std::string& matched_by) {
    if (!port.is_usb) return nullptr;
    if (port.bus >= 0 && port.address >= 0) {
        for (const UsbDeviceRecord& d : devices)
            if (d.bus == port.bus && d.address == port.address) {
                matched_by = "bus address";
                return &d;
            }
    }
    if (!port.serial.empty()) {
        for (const UsbDeviceRecord& d : devices)
            if (same_id(port, d) && d.serial == port.serial) {
                matched_by = "VID:PID and serial";
                return &d;
            }
    }
    const auto ports_with_id =
        std::count_if(ports.begin(), ports.end(), [&](const SerialPortRecord& p) {
            return p.is_usb && p.vid == port.vid && p.pid == port.pid;
        });
    const UsbDeviceRecord* only = nullptr;
    int devices_with_id = 0;
    for (const UsbDeviceRecord& d : devices)
        if (same_id(port, d)) {
            ++devices_with_id;
            only = &d;
        }
    if (ports_with_id == 1 && devices_with_id == 1) {
        matched_by = "VID:PID (only one)";
        return only;
    }
    return nullptr;
}

}  // namespace

std::vector<DiscoveredPort> match_ports(const std::vector<SerialPortRecord>& ports,
                                        const std::vector<UsbDeviceRecord>& devices) {
    std::vector<DiscoveredPort> result;
    result.reserve(ports.size());
    for (const SerialPortRecord& port : ports) {
        DiscoveredPort found;
        found.port = port;
        if (const UsbDeviceRecord* device = find_match(port, ports, devices, found.matched_by))
            found.usb = *device;
        if (port.is_usb)
            found.board = find_known_board(port.vid, port.pid);
        else if (found.usb)
            found.board = find_known_board(found.usb->vid, found.usb->pid);
        result.push_back(std::move(found));
    }
    return result;
}

std::vector<UsbDeviceRecord> boards_without_port(const std::vector<DiscoveredPort>& matched,
                                                 const std::vector<UsbDeviceRecord>& devices) {
    std::vector<UsbDeviceRecord> result;
    for (const UsbDeviceRecord& d : devices) {
        if (!find_known_board(d.vid, d.pid)) continue;
        const bool has_port =
            std::any_of(matched.begin(), matched.end(), [&](const DiscoveredPort& p) {
                return p.usb && p.usb->bus == d.bus && p.usb->address == d.address;
            });
        if (!has_port) result.push_back(d);
    }
    return result;
}

}  // namespace lamina
