// The one byte-path interface between the printer link and a device: a real
// serial port (termios + asio::posix::stream_descriptor) or the host side of
// the mock printer's pty use the same implementation; tests may also use an
// in-memory pair. Everything here runs on the event-loop thread that owns the
// io_context the transport was created with; callbacks are invoked there.
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace lamina {

class Transport {
public:
    using BytesHandler = std::function<void(std::string_view bytes)>;
    // Called once when the device goes away (EIO, hang-up, unplug) or the
    // transport is closed by error; `reason` says why, e.g. "device vanished: EIO".
    using ClosedHandler = std::function<void(const std::string& reason)>;

    virtual ~Transport() = default;

    // Begin delivering received bytes. Call once, after opening.
    virtual void start(BytesHandler on_bytes, ClosedHandler on_closed) = 0;
    // Queue bytes for writing; writes happen in order, asynchronously.
    virtual void write(std::string bytes) = 0;
    // Write bytes ahead of everything still queued (emergency stop).
    virtual void write_urgent(std::string bytes) = 0;
    // Bytes queued but not yet handed to the device.
    virtual std::size_t pending_bytes() const = 0;
    virtual void close() = 0;
    virtual bool is_open() const = 0;
    // Human-readable: "/dev/ttyACM0 at 115200 baud".
    virtual std::string describe() const = 0;
};

}  // namespace lamina
