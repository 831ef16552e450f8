// Serial port enumeration through libserialport (see serial_enumeration.hpp).
#include "drivers/usb/serial_enumeration.hpp"

#include <libserialport.h>

#include <algorithm>
#include <stdexcept>

namespace lamina {

namespace {
std::string text_or_empty(const char* text) {
    return text ? text : "";
}

SerialPortRecord describe(sp_port* port) {
    SerialPortRecord record;
    record.path = text_or_empty(sp_get_port_name(port));
    record.description = text_or_empty(sp_get_port_description(port));
    if (sp_get_port_transport(port) == SP_TRANSPORT_USB) {
        int vid = 0, pid = 0;
        if (sp_get_port_usb_vid_pid(port, &vid, &pid) == SP_OK) {
            record.is_usb = true;
            record.vid = static_cast<std::uint16_t>(vid);
            record.pid = static_cast<std::uint16_t>(pid);
        }
        record.serial = text_or_empty(sp_get_port_usb_serial(port));
        int bus = -1, address = -1;
        if (sp_get_port_usb_bus_address(port, &bus, &address) == SP_OK) {
            record.bus = bus;
            record.address = address;
        }
    }
    return record;
}
}  // namespace

std::vector<SerialPortRecord> list_serial_ports() {
    sp_port** ports = nullptr;
    if (sp_list_ports(&ports) != SP_OK) {
        char* message = sp_last_error_message();
        std::string why = text_or_empty(message);
        sp_free_error_message(message);
        throw std::runtime_error("cannot list serial ports: " + why);
    }
    std::vector<SerialPortRecord> result;
    for (int i = 0; ports[i]; ++i) result.push_back(describe(ports[i]));
    sp_free_port_list(ports);
    std::sort(result.begin(), result.end(),
              [](const SerialPortRecord& a, const SerialPortRecord& b) { return a.path < b.path; });
    return result;
}

}  // namespace lamina
