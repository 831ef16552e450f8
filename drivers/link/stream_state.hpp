// The stream (job) state machine (STYLE.md 11): idle → streaming → draining
// (the source is exhausted, the last lines await their `ok`) → idle; paused
// in between; failed on any fatal condition (reset, resend loop, unresponsive
// printer, device gone, fatal reply). Every allowed transition is in the one
// table in stream_state.cpp. Pure.
#pragma once

#include <optional>

namespace lamina::link {

enum class StreamState { idle, streaming, paused, draining, failed };

enum class StreamEvent {
    start,            // a stream (job or script) begins
    pause,            // stop feeding new lines; lines in flight complete
    resume,
    source_exhausted, // every line is sent; waiting for the last acknowledgements
    all_acknowledged, // the last line was acknowledged
    fail,             // the stream cannot continue (reason reported separately)
    clear,            // the failure was seen; ready for a new stream
};

std::optional<StreamState> next_state(StreamState state, StreamEvent event);

const char* to_string(StreamState state);
const char* to_string(StreamEvent event);

}  // namespace lamina::link
