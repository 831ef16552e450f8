// discover_ports (see port_discovery.hpp).
#include "drivers/usb/port_discovery.hpp"

#include "drivers/transport/driver_log.hpp"
#include "drivers/usb/port_matching.hpp"
#include "drivers/usb/serial_enumeration.hpp"
#include "drivers/usb/usb_enumeration.hpp"

namespace lamina {

DiscoveryReport discover_ports() {
    DiscoveryReport report;
    std::vector<SerialPortRecord> ports = list_serial_ports();
    std::vector<UsbDeviceRecord> devices;
    std::string why_not;
    if (auto context = UsbContext::open(why_not)) {
        if (auto listed = context->list_devices(why_not)) {
            devices = std::move(*listed);
            if (devices.empty()) why_not = "no USB bus visible (no devices, not even a root hub)";
        }
    }
    report.usb_available = !devices.empty();
    if (!report.usb_available) {
        report.fallback_reason = why_not;
        driver_log("USB discovery unavailable: " + why_not + "; listing serial ports only");
    }
    report.ports = match_ports(ports, devices);
    report.boards_without_port = boards_without_port(report.ports, devices);
    return report;
}

}  // namespace lamina
