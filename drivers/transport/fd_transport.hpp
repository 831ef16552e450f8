// The one Transport implementation: an open tty (or pty) file descriptor
// driven by asio::posix::stream_descriptor. Reads are delivered as they come;
// writes go out in order from a queue, and write_urgent() bytes go ahead of
// everything still queued (never into the middle of a chunk already on its way).
// A read or write error (EIO, hang-up, end of file) closes the transport and
// calls on_closed once with the reason. Runs on the io_context's thread; the
// object may be destroyed inside its own callbacks.
#pragma once

#include <memory>
#include <string>

#include <asio/io_context.hpp>

#include "drivers/transport/transport.hpp"
#include "drivers/transport/unique_fd.hpp"

namespace lamina {

class FdTransport : public Transport {
public:
    // Takes ownership of `fd` (already configured and non-blocking).
    FdTransport(asio::io_context& io, UniqueFd fd, std::string description);
    ~FdTransport() override;

    void start(BytesHandler on_bytes, ClosedHandler on_closed) override;
    void write(std::string bytes) override;
    void write_urgent(std::string bytes) override;
    std::size_t pending_bytes() const override;
    void close() override;
    bool is_open() const override;
    std::string describe() const override;

    class State;

private:
    std::shared_ptr<State> state_;
};

// "device vanished: EIO (Input/output error)" and the like, for an error
// reported by a read or write on a tty.
std::string describe_device_error(int error_value, const std::string& category_message);

}  // namespace lamina
