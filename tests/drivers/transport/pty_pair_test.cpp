// pty pairs (raw both ways) and termios2 baud rates.
#include "drivers/transport/pty_pair.hpp"

#include <fcntl.h>
#include <poll.h>

#include <termios.h>
#include <unistd.h>
#include <cerrno>

#include <gtest/gtest.h>

#include "drivers/transport/baud_rate.hpp"

namespace lamina {
namespace {

std::string read_some(int fd) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 1000) <= 0) return {};
    char buffer[256];
    ssize_t n = ::read(fd, buffer, sizeof buffer);
    return n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : std::string{};
}

TEST(PtyPair, CarriesBytesBothWaysUntranslated) {
    PtyPair pair = open_pty_pair();
    ASSERT_EQ(pair.slave_path.rfind("/dev/pts/", 0), 0u);
    // CR, LF, ^C and ^D would be translated or eaten by a cooked terminal.
    const std::string bytes = "ok\r\n\x03\x04\x7f";
    ASSERT_EQ(::write(pair.master.get(), bytes.data(), bytes.size()),
              static_cast<ssize_t>(bytes.size()));
    EXPECT_EQ(read_some(pair.slave.get()), bytes);
    ASSERT_EQ(::write(pair.slave.get(), bytes.data(), bytes.size()),
              static_cast<ssize_t>(bytes.size()));
    EXPECT_EQ(read_some(pair.master.get()), bytes);
}

TEST(PtyPair, SlaveIsRaw) {
    PtyPair pair = open_pty_pair();
    termios settings{};
    ASSERT_EQ(::tcgetattr(pair.slave.get(), &settings), 0);
    EXPECT_EQ(settings.c_lflag & (ICANON | ECHO | ISIG), 0u);
    EXPECT_EQ(settings.c_oflag & OPOST, 0u);
    EXPECT_EQ(settings.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
}

TEST(BaudRate, AcceptsNonStandardRatesSuchAs250000) {
    PtyPair pair = open_pty_pair();
    ASSERT_EQ(set_baud_rate(pair.slave.get(), 250000), 0);
    EXPECT_EQ(read_baud_rate(pair.slave.get()), 250000u);
    ASSERT_EQ(set_baud_rate(pair.slave.get(), 115200), 0);
    EXPECT_EQ(read_baud_rate(pair.slave.get()), 115200u);
}

TEST(BaudRate, ReportsTheErrorOfANonTerminal) {
    UniqueFd not_a_tty(::open("/dev/null", O_RDWR));
    EXPECT_EQ(set_baud_rate(not_a_tty.get(), 115200), ENOTTY);
}

}  // namespace
}  // namespace lamina
