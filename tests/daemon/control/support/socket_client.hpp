// A blocking test client for the control socket: connect to a path, write
// raw bytes, read one reply line with a deadline.
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace lamina::testing {

class SocketClient {
public:
    explicit SocketClient(const std::string& path);
    ~SocketClient();
    SocketClient(const SocketClient&) = delete;
    SocketClient& operator=(const SocketClient&) = delete;

    bool connected() const { return fd_ >= 0; }
    bool send_raw(const std::string& bytes);
    // One line without its newline, or nullopt on timeout / closed connection.
    std::optional<std::string> read_line(std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));
    // Sends {"jsonrpc":"2.0","id":id,"method":…,"params":…} and returns the parsed reply.
    nlohmann::json call(const std::string& method, nlohmann::json params = nlohmann::json::object(), int id = 1);
    // True when the server closed the connection (read returns 0 / error).
    bool closed_by_peer(std::chrono::milliseconds timeout);

private:
    int fd_ = -1;
    std::string buffer_;
};

}  // namespace lamina::testing
