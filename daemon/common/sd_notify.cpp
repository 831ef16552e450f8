// See sd_notify.hpp. The notify protocol: a unix datagram socket whose path is
// $NOTIFY_SOCKET ('@' at the start means the abstract namespace).
#include "daemon/common/sd_notify.hpp"

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <string>

namespace lamina {

namespace {
std::optional<long long> environment_integer(const char* name) {
    const char* text = std::getenv(name);
    if (text == nullptr || *text == '\0') return std::nullopt;
    char* end = nullptr;
    long long value = std::strtoll(text, &end, 10);
    if (*end != '\0') return std::nullopt;
    return value;
}
}  // namespace

bool sd_notify_state(std::string_view state) {
    const char* path = std::getenv("NOTIFY_SOCKET");
    if (path == nullptr || (path[0] != '/' && path[0] != '@')) return false;
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::size_t length = std::strlen(path);
    if (length >= sizeof address.sun_path) return false;
    std::memcpy(address.sun_path, path, length);
    if (path[0] == '@') address.sun_path[0] = '\0';
    int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return false;
    auto address_length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + length);
    ssize_t sent = ::sendto(fd, state.data(), state.size(), MSG_NOSIGNAL,
                            reinterpret_cast<const sockaddr*>(&address), address_length);
    ::close(fd);
    return sent == static_cast<ssize_t>(state.size());
}

std::optional<std::chrono::microseconds> watchdog_ping_interval() {
    auto usec = environment_integer("WATCHDOG_USEC");
    if (!usec || *usec <= 0) return std::nullopt;
    auto pid = environment_integer("WATCHDOG_PID");
    if (pid && *pid != static_cast<long long>(::getpid())) return std::nullopt;
    return std::chrono::microseconds(*usec / 2);
}

std::vector<int> activated_socket_fds() {
    std::vector<int> fds;
    auto pid = environment_integer("LISTEN_PID");
    auto count = environment_integer("LISTEN_FDS");
    if (pid && count && *pid == static_cast<long long>(::getpid())) {
        constexpr int first_fd = 3;  // SD_LISTEN_FDS_START
        for (long long i = 0; i < *count; ++i) {
            int fd = first_fd + static_cast<int>(i);
            ::fcntl(fd, F_SETFD, FD_CLOEXEC);
            fds.push_back(fd);
        }
    }
    ::unsetenv("LISTEN_PID");
    ::unsetenv("LISTEN_FDS");
    ::unsetenv("LISTEN_FDNAMES");
    return fds;
}

}  // namespace lamina
