// Matching fabricated serial ports to fabricated USB devices.
#include "drivers/usb/port_matching.hpp"

#include <gtest/gtest.h>

namespace lamina {
namespace {

SerialPortRecord usb_port(const std::string& path, std::uint16_t vid, std::uint16_t pid,
                          const std::string& serial, int bus = -1, int address = -1) {
    SerialPortRecord port;
    port.path = path;
    port.is_usb = true;
    port.vid = vid;
    port.pid = pid;
    port.serial = serial;
    port.bus = bus;
    port.address = address;
    return port;
}

UsbDeviceRecord device(std::uint16_t vid, std::uint16_t pid, const std::string& serial, int bus,
                       int address, const std::string& path) {
    UsbDeviceRecord d;
    d.vid = vid;
    d.pid = pid;
    d.serial = serial;
    d.bus = bus;
    d.address = address;
    d.port_path = path;
    return d;
}

TEST(PortMatching, MatchesByVidPidAndSerialNumber) {
    auto found = match_ports({usb_port("/dev/ttyACM0", 0x2c99, 0x0002, "CZPX1234"),
                              usb_port("/dev/ttyACM1", 0x2c99, 0x0002, "CZPX9999")},
                             {device(0x2c99, 0x0002, "CZPX9999", 1, 7, "1-2"),
                              device(0x2c99, 0x0002, "CZPX1234", 1, 5, "1-1")});
    ASSERT_EQ(found.size(), 2u);
    ASSERT_TRUE(found[0].usb);
    EXPECT_EQ(found[0].usb->port_path, "1-1");
    EXPECT_EQ(found[0].matched_by, "VID:PID and serial");
    ASSERT_TRUE(found[1].usb);
    EXPECT_EQ(found[1].usb->port_path, "1-2");
    ASSERT_NE(found[0].board, nullptr);
    EXPECT_FALSE(found[0].board->generic_bridge);
}

TEST(PortMatching, TellsIdenticalSerialLessBridgesApartByBusAddress) {
    // Two CH340 boards: same VID:PID, no serial numbers.
    auto found = match_ports(
        {usb_port("/dev/ttyUSB0", 0x1a86, 0x7523, "", 3, 9),
         usb_port("/dev/ttyUSB1", 0x1a86, 0x7523, "", 3, 4)},
        {device(0x1a86, 0x7523, "", 3, 4, "3-1.1"), device(0x1a86, 0x7523, "", 3, 9, "3-1.2")});
    ASSERT_TRUE(found[0].usb && found[1].usb);
    EXPECT_EQ(found[0].usb->port_path, "3-1.2");
    EXPECT_EQ(found[1].usb->port_path, "3-1.1");
    EXPECT_EQ(found[0].matched_by, "bus address");
    EXPECT_TRUE(found[0].board->generic_bridge);
}

TEST(PortMatching, IdenticalBridgesWithoutLocationStayUnmatched) {
    auto found = match_ports(
        {usb_port("/dev/ttyUSB0", 0x1a86, 0x7523, ""),
         usb_port("/dev/ttyUSB1", 0x1a86, 0x7523, "")},
        {device(0x1a86, 0x7523, "", 3, 4, "3-1.1"), device(0x1a86, 0x7523, "", 3, 9, "3-1.2")});
    EXPECT_FALSE(found[0].usb);
    EXPECT_FALSE(found[1].usb);
    EXPECT_NE(found[0].board, nullptr);  // still flagged from the port's own VID:PID
}

TEST(PortMatching, ASingleDeviceWithTheIdMatchesWithoutSerial) {
    auto found = match_ports(
        {usb_port("/dev/ttyUSB0", 0x1a86, 0x7523, "")},
        {device(0x1a86, 0x7523, "", 3, 4, "3-1.1"), device(0x046d, 0xc52b, "", 3, 2, "3-2")});
    ASSERT_TRUE(found[0].usb);
    EXPECT_EQ(found[0].matched_by, "VID:PID (only one)");
}

TEST(PortMatching, NonUsbPortsAreListedWithoutBoard) {
    SerialPortRecord native;
    native.path = "/dev/ttyS0";
    native.description = "16550A";
    auto found = match_ports({native}, {device(0x2341, 0x0042, "", 1, 3, "1-1")});
    ASSERT_EQ(found.size(), 1u);
    EXPECT_FALSE(found[0].usb);
    EXPECT_EQ(found[0].board, nullptr);
}

TEST(PortMatching, UnknownUsbDevicesAreNotBoards) {
    auto found = match_ports({usb_port("/dev/ttyACM0", 0x1234, 0x5678, "X")},
                             {device(0x1234, 0x5678, "X", 1, 2, "1-1")});
    ASSERT_TRUE(found[0].usb);
    EXPECT_EQ(found[0].board, nullptr);
}

TEST(PortMatching, KnownBoardsWithoutPortAreReported) {
    std::vector<UsbDeviceRecord> devices = {
        device(0x0483, 0xdf11, "", 1, 8, "1-3"),   // STM32 DFU
        device(0x2341, 0x0042, "A", 1, 3, "1-1"),  // matched below
        device(0x046d, 0xc52b, "", 1, 2, "1-2")};  // a mouse
    auto matched = match_ports({usb_port("/dev/ttyACM0", 0x2341, 0x0042, "A")}, devices);
    auto orphans = boards_without_port(matched, devices);
    ASSERT_EQ(orphans.size(), 1u);
    EXPECT_EQ(orphans[0].pid, 0xdf11);
}

TEST(PortMatching, NoPortsNoDevicesNothingFound) {
    EXPECT_TRUE(match_ports({}, {}).empty());
}

}  // namespace
}  // namespace lamina
