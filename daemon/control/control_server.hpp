// The control socket (CONTROL_API.md): a Unix stream socket at a path (mode
// 0660, group `lamina` when that group exists) or the one systemd handed over
// by socket activation. Accepts clients, reads their peer credentials
// (SO_PEERCRED), and broadcasts notifications `notify.<topic>` with a
// monotonic `seq` and a `timestamp` to the sessions subscribed to the topic.
// Adds the built-in `subscribe` method. Event-loop thread only.
#pragma once

#include <memory>
#include <set>
#include <string>

#include <asio.hpp>

#include "daemon/control/dispatcher.hpp"
#include "daemon/control/method_table.hpp"
#include "daemon/control/session.hpp"

namespace lamina::control {

struct ServerOptions {
    std::string socket_path;     // used when no socket was handed over
    int activated_fd = -1;       // a listening socket from systemd, or −1
    SessionLimits limits;
};

class ControlServer {
public:
    // Registers `subscribe` in `methods`; the table must outlive the server.
    ControlServer(asio::io_context& io, MethodTable& methods, ServerOptions options);
    ~ControlServer();

    // Binds (or adopts) and starts accepting. Throws std::runtime_error with
    // the path and the reason when the socket cannot be made.
    void start();
    void stop();

    void notify(const std::string& topic, rpc::json params);
    std::size_t client_count() const { return sessions_.size(); }
    const std::string& describe() const { return description_; }

    static const std::set<std::string>& topics();

private:
    void accept_next();
    void bind_path();

    asio::io_context& io_;
    Dispatcher dispatcher_;
    ServerOptions options_;
    asio::local::stream_protocol::acceptor acceptor_;
    std::set<std::shared_ptr<Session>> sessions_;
    long long seq_ = 0;
    bool owns_path_ = false;
    std::string description_;
};

}  // namespace lamina::control
