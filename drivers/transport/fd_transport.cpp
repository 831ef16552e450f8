// FdTransport: the write queue, the urgent lane and the read loop over an
// asio::posix::stream_descriptor (see fd_transport.hpp). All handlers hold a
// shared_ptr to State, so destroying the FdTransport mid-operation is safe.
#include "drivers/transport/fd_transport.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <deque>

#include <asio/posix/stream_descriptor.hpp>
#include <asio/write.hpp>

namespace lamina {

std::string describe_device_error(int error_value, const std::string& category_message) {
    if (error_value == EIO) return "device vanished: EIO (" + category_message + ")";
    if (error_value == ENXIO || error_value == ENODEV)
        return "device vanished: no such device (" + category_message + ")";
    return "device error: " + category_message;
}

class FdTransport::State : public std::enable_shared_from_this<FdTransport::State> {
  public:
    State(asio::io_context& io, UniqueFd fd, std::string description)
        : descriptor_(io, fd.release()), description_(std::move(description)) {}

    void start(BytesHandler on_bytes, ClosedHandler on_closed) {
        on_bytes_ = std::move(on_bytes);
        on_closed_ = std::move(on_closed);
        read_more();
        write_next();
    }

    void enqueue(std::string bytes, bool urgent) {
        if (!open_ || bytes.empty()) return;
        if (urgent) {
            queue_.insert(queue_.begin() + static_cast<std::ptrdiff_t>(urgent_count_),
                          std::move(bytes));
            ++urgent_count_;
        } else {
            queue_.push_back(std::move(bytes));
        }
        write_next();
    }

    std::size_t pending_bytes() const {
        std::size_t total = in_flight_.size();
        for (const std::string& chunk : queue_) total += chunk.size();
        return total;
    }

    void close() {
        if (!open_) return;
        open_ = false;
        asio::error_code ignored;
        descriptor_.cancel(ignored);
        descriptor_.close(ignored);
        queue_.clear();
        in_flight_.clear();
    }

    bool is_open() const { return open_; }
    const std::string& description() const { return description_; }

  private:
    void read_more() {
        if (!open_ || !on_bytes_) return;
        descriptor_.async_read_some(
            asio::buffer(read_buffer_),
            [self = shared_from_this()](asio::error_code ec, std::size_t n) {
                self->on_read(ec, n);
            });
    }

    void on_read(asio::error_code ec, std::size_t n) {
        if (!open_ || ec == asio::error::operation_aborted) return;
        if (ec == asio::error::eof) return fail("device vanished: hang-up (end of file)");
        if (ec) return fail(describe_device_error(ec.value(), ec.message()));
        auto self = shared_from_this();  // on_bytes may destroy the owner
        on_bytes_(std::string_view(read_buffer_.data(), n));
        read_more();
    }

    void write_next() {
        if (!open_ || writing_ || queue_.empty() || !on_bytes_) return;
        in_flight_ = std::move(queue_.front());
        queue_.pop_front();
        if (urgent_count_ > 0) --urgent_count_;
        writing_ = true;
        asio::async_write(descriptor_, asio::buffer(in_flight_),
                          [self = shared_from_this()](asio::error_code ec, std::size_t) {
                              self->on_written(ec);
                          });
    }

    void on_written(asio::error_code ec) {
        writing_ = false;
        in_flight_.clear();
        if (!open_ || ec == asio::error::operation_aborted) return;
        if (ec) return fail(describe_device_error(ec.value(), ec.message()));
        write_next();
    }

    void fail(const std::string& reason) {
        if (!open_) return;
        close();
        if (auto handler = std::move(on_closed_)) handler(reason);
    }

    asio::posix::stream_descriptor descriptor_;
    std::string description_;
    BytesHandler on_bytes_;
    ClosedHandler on_closed_;
    std::array<char, 4096> read_buffer_{};
    std::deque<std::string> queue_;
    std::size_t urgent_count_ = 0;  // the first urgent_count_ chunks of queue_ are urgent
    std::string in_flight_;
    bool writing_ = false;
    bool open_ = true;
};

FdTransport::FdTransport(asio::io_context& io, UniqueFd fd, std::string description)
    : state_(std::make_shared<State>(io, std::move(fd), std::move(description))) {}

FdTransport::~FdTransport() {
    state_->close();
}

void FdTransport::start(BytesHandler on_bytes, ClosedHandler on_closed) {
    state_->start(std::move(on_bytes), std::move(on_closed));
}
void FdTransport::write(std::string bytes) {
    state_->enqueue(std::move(bytes), false);
}
void FdTransport::write_urgent(std::string bytes) {
    state_->enqueue(std::move(bytes), true);
}
std::size_t FdTransport::pending_bytes() const {
    return state_->pending_bytes();
}
void FdTransport::close() {
    state_->close();
}
bool FdTransport::is_open() const {
    return state_->is_open();
}
std::string FdTransport::describe() const {
    return state_->description();
}

}  // namespace lamina
