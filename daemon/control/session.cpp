// See session.hpp.
#include "daemon/control/session.hpp"

#include "daemon/common/log.hpp"

namespace lamina::control {

Session::Session(asio::local::stream_protocol::socket socket, const Dispatcher& dispatcher,
                 SessionLimits limits, PeerCredentials peer, Closed on_closed)
    : socket_(std::move(socket)),
      write_timer_(socket_.get_executor()),
      dispatcher_(dispatcher),
      limits_(limits),
      peer_(peer),
      on_closed_(std::move(on_closed)) {}

void Session::start() { read_more(); }

void Session::read_more() {
    socket_.async_read_some(asio::buffer(read_buffer_),
                            [self = shared_from_this()](std::error_code ec, std::size_t n) {
                                if (!self->open_) return;
                                if (ec) {
                                    self->close(ec == asio::error::eof ? "client closed" : ec.message());
                                    return;
                                }
                                self->take_bytes(std::string_view(self->read_buffer_.data(), n));
                                if (self->open_) self->read_more();
                            });
}

void Session::take_bytes(std::string_view bytes) {
    while (!bytes.empty() && open_) {
        std::size_t newline = bytes.find('\n');
        std::string_view piece = bytes.substr(0, newline);
        if (!discarding_) {
            if (partial_.size() + piece.size() > limits_.max_request_bytes) {
                discarding_ = true;
                partial_.clear();
                partial_.shrink_to_fit();
                send_line(rpc::error_reply(nullptr, rpc::too_large,
                                           "request too large: a line may hold at most " +
                                               std::to_string(limits_.max_request_bytes) + " bytes")
                              .dump());
            } else {
                partial_.append(piece);
            }
        }
        if (newline == std::string_view::npos) return;
        if (!discarding_) {
            std::string line = std::move(partial_);
            partial_.clear();
            if (!line.empty() && line.back() == '\r') line.pop_back();
            if (line.find_first_not_of(" \t") != std::string::npos) take_line(line);
        }
        discarding_ = false;
        bytes.remove_prefix(newline + 1);
    }
}

void Session::take_line(std::string_view line) {
    CallContext context{peer_, shared_from_this()};
    std::weak_ptr<Session> weak = shared_from_this();
    dispatcher_.handle_line(line, context, [weak](std::string reply) {
        if (auto self = weak.lock(); self && self->open_) self->send_line(std::move(reply));
    });
}

void Session::send_line(std::string line) {
    if (!open_) return;
    line += '\n';
    outgoing_bytes_ += line.size();
    outgoing_.push_back(std::move(line));
    if (outgoing_bytes_ > limits_.max_pending_output_bytes) {
        close("dropped: the client is not reading (" + std::to_string(outgoing_bytes_) + " bytes unsent)");
        return;
    }
    if (!writing_) write_next();
}

void Session::write_next() {
    if (outgoing_.empty() || !open_) {
        writing_ = false;
        return;
    }
    writing_ = true;
    write_timer_.expires_after(limits_.write_stall_timeout);
    write_timer_.async_wait([weak = weak_from_this()](std::error_code ec) {
        if (ec) return;
        if (auto self = weak.lock(); self && self->open_ && self->writing_)
            self->close("dropped: the client stopped reading");
    });
    asio::async_write(socket_, asio::buffer(outgoing_.front()),
                      [self = shared_from_this()](std::error_code ec, std::size_t) {
                          self->write_timer_.cancel();
                          if (!self->open_) return;
                          if (ec) {
                              self->close("write failed: " + ec.message());
                              return;
                          }
                          self->outgoing_bytes_ -= self->outgoing_.front().size();
                          self->outgoing_.pop_front();
                          self->write_next();
                      });
}

void Session::close(const std::string& why) {
    if (!open_) return;
    open_ = false;
    log_debug("control", "client " + peer_.describe() + " closed: " + why);
    if (why.rfind("dropped", 0) == 0) log_warning("control", "client " + peer_.describe() + " " + why);
    std::error_code ignored;
    socket_.shutdown(asio::socket_base::shutdown_both, ignored);
    socket_.close(ignored);
    write_timer_.cancel();
    outgoing_.clear();
    if (on_closed_) on_closed_(*this);
}

}  // namespace lamina::control
