// USB enumeration through libusb (see usb_enumeration.hpp).
#include "drivers/usb/usb_enumeration.hpp"

#include <libusb-1.0/libusb.h>

#include <algorithm>

namespace lamina {

std::unique_ptr<UsbContext> UsbContext::open(std::string& why_not) {
    libusb_context* context = nullptr;
    if (int error = libusb_init(&context); error != 0) {
        why_not = std::string("libusb_init failed: ") + libusb_error_name(error);
        return nullptr;
    }
    return std::unique_ptr<UsbContext>(new UsbContext(context));
}

UsbContext::~UsbContext() {
    libusb_exit(context_);
}

bool UsbContext::supports_hotplug() const {
    return libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG) != 0;
}

namespace {
std::string read_string(libusb_device_handle* handle, std::uint8_t index) {
    if (!handle || index == 0) return {};
    unsigned char text[256] = {};
    const int length = libusb_get_string_descriptor_ascii(handle, index, text, sizeof text);
    if (length <= 0) return {};
    return std::string(reinterpret_cast<const char*>(text), static_cast<std::size_t>(length));
}
}  // namespace

UsbDeviceRecord describe_usb_device(libusb_device* device, bool read_strings) {
    UsbDeviceRecord record;
    libusb_device_descriptor descriptor{};
    if (libusb_get_device_descriptor(device, &descriptor) == 0) {
        record.vid = descriptor.idVendor;
        record.pid = descriptor.idProduct;
    }
    record.bus = libusb_get_bus_number(device);
    record.address = libusb_get_device_address(device);
    std::uint8_t ports[8] = {};
    const int depth = libusb_get_port_numbers(device, ports, sizeof ports);
    record.port_path = std::to_string(record.bus);
    for (int i = 0; i < depth; ++i) {
        record.port_path += i == 0 ? '-' : '.';
        record.port_path += std::to_string(ports[i]);
    }
    libusb_device_handle* handle = nullptr;
    if (read_strings && libusb_open(device, &handle) == 0) {
        record.serial = read_string(handle, descriptor.iSerialNumber);
        record.manufacturer = read_string(handle, descriptor.iManufacturer);
        record.product = read_string(handle, descriptor.iProduct);
        libusb_close(handle);
    }
    return record;
}

std::optional<std::vector<UsbDeviceRecord>> UsbContext::list_devices(std::string& why_not) const {
    libusb_device** list = nullptr;
    const ssize_t count = libusb_get_device_list(context_, &list);
    if (count < 0) {
        why_not = std::string("libusb_get_device_list failed: ") +
                  libusb_error_name(static_cast<int>(count));
        return std::nullopt;
    }
    std::vector<UsbDeviceRecord> devices;
    for (ssize_t i = 0; i < count; ++i) devices.push_back(describe_usb_device(list[i]));
    libusb_free_device_list(list, 1);
    std::sort(devices.begin(), devices.end(),
              [](const UsbDeviceRecord& a, const UsbDeviceRecord& b) {
                  return a.port_path < b.port_path;
              });
    return devices;
}

}  // namespace lamina
