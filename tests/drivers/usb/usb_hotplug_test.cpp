// The hot-plug watcher starts where libusb supports it (polled from the
// event loop) and otherwise says why; never a crash.
#include "drivers/usb/usb_hotplug.hpp"

#include <chrono>

#include <gtest/gtest.h>

namespace lamina {
namespace {

TEST(UsbHotplug, StartsOrSaysWhyNot) {
    asio::io_context io;
    std::string why_not;
    auto watcher = UsbHotplugWatcher::start(
        io, [](const UsbHotplugEvent&) {}, why_not);
    if (!watcher) {
        EXPECT_FALSE(why_not.empty());
    } else {
        io.run_for(std::chrono::milliseconds(250));  // polls libusb from the loop without trouble
        watcher.reset();
        io.run_for(std::chrono::milliseconds(10));
    }
}

}  // namespace
}  // namespace lamina
