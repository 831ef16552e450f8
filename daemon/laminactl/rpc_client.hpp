// laminactl's side of the control socket: connect, call a method and wait
// for its reply (notifications that arrive meanwhile are kept for watch),
// and read notifications with a timeout. Errors are ClientError with one
// clear line: no daemon listening, the connection dropped, or the daemon's
// own error message and code. Single-threaded, blocking.
#pragma once

#include <chrono>
#include <deque>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace lamina::ctl {

class ClientError : public std::runtime_error {
public:
    explicit ClientError(const std::string& message, int code = 0) : std::runtime_error(message), code_(code) {}
    int code() const { return code_; }  // the JSON-RPC error code, 0 for a connection problem

private:
    int code_;
};

class RpcClient {
public:
    explicit RpcClient(const std::string& socket_path);
    ~RpcClient();
    RpcClient(const RpcClient&) = delete;
    RpcClient& operator=(const RpcClient&) = delete;

    // The result, or ClientError with the daemon's message.
    nlohmann::json call(const std::string& method, nlohmann::json params = nlohmann::json::object());
    // The next notification, or nullopt after `timeout`.
    std::optional<nlohmann::json> next_notification(std::chrono::milliseconds timeout);

private:
    std::optional<nlohmann::json> read_message(std::chrono::milliseconds timeout);
    int fd_ = -1;
    long long next_id_ = 1;
    std::string buffer_;
    std::string path_;
    std::deque<nlohmann::json> notifications_;
};

}  // namespace lamina::ctl
