// The connection state machine (STYLE.md 11): closed → opening → handshake →
// ready, and faulted when the device vanished, the handshake failed or the
// printer halted. Every allowed transition is in the one table in
// connection_state.cpp; anything else is refused. Pure.
#pragma once

#include <optional>

namespace lamina::link {

enum class ConnectionState { closed, opening, handshake, ready, faulted };

enum class ConnectionEvent {
    open_requested,     // connect() called
    transport_open,     // the port is open, bytes flow
    handshake_done,     // M110/M115 (and M155) answered
    printer_reset,      // `start` seen: the firmware rebooted, handshake again
    fault,              // open failed, device vanished, handshake failed, fatal reply
    close_requested,    // disconnect()
};

// The state after `event` in `state`, or nullopt if that event is not allowed there.
std::optional<ConnectionState> next_state(ConnectionState state, ConnectionEvent event);

const char* to_string(ConnectionState state);
const char* to_string(ConnectionEvent event);

}  // namespace lamina::link
