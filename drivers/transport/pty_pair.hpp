// A pseudo-terminal pair for the mock printer and for tests: the master end
// (the "printer" side, served by the mock) and the slave path the host opens
// as if it were /dev/ttyACM0. Both ends are put in raw mode, so no byte is
// translated or swallowed by the line discipline.
#pragma once

#include <string>

#include "drivers/transport/unique_fd.hpp"

namespace lamina {

struct PtyPair {
    UniqueFd master;         // non-blocking, O_NOCTTY
    UniqueFd slave;          // open, raw; close it to let the host be the only user
    std::string slave_path;  // e.g. "/dev/pts/7"
};

// posix_openpt/grantpt/unlockpt; throws TransportError with the failing step.
PtyPair open_pty_pair();

// Puts a tty fd in raw 8N1 mode (cfmakeraw, CLOCAL|CREAD, VMIN=1, VTIME=0).
// Returns 0 or errno.
int make_raw(int fd);

}  // namespace lamina
