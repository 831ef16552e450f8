// The tests' blocking pty host (see pty_client.hpp).
#include "tests/drivers/mock/support/pty_client.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace lamina::test {

std::string frame_line(long long n, const std::string& text) {
    std::string body = "N";
    body += std::to_string(n);
    body += ' ';
    body += text;
    unsigned char cs = 0;
    for (char c : body) cs = static_cast<unsigned char>(cs ^ static_cast<unsigned char>(c));
    body += '*';
    body += std::to_string(cs);
    body += '\n';
    return body;
}

PtyClient::PtyClient(const std::string& path) {
    fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd_ < 0)
        throw std::runtime_error("PtyClient: cannot open " + path + ": " + std::strerror(errno));
    termios settings{};
    ::tcgetattr(fd_, &settings);
    ::cfmakeraw(&settings);
    ::tcsetattr(fd_, TCSANOW, &settings);
    ::tcflush(fd_, TCIFLUSH);
}

PtyClient::~PtyClient() {
    close();
}

void PtyClient::close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
}

void PtyClient::send_raw(const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size() && fd_ >= 0) {
        ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
        if (n > 0) {
            done += static_cast<std::size_t>(n);
        } else if (n < 0 && errno == EAGAIN) {
            pollfd p{fd_, POLLOUT, 0};
            ::poll(&p, 1, 100);
        } else {
            closed_ = true;
            return;
        }
    }
}

std::optional<std::string> PtyClient::read_line(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
        if (std::size_t eol = pending_.find('\n'); eol != std::string::npos) {
            std::string line = pending_.substr(0, eol);
            pending_.erase(0, eol + 1);
            if (!line.empty() && line.back() == '\r') line.pop_back();
            return line;
        }
        if (closed_ || fd_ < 0) return std::nullopt;
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) return std::nullopt;
        pollfd p{fd_, POLLIN, 0};
        if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
        char buffer[4096];
        ssize_t n = ::read(fd_, buffer, sizeof buffer);
        if (n > 0) {
            pending_.append(buffer, static_cast<std::size_t>(n));
        } else if (n == 0 || errno != EAGAIN) {
            closed_ = true;
        }
    }
}

std::vector<std::string> PtyClient::read_until(const std::string& prefix,
                                               std::chrono::milliseconds timeout) {
    std::vector<std::string> lines;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) return lines;
        auto line = read_line(left);
        if (!line) return lines;
        lines.push_back(*line);
        if (line->rfind(prefix, 0) == 0) return lines;
    }
}

bool PtyClient::wait_for_start(std::chrono::milliseconds timeout) {
    auto lines = read_until("start", timeout);
    if (lines.empty() || lines.back() != "start") return false;
    // The rest of the banner follows at once; leave the reader past it.
    while (auto line = read_line(std::chrono::milliseconds(100))) {
        if (line->rfind("echo:", 0) != 0) {
            std::string rest = *line;
            rest += '\n';
            rest += pending_;
            pending_ = std::move(rest);
            break;
        }
        if (line->find("PlannerBufferBytes") != std::string::npos) break;
    }
    return true;
}

}  // namespace lamina::test
