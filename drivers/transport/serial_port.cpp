// open_serial_port: open, lock, configure and wrap a tty (see serial_port.hpp).
// Runs on the caller's thread (normally the event loop); blocks only for the
// 100 ms of a DTR reset pulse.
#include "drivers/transport/serial_port.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <termios.h>

#include <cerrno>
#include <cstring>
#include <thread>

#include "drivers/transport/baud_rate.hpp"
#include "drivers/transport/driver_log.hpp"
#include "drivers/transport/fd_transport.hpp"
#include "drivers/transport/pty_pair.hpp"

namespace lamina {

namespace {

[[noreturn]] void fail(const SerialOptions& options, const std::string& what, int error) {
    throw TransportError(options.path + ": " + what + ": " + std::strerror(error));
}

void lock_exclusively(int fd, const SerialOptions& options) {
    // TIOCEXCL refuses further open() calls by other users (root bypasses it);
    // flock catches every cooperating opener, root included.
    if (::ioctl(fd, TIOCEXCL) != 0 && errno != ENOTTY) fail(options, "TIOCEXCL", errno);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        if (errno == EWOULDBLOCK)
            throw TransportError(options.path + ": already in use by another program (locked)");
        fail(options, "flock", errno);
    }
}

void set_dtr(int fd, bool high, const SerialOptions& options) {
    int bits = TIOCM_DTR;
    if (::ioctl(fd, high ? TIOCMBIS : TIOCMBIC, &bits) == 0) return;
    if (errno == ENOTTY || errno == EINVAL) {
        driver_log(options.path + ": no modem-control lines (a pty?): DTR policy ignored");
        return;
    }
    fail(options, "setting DTR", errno);
}

void apply_dtr_policy(int fd, const SerialOptions& options) {
    switch (options.dtr) {
        case DtrPolicy::keep:
            return;
        case DtrPolicy::assert_high:
            set_dtr(fd, true, options);
            return;
        case DtrPolicy::pulse_reset:
            set_dtr(fd, false, options);
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            set_dtr(fd, true, options);
            return;
    }
}

}  // namespace

DtrPolicy parse_dtr_policy(const std::string& text) {
    if (text == "keep") return DtrPolicy::keep;
    if (text == "assert") return DtrPolicy::assert_high;
    if (text == "pulse") return DtrPolicy::pulse_reset;
    throw TransportError("DTR policy '" + text + "' is not one of keep, assert, pulse");
}

std::unique_ptr<Transport> open_serial_port(asio::io_context& io, const SerialOptions& options) {
    if (options.baud == 0) throw TransportError(options.path + ": baud rate must be positive");
    UniqueFd fd(::open(options.path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
    if (!fd.valid()) {
        if (errno == EBUSY)
            throw TransportError(options.path + ": already in use by another program (exclusive)");
        fail(options, "cannot open", errno);
    }
    if (!::isatty(fd.get())) throw TransportError(options.path + ": not a terminal device");
    lock_exclusively(fd.get(), options);
    if (int e = make_raw(fd.get()); e != 0) fail(options, "configuring raw 8N1", e);
    if (int e = set_baud_rate(fd.get(), options.baud); e != 0)
        fail(options, "setting " + std::to_string(options.baud) + " baud", e);
    apply_dtr_policy(fd.get(), options);
    ::tcflush(fd.get(), TCIFLUSH);  // stale bytes from before we opened are not replies
    std::string description = options.path + " at " + std::to_string(options.baud) + " baud";
    return std::make_unique<FdTransport>(io, std::move(fd), std::move(description));
}

}  // namespace lamina
