// The connection state machine's transition table (see connection_state.hpp).
#include "drivers/link/connection_state.hpp"

namespace lamina::link {

namespace {

struct Transition {
    ConnectionState from;
    ConnectionEvent event;
    ConnectionState to;
};

using S = ConnectionState;
using E = ConnectionEvent;

constexpr Transition kTransitions[] = {
    {S::closed, E::open_requested, S::opening},
    {S::faulted, E::open_requested, S::opening},
    {S::opening, E::transport_open, S::handshake},
    {S::opening, E::fault, S::faulted},
    {S::handshake, E::handshake_done, S::ready},
    {S::handshake, E::printer_reset, S::handshake},
    {S::handshake, E::fault, S::faulted},
    {S::ready, E::printer_reset, S::handshake},
    {S::ready, E::fault, S::faulted},
    {S::opening, E::close_requested, S::closed},
    {S::handshake, E::close_requested, S::closed},
    {S::ready, E::close_requested, S::closed},
    {S::faulted, E::close_requested, S::closed},
    {S::closed, E::close_requested, S::closed},
    {S::faulted, E::fault, S::faulted},
};

}  // namespace

std::optional<ConnectionState> next_state(ConnectionState state, ConnectionEvent event) {
    for (const Transition& t : kTransitions) {
        if (t.from == state && t.event == event) return t.to;
    }
    return std::nullopt;
}

const char* to_string(ConnectionState state) {
    switch (state) {
        case S::closed: return "closed";
        case S::opening: return "opening";
        case S::handshake: return "handshake";
        case S::ready: return "ready";
        case S::faulted: return "faulted";
    }
    return "?";
}

const char* to_string(ConnectionEvent event) {
    switch (event) {
        case E::open_requested: return "open_requested";
        case E::transport_open: return "transport_open";
        case E::handshake_done: return "handshake_done";
        case E::printer_reset: return "printer_reset";
        case E::fault: return "fault";
        case E::close_requested: return "close_requested";
    }
    return "?";
}

}  // namespace lamina::link
