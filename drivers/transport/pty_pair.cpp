// Creating a raw pty pair (see pty_pair.hpp).
#include "drivers/transport/pty_pair.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <termios.h>

#include <cerrno>
#include <cstring>

#include "drivers/transport/serial_port.hpp"

namespace lamina {

int make_raw(int fd) {
    termios settings{};
    if (::tcgetattr(fd, &settings) != 0) return errno;
    ::cfmakeraw(&settings);
    settings.c_cflag |= CLOCAL | CREAD;
    settings.c_cc[VMIN] = 1;
    settings.c_cc[VTIME] = 0;
    if (::tcsetattr(fd, TCSANOW, &settings) != 0) return errno;
    return 0;
}

namespace {
[[noreturn]] void fail(const char* step) {
    throw TransportError(std::string("cannot create a pty: ") + step + ": " + std::strerror(errno));
}
}  // namespace

PtyPair open_pty_pair() {
    PtyPair pair;
    pair.master = UniqueFd(::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK));
    if (!pair.master.valid()) fail("posix_openpt");
    if (::grantpt(pair.master.get()) != 0) fail("grantpt");
    if (::unlockpt(pair.master.get()) != 0) fail("unlockpt");
    char name[128] = {};
    if (::ptsname_r(pair.master.get(), name, sizeof name) != 0) fail("ptsname_r");
    pair.slave_path = name;
    pair.slave = UniqueFd(::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK));
    if (!pair.slave.valid()) fail("open slave");
    if (int e = make_raw(pair.slave.get()); e != 0) {
        errno = e;
        fail("raw mode (slave)");
    }
    // Termios ioctls on a Linux master act on the slave; the master's own
    // side is raw from birth. Set it anyway where the platform allows.
    make_raw(pair.master.get());
    return pair;
}

}  // namespace lamina
