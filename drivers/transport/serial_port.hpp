// Opening a serial device (a real USB tty or the slave side of a pty) as a
// Transport: the path is opened non-blocking and exclusively (TIOCEXCL plus
// flock, so a second opener is refused with a clear message), configured raw
// 8N1 at any baud rate (termios2/BOTHER, so 250000 works), DTR handled by the
// chosen policy, and then driven by an asio::posix::stream_descriptor on the
// io_context's thread. libserialport is not used for the byte path: it refuses
// pty paths and needs modem-control ioctls a pty lacks; it is used only for
// enumeration (drivers/usb).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include <asio/io_context.hpp>

#include "drivers/transport/transport.hpp"

namespace lamina {

// Opening or configuring a port failed; the message names the path and why.
class TransportError : public std::runtime_error {
  public:
    explicit TransportError(const std::string& message) : std::runtime_error(message) {}
};

// What to do with the DTR line on open. Many boards (Arduino-style auto-reset)
// reset when DTR goes from low to high.
enum class DtrPolicy {
    keep,         // leave DTR as the driver set it (Linux raises it on open)
    assert_high,  // make sure DTR is high
    pulse_reset,  // drop DTR for 100 ms, then raise it: resets auto-reset boards
};

struct SerialOptions {
    std::string path;
    unsigned baud = 115200;
    DtrPolicy dtr = DtrPolicy::keep;
};

// Opens and configures the port; throws TransportError("<path>: <reason>").
// The returned transport lives on `io`'s thread.
std::unique_ptr<Transport> open_serial_port(asio::io_context& io, const SerialOptions& options);

// "keep", "assert", "pulse" → DtrPolicy; throws TransportError for anything else.
DtrPolicy parse_dtr_policy(const std::string& text);

}  // namespace lamina
