// Discovery on whatever machine runs the tests: without USB (CI containers)
// it reports no USB, says why in one log line, and still lists serial ports.
#include "drivers/usb/port_discovery.hpp"

#include <gtest/gtest.h>

#include "drivers/transport/driver_log.hpp"

namespace lamina {
namespace {

TEST(PortDiscovery, RunsCleanlyWithOrWithoutAUsbBus) {
    std::vector<std::string> notes;
    DriverLogSink previous =
        set_driver_log_sink([&](const std::string& line) { notes.push_back(line); });
    DiscoveryReport report;
    EXPECT_NO_THROW(report = discover_ports());
    set_driver_log_sink(previous);
    if (report.usb_available) {
        EXPECT_TRUE(report.fallback_reason.empty());
        EXPECT_TRUE(notes.empty());
    } else {
        EXPECT_FALSE(report.fallback_reason.empty());
        ASSERT_EQ(notes.size(), 1u);
        EXPECT_NE(notes[0].find("listing serial ports only"), std::string::npos) << notes[0];
        for (const DiscoveredPort& port : report.ports) EXPECT_FALSE(port.usb.has_value());
        EXPECT_TRUE(report.boards_without_port.empty());
    }
    for (const DiscoveredPort& port : report.ports) EXPECT_FALSE(port.port.path.empty());
}

}  // namespace
}  // namespace lamina
