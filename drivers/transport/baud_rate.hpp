// Setting any baud rate (250000 included) on a tty through termios2 and
// BOTHER. Kept apart because <asm/termbits.h> clashes with <termios.h>.
#pragma once

namespace lamina {

// Sets input and output speed of `fd` to `baud`. Returns 0 or the errno of
// the failing ioctl (TCGETS2/TCSETS2).
int set_baud_rate(int fd, unsigned baud);
// The output speed currently configured on `fd`, or 0 if it cannot be read.
unsigned read_baud_rate(int fd);

}  // namespace lamina
