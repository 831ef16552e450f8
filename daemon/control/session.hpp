// One client connection to the control socket, on the event-loop thread.
// Reads newline-framed requests (a line longer than the limit is answered
// with −32006 and skipped up to its newline; the connection stays usable),
// hands each line to the dispatcher, and writes replies and notifications in
// order, one write at a time. A client that stops reading is dropped: when
// its unsent output passes a bound, or a write makes no progress for a while.
#pragma once

#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <set>
#include <string>

#include <asio.hpp>

#include "daemon/control/dispatcher.hpp"

namespace lamina::control {

struct SessionLimits {
    std::size_t max_request_bytes = 1 << 20;
    std::size_t max_pending_output_bytes = 16 << 20;  // past this the client is not reading
    std::chrono::milliseconds write_stall_timeout{10000};
};

class Session : public std::enable_shared_from_this<Session> {
public:
    using Closed = std::function<void(Session&)>;
    Session(asio::local::stream_protocol::socket socket, const Dispatcher& dispatcher,
            SessionLimits limits, PeerCredentials peer, Closed on_closed);

    void start();
    // Queue one line (a newline is added). Drops the client if it is not reading.
    void send_line(std::string line);
    void close(const std::string& why);

    void subscribe(const std::set<std::string>& topics) { topics_.insert(topics.begin(), topics.end()); }
    bool subscribed(const std::string& topic) const { return topics_.contains(topic); }
    const PeerCredentials& peer() const { return peer_; }
    bool is_open() const { return open_; }

private:
    void read_more();
    void take_bytes(std::string_view bytes);
    void take_line(std::string_view line);
    void write_next();

    asio::local::stream_protocol::socket socket_;
    asio::steady_timer write_timer_;
    const Dispatcher& dispatcher_;
    SessionLimits limits_;
    PeerCredentials peer_;
    Closed on_closed_;
    std::array<char, 65536> read_buffer_{};
    std::string partial_;       // the current line so far
    bool discarding_ = false;   // skipping the rest of an oversized line
    std::deque<std::string> outgoing_;
    std::size_t outgoing_bytes_ = 0;
    bool writing_ = false;
    bool open_ = true;
    std::set<std::string> topics_;
};

}  // namespace lamina::control
