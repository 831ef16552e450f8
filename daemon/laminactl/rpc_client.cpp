// See rpc_client.hpp.
#include "daemon/laminactl/rpc_client.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace lamina::ctl {

using nlohmann::json;

RpcClient::RpcClient(const std::string& socket_path) : path_(socket_path) {
    sockaddr_un address{};
    if (socket_path.size() >= sizeof address.sun_path) throw ClientError("socket path too long: " + socket_path);
    fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw ClientError(std::string("cannot make a socket: ") + std::strerror(errno));
    address.sun_family = AF_UNIX;
    std::memcpy(address.sun_path, socket_path.c_str(), socket_path.size());
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
        int error = errno;
        ::close(fd_);
        fd_ = -1;
        if (error == ENOENT || error == ECONNREFUSED)
            throw ClientError("no daemon is listening on " + socket_path +
                              " (is laminad running? start it, or give --socket PATH)");
        if (error == EACCES)
            throw ClientError("permission denied on " + socket_path + " (add your user to the 'lamina' group)");
        throw ClientError("cannot connect to " + socket_path + ": " + std::strerror(error));
    }
}

RpcClient::~RpcClient() {
    if (fd_ >= 0) ::close(fd_);
}

std::optional<json> RpcClient::read_message(std::chrono::milliseconds timeout) {
    auto end = std::chrono::steady_clock::now() + timeout;
    while (true) {
        auto newline = buffer_.find('\n');
        if (newline != std::string::npos) {
            std::string line = buffer_.substr(0, newline);
            buffer_.erase(0, newline + 1);
            json message = json::parse(line, nullptr, false);
            if (message.is_discarded()) throw ClientError("the daemon sent something that is not JSON");
            return message;
        }
        auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
        if (left.count() < 0) return std::nullopt;
        pollfd p{fd_, POLLIN, 0};
        int ready = ::poll(&p, 1, static_cast<int>(left.count()));
        if (ready < 0 && errno == EINTR) continue;
        if (ready <= 0) return std::nullopt;
        char chunk[65536];
        ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
        if (n <= 0) throw ClientError("the daemon closed the connection");
        buffer_.append(chunk, static_cast<std::size_t>(n));
    }
}

json RpcClient::call(const std::string& method, json params) {
    long long id = next_id_++;
    std::string request = json{{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", std::move(params)}}.dump() + "\n";
    std::size_t sent = 0;
    while (sent < request.size()) {
        ssize_t n = ::send(fd_, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
        if (n <= 0) throw ClientError("the daemon closed the connection");
        sent += static_cast<std::size_t>(n);
    }
    while (true) {
        auto message = read_message(std::chrono::hours(24));
        if (!message) continue;
        if (message->contains("method")) {
            notifications_.push_back(std::move(*message));
            continue;
        }
        if (message->value("id", json()) != id) continue;
        if (message->contains("error")) {
            const json& error = message->at("error");
            throw ClientError(error.value("message", "error"), error.value("code", -1));
        }
        return message->value("result", json());
    }
}

std::optional<json> RpcClient::next_notification(std::chrono::milliseconds timeout) {
    if (!notifications_.empty()) {
        json n = std::move(notifications_.front());
        notifications_.pop_front();
        return n;
    }
    auto end = std::chrono::steady_clock::now() + timeout;
    while (true) {
        auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
        auto message = read_message(std::max(left, std::chrono::milliseconds(0)));
        if (!message) return std::nullopt;
        if (message->contains("method")) return message;
    }
}

}  // namespace lamina::ctl
