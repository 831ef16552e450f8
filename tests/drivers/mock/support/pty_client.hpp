// A tiny blocking host for the mock printer's tests: opens the pty like a
// serial port, frames lines itself (N<n> <text>*<cs>) and reads reply lines
// with a timeout. Deliberately independent of drivers/link, so the mock
// stays an independent oracle for the link.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace lamina::test {

// "N<n> <text>*<cs>\n", cs the XOR of every byte before '*'.
std::string frame_line(long long n, const std::string& text);

class PtyClient {
  public:
    explicit PtyClient(const std::string& path);  // throws std::runtime_error
    ~PtyClient();
    PtyClient(const PtyClient&) = delete;
    PtyClient& operator=(const PtyClient&) = delete;

    void send_raw(const std::string& bytes);
    void send_line(long long n, const std::string& text) { send_raw(frame_line(n, text)); }
    // The next reply line (without CR/LF), or nullopt on timeout.
    std::optional<std::string> read_line(
        std::chrono::milliseconds timeout = std::chrono::milliseconds(2000));
    // Reads lines until one starts with `prefix`; returns every line read
    // (the match last), or what came before a timeout.
    std::vector<std::string> read_until(
        const std::string& prefix,
        std::chrono::milliseconds timeout = std::chrono::milliseconds(2000));
    // Waits for the banner the mock sends when the port is opened.
    bool wait_for_start(std::chrono::milliseconds timeout = std::chrono::milliseconds(2000));
    // True once a read reported end of file or an error (the device vanished).
    bool closed() const { return closed_; }
    void close();

  private:
    int fd_ = -1;
    std::string pending_;
    bool closed_ = false;
};

}  // namespace lamina::test
