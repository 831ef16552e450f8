// The stream state machine's transition table (see stream_state.hpp).
#include "drivers/link/stream_state.hpp"

namespace lamina::link {

namespace {

struct Transition {
    StreamState from;
    StreamEvent event;
    StreamState to;
};

using S = StreamState;
using E = StreamEvent;

constexpr Transition kTransitions[] = {
    {S::idle, E::start, S::streaming},
    {S::streaming, E::pause, S::paused},
    {S::paused, E::resume, S::streaming},
    {S::streaming, E::source_exhausted, S::draining},
    {S::draining, E::all_acknowledged, S::idle},
    {S::draining, E::pause, S::paused},
    {S::streaming, E::fail, S::failed},
    {S::paused, E::fail, S::failed},
    {S::draining, E::fail, S::failed},
    {S::failed, E::clear, S::idle},
    {S::idle, E::clear, S::idle},
};

}  // namespace

std::optional<StreamState> next_state(StreamState state, StreamEvent event) {
    for (const Transition& t : kTransitions) {
        if (t.from == state && t.event == event) return t.to;
    }
    return std::nullopt;
}

const char* to_string(StreamState state) {
    switch (state) {
        case S::idle: return "idle";
        case S::streaming: return "streaming";
        case S::paused: return "paused";
        case S::draining: return "draining";
        case S::failed: return "failed";
    }
    return "?";
}

const char* to_string(StreamEvent event) {
    switch (event) {
        case E::start: return "start";
        case E::pause: return "pause";
        case E::resume: return "resume";
        case E::source_exhausted: return "source_exhausted";
        case E::all_acknowledged: return "all_acknowledged";
        case E::fail: return "fail";
        case E::clear: return "clear";
    }
    return "?";
}

}  // namespace lamina::link
