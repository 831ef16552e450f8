// Finding a re-enumerated printer's port by VID:PID and USB serial number
// (drivers/usb/port_lookup.hpp).
#include "drivers/usb/port_lookup.hpp"

#include <gtest/gtest.h>

namespace lamina {
namespace {

DiscoveredPort usb_port(const std::string& path, std::uint16_t vid, std::uint16_t pid, const std::string& serial) {
    DiscoveredPort port;
    port.port.path = path;
    port.port.is_usb = true;
    port.port.vid = vid;
    port.port.pid = pid;
    port.port.serial = serial;
    return port;
}

TEST(PortLookup, FindsThePortThatNowCarriesTheSameSerialNumber) {
    const std::vector<DiscoveredPort> ports = {usb_port("/dev/ttyACM0", 0x2c99, 0x0002, "CZPX1234"),
                                               usb_port("/dev/ttyACM1", 0x2c99, 0x0002, "CZPX9999")};
    EXPECT_EQ(find_port_by_identity(ports, {0x2c99, 0x0002, "CZPX9999"}), "/dev/ttyACM1");
}

TEST(PortLookup, PrefersTheMatchedUsbDeviceRecord) {
    DiscoveredPort port = usb_port("/dev/ttyUSB0", 0, 0, "");
    port.usb = UsbDeviceRecord{0x1a86, 0x7523, "A1B2", "", "", 1, 4, "1-2"};
    EXPECT_EQ(find_port_by_identity({port}, {0x1a86, 0x7523, "A1B2"}), "/dev/ttyUSB0");
}

TEST(PortLookup, ReportsNothingWhenThePrinterIsNotBackYet) {
    const std::vector<DiscoveredPort> ports = {usb_port("/dev/ttyACM0", 0x2c99, 0x0002, "OTHER")};
    EXPECT_EQ(find_port_by_identity(ports, {0x2c99, 0x0002, "CZPX1234"}), std::nullopt);
    EXPECT_EQ(find_port_by_identity({}, {0x2c99, 0x0002, "CZPX1234"}), std::nullopt);
}

TEST(PortLookup, RefusesToGuessBetweenTwoPortsWithOneSerialOrWithoutOne) {
    const std::vector<DiscoveredPort> ports = {usb_port("/dev/ttyACM0", 0x2c99, 0x0002, "SAME"),
                                               usb_port("/dev/ttyACM1", 0x2c99, 0x0002, "SAME")};
    EXPECT_EQ(find_port_by_identity(ports, {0x2c99, 0x0002, "SAME"}), std::nullopt);
    EXPECT_EQ(find_port_by_identity({usb_port("/dev/ttyUSB0", 0x1a86, 0x7523, "")}, {0x1a86, 0x7523, ""}),
              std::nullopt);
}

}  // namespace
}  // namespace lamina
