// The systemd service-manager protocol, spoken directly (no libsystemd needed):
// readiness and status ("READY=1", "STATUS=printing layer 12/80") sent as one
// datagram to $NOTIFY_SOCKET, the watchdog interval from $WATCHDOG_USEC, and
// the sockets handed over by socket activation ($LISTEN_FDS from fd 3).
// Everything is a no-op when not started by systemd. Called from the event
// loop thread.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lamina {

// Sends `state` (newline-separated assignments) to the service manager.
// Returns false when there is no manager to tell or the send failed.
bool sd_notify_state(std::string_view state);

// How often to send "WATCHDOG=1": half of $WATCHDOG_USEC, when the watchdog is
// enabled for this process ($WATCHDOG_PID absent or ours); nullopt otherwise.
std::optional<std::chrono::microseconds> watchdog_ping_interval();

// File descriptors passed by socket activation (3, 4, …), when $LISTEN_PID is
// this process. Clears the variables so children do not inherit them.
std::vector<int> activated_socket_fds();

}  // namespace lamina
