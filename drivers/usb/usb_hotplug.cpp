// The hot-plug watcher (see usb_hotplug.hpp).
#include "drivers/usb/usb_hotplug.hpp"

#include <libusb-1.0/libusb.h>

#include <chrono>
#include <vector>

#include <asio/steady_timer.hpp>

#include "drivers/usb/usb_enumeration.hpp"

namespace lamina {

struct UsbHotplugWatcher::State : std::enable_shared_from_this<UsbHotplugWatcher::State> {
    State(asio::io_context& io, std::unique_ptr<UsbContext> usb, Handler on_event)
        : timer(io), context(std::move(usb)), handler(std::move(on_event)) {}

    asio::steady_timer timer;
    std::unique_ptr<UsbContext> context;
    Handler handler;
    libusb_hotplug_callback_handle callback_handle = 0;
    bool registered = false;
    bool stopped = false;
    // Filled inside libusb's callback, handled after libusb_handle_events returns.
    std::vector<std::pair<UsbHotplugEvent::Kind, libusb_device*>> queued;

    static int LIBUSB_CALL on_hotplug(libusb_context*, libusb_device* device,
                                      libusb_hotplug_event event, void* user_data) {
        auto* self = static_cast<State*>(user_data);
        libusb_ref_device(device);
        self->queued.emplace_back(event == LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED
                                      ? UsbHotplugEvent::Kind::arrived
                                      : UsbHotplugEvent::Kind::left,
                                  device);
        return 0;  // stay registered
    }

    void poll() {
        if (stopped) return;
        timeval zero{0, 0};
        libusb_handle_events_timeout_completed(context->get(), &zero, nullptr);
        auto events = std::move(queued);
        queued.clear();
        for (auto& [kind, device] : events) {
            UsbHotplugEvent event{
                kind, describe_usb_device(device, kind == UsbHotplugEvent::Kind::arrived)};
            libusb_unref_device(device);
            if (handler && !stopped) handler(event);
        }
        timer.expires_after(std::chrono::milliseconds(200));
        timer.async_wait([self = shared_from_this()](asio::error_code ec) {
            if (!ec) self->poll();
        });
    }

    void stop() {
        stopped = true;
        timer.cancel();
        if (registered) libusb_hotplug_deregister_callback(context->get(), callback_handle);
        registered = false;
        for (auto& queued_event : queued) libusb_unref_device(queued_event.second);
        queued.clear();
    }
};

std::unique_ptr<UsbHotplugWatcher> UsbHotplugWatcher::start(asio::io_context& io, Handler handler,
                                                            std::string& why_not) {
    auto usb = UsbContext::open(why_not);
    if (!usb) return nullptr;
    if (!usb->supports_hotplug()) {
        why_not = "libusb has no hot-plug support on this system";
        return nullptr;
    }
    auto listed = usb->list_devices(why_not);
    if (!listed) return nullptr;
    if (listed->empty()) {
        why_not = "no USB bus visible (no devices, not even a root hub)";
        return nullptr;
    }
    auto state = std::make_shared<State>(io, std::move(usb), std::move(handler));
    const int error = libusb_hotplug_register_callback(
        state->context->get(),
        static_cast<libusb_hotplug_event>(LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED |
                                          LIBUSB_HOTPLUG_EVENT_DEVICE_LEFT),
        LIBUSB_HOTPLUG_NO_FLAGS, LIBUSB_HOTPLUG_MATCH_ANY, LIBUSB_HOTPLUG_MATCH_ANY,
        LIBUSB_HOTPLUG_MATCH_ANY, &State::on_hotplug, state.get(), &state->callback_handle);
    if (error != LIBUSB_SUCCESS) {
        why_not =
            std::string("libusb_hotplug_register_callback failed: ") + libusb_error_name(error);
        return nullptr;
    }
    state->registered = true;
    state->poll();
    return std::unique_ptr<UsbHotplugWatcher>(new UsbHotplugWatcher(std::move(state)));
}

UsbHotplugWatcher::~UsbHotplugWatcher() {
    state_->stop();
}

}  // namespace lamina
