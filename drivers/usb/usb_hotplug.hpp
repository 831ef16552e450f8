// USB hot-plug arrival and removal, delivered on the io_context's thread.
// libusb's hot-plug callbacks run inside libusb_handle_events, which a
// steady_timer here calls with a zero timeout every 200 ms: no thread of our
// own (libusb itself may run a udev monitor thread internally; it only
// queues events for handle_events). Where hot-plug is unsupported or there
// is no USB bus, start() says why and returns nullptr.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <asio/io_context.hpp>

#include "drivers/usb/usb_records.hpp"

namespace lamina {

struct UsbHotplugEvent {
    enum class Kind { arrived, left };
    Kind kind;
    UsbDeviceRecord device;  // strings only for arrivals
};

class UsbHotplugWatcher {
  public:
    using Handler = std::function<void(const UsbHotplugEvent&)>;
    static std::unique_ptr<UsbHotplugWatcher> start(asio::io_context& io, Handler handler,
                                                    std::string& why_not);
    ~UsbHotplugWatcher();
    UsbHotplugWatcher(const UsbHotplugWatcher&) = delete;
    UsbHotplugWatcher& operator=(const UsbHotplugWatcher&) = delete;

    struct State;

  private:
    explicit UsbHotplugWatcher(std::shared_ptr<State> state) : state_(std::move(state)) {}
    std::shared_ptr<State> state_;
};

}  // namespace lamina
