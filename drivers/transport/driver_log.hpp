// The drivers' one diagnostic channel: notes that are not errors (a DTR ioctl
// a pty does not support, "no USB bus: listing serial ports"). The daemon
// points the sink at its logger; by default lines go to stderr. Thread-safe.
#pragma once

#include <functional>
#include <string>

namespace lamina {

using DriverLogSink = std::function<void(const std::string& line)>;

// Replaces the sink (nullptr restores stderr); returns the previous one.
DriverLogSink set_driver_log_sink(DriverLogSink sink);
void driver_log(const std::string& line);

}  // namespace lamina
