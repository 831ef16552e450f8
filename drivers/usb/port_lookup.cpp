// Port lookup by USB identity (see port_lookup.hpp).
#include "drivers/usb/port_lookup.hpp"

namespace lamina {

std::optional<UsbIdentity> usb_identity(const DiscoveredPort& port) {
    if (port.usb && !port.usb->serial.empty()) return UsbIdentity{port.usb->vid, port.usb->pid, port.usb->serial};
    if (port.port.is_usb && !port.port.serial.empty()) {
        return UsbIdentity{port.port.vid, port.port.pid, port.port.serial};
    }
    return std::nullopt;
}

std::optional<std::string> find_port_by_identity(const std::vector<DiscoveredPort>& ports,
                                                 const UsbIdentity& identity) {
    if (identity.serial.empty()) return std::nullopt;
    std::optional<std::string> found;
    for (const DiscoveredPort& port : ports) {
        const auto id = usb_identity(port);
        if (!id || id->vid != identity.vid || id->pid != identity.pid || id->serial != identity.serial) continue;
        if (found) return std::nullopt;  // two ports claim one serial number: refuse to guess
        found = port.port.path;
    }
    return found;
}

}  // namespace lamina
