// Listing USB devices with libusb: VID:PID, bus, address and port path
// always; serial number, manufacturer and product strings where the device
// can be opened (permissions). A libusb context wrapper shared with the
// hot-plug watcher. Runs on the caller's thread.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "drivers/usb/usb_records.hpp"

struct libusb_context;
struct libusb_device;

namespace lamina {

class UsbContext {
  public:
    // nullopt (with the reason in `why_not`) when libusb cannot start.
    static std::unique_ptr<UsbContext> open(std::string& why_not);
    ~UsbContext();
    UsbContext(const UsbContext&) = delete;
    UsbContext& operator=(const UsbContext&) = delete;

    libusb_context* get() const { return context_; }
    // Every device on every bus; nullopt with the reason when listing fails.
    std::optional<std::vector<UsbDeviceRecord>> list_devices(std::string& why_not) const;
    bool supports_hotplug() const;

  private:
    explicit UsbContext(libusb_context* context) : context_(context) {}
    libusb_context* context_;
};

// Reads one device's descriptor and location, and with read_strings its
// serial/manufacturer/product (this opens the device: not inside a libusb
// hot-plug callback, and not for a device that has left).
UsbDeviceRecord describe_usb_device(libusb_device* device, bool read_strings = true);

}  // namespace lamina
