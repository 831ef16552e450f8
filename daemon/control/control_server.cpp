// See control_server.hpp.
#include "daemon/control/control_server.hpp"

#include <grp.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "daemon/common/log.hpp"

namespace lamina::control {

namespace {
PeerCredentials peer_of(int fd) {
    PeerCredentials peer;
    ucred credentials{};
    socklen_t length = sizeof credentials;
    if (::getsockopt(fd, SOL_SOCKET, SO_PEERCRED, &credentials, &length) == 0) {
        peer.pid = credentials.pid;
        peer.uid = credentials.uid;
        peer.gid = credentials.gid;
    }
    return peer;
}

double unix_time_now() {
    using namespace std::chrono;
    return duration<double>(system_clock::now().time_since_epoch()).count();
}
}  // namespace

const std::set<std::string>& ControlServer::topics() {
    static const std::set<std::string> all{"job", "layer", "temperature", "link", "log"};
    return all;
}

ControlServer::ControlServer(asio::io_context& io, MethodTable& methods, ServerOptions options)
    : io_(io), dispatcher_(methods), options_(std::move(options)), acceptor_(io) {
    // {"jsonrpc":"2.0","id":1,"method":"subscribe","params":{"topics":["job","layer"]}}
    // → {"jsonrpc":"2.0","id":1,"result":{"topics":["job","layer"]}}
    methods.add_immediate("subscribe", false, [](const CallContext& context, const rpc::Params& params) {
        std::set<std::string> wanted;
        for (const std::string& topic : params.string_list("topics")) {
            if (!topics().contains(topic))
                throw rpc::RpcError(rpc::invalid_params,
                                    "params.topics: unknown topic '" + topic + "' (job, layer, temperature, link, log)");
            wanted.insert(topic);
        }
        if (context.session) context.session->subscribe(wanted);
        return rpc::json{{"topics", wanted}};
    });
}

ControlServer::~ControlServer() { stop(); }

void ControlServer::bind_path() {
    const std::string& path = options_.socket_path;
    std::error_code ec;
    std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent, ec);
    struct stat info {};
    if (::lstat(path.c_str(), &info) == 0) {
        if (!S_ISSOCK(info.st_mode))
            throw std::runtime_error("control socket " + path + ": exists and is not a socket");
        ::unlink(path.c_str());  // a stale socket from an earlier run
    }
    asio::local::stream_protocol::endpoint endpoint(path);
    acceptor_.open(endpoint.protocol());
    acceptor_.bind(endpoint, ec);
    if (ec) throw std::runtime_error("control socket " + path + ": cannot bind: " + ec.message());
    acceptor_.listen(asio::socket_base::max_listen_connections);
    owns_path_ = true;
    if (::chmod(path.c_str(), 0660) != 0)
        log_warning("control", "cannot set mode 0660 on " + path + ": " + std::strerror(errno));
    if (group* lamina_group = ::getgrnam("lamina"); lamina_group != nullptr)
        if (::chown(path.c_str(), static_cast<uid_t>(-1), lamina_group->gr_gid) != 0)
            log_debug("control", "cannot give " + path + " to group lamina: " + std::strerror(errno));
    description_ = path;
}

void ControlServer::start() {
    if (options_.activated_fd >= 0) {
        acceptor_.assign(asio::local::stream_protocol(), options_.activated_fd);
        description_ = "socket from systemd (fd " + std::to_string(options_.activated_fd) + ")";
    } else {
        bind_path();
    }
    log_info("control", "listening on " + description_);
    accept_next();
}

void ControlServer::accept_next() {
    acceptor_.async_accept([this](std::error_code ec, asio::local::stream_protocol::socket socket) {
        if (ec == asio::error::operation_aborted || !acceptor_.is_open()) return;
        if (!ec) {
            PeerCredentials peer = peer_of(socket.native_handle());
            auto session = std::make_shared<Session>(std::move(socket), dispatcher_, options_.limits, peer,
                                                     [this](Session& closed) {
                                                         // Erase later: the session may be mid-callback.
                                                         auto self = closed.shared_from_this();
                                                         asio::post(io_, [this, self] { sessions_.erase(self); });
                                                     });
            sessions_.insert(session);
            session->start();
        } else {
            log_warning("control", "accept failed: " + ec.message());
        }
        accept_next();
    });
}

void ControlServer::notify(const std::string& topic, rpc::json params) {
    params["seq"] = ++seq_;
    params["timestamp"] = unix_time_now();
    std::string line;
    for (const auto& session : sessions_) {
        if (!session->is_open() || !session->subscribed(topic)) continue;
        if (line.empty())
            line = rpc::json{{"jsonrpc", "2.0"}, {"method", "notify." + topic}, {"params", params}}.dump(
                -1, ' ', false, rpc::json::error_handler_t::replace);
        session->send_line(line);
    }
}

void ControlServer::stop() {
    std::error_code ignored;
    if (acceptor_.is_open()) acceptor_.close(ignored);
    for (const auto& session : std::set(sessions_)) session->close("server stopping");
    sessions_.clear();
    if (owns_path_) {
        ::unlink(options_.socket_path.c_str());
        owns_path_ = false;
    }
}

}  // namespace lamina::control
