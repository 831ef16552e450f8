// See job_state.hpp: the transition table.
#include "daemon/job/job_state.hpp"

#include <array>

namespace lamina {

namespace {
struct Transition {
    JobState from;
    JobEvent event;
    JobState to;
};

using S = JobState;
using E = JobEvent;
constexpr std::array transitions{
    Transition{S::idle, E::start, S::slicing},
    Transition{S::done, E::start, S::slicing},
    Transition{S::failed, E::start, S::slicing},
    Transition{S::cancelled, E::start, S::slicing},
    Transition{S::slicing, E::first_line_sent, S::printing},
    Transition{S::printing, E::pause, S::paused},
    Transition{S::paused, E::resume, S::printing},
    Transition{S::printing, E::finished, S::done},
    Transition{S::slicing, E::cancel, S::cancelling},
    Transition{S::printing, E::cancel, S::cancelling},
    Transition{S::paused, E::cancel, S::cancelling},
    Transition{S::cancelling, E::cancel_finished, S::cancelled},
    Transition{S::slicing, E::fail, S::failed},
    Transition{S::printing, E::fail, S::failed},
    Transition{S::paused, E::fail, S::failed},
    Transition{S::cancelling, E::fail, S::failed},
};
}  // namespace

const char* to_string(JobState state) {
    switch (state) {
        case S::idle: return "idle";
        case S::slicing: return "slicing";
        case S::printing: return "printing";
        case S::paused: return "paused";
        case S::cancelling: return "cancelling";
        case S::done: return "done";
        case S::failed: return "failed";
        case S::cancelled: return "cancelled";
    }
    return "idle";
}

const char* to_string(JobEvent event) {
    switch (event) {
        case E::start: return "start";
        case E::first_line_sent: return "first_line_sent";
        case E::pause: return "pause";
        case E::resume: return "resume";
        case E::cancel: return "cancel";
        case E::cancel_finished: return "cancel_finished";
        case E::finished: return "finished";
        case E::fail: return "fail";
    }
    return "start";
}

std::optional<JobState> parse_job_state(const std::string& name) {
    for (JobState s : {S::idle, S::slicing, S::printing, S::paused, S::cancelling, S::done, S::failed,
                       S::cancelled})
        if (name == to_string(s)) return s;
    return std::nullopt;
}

std::optional<JobState> next_state(JobState state, JobEvent event) {
    for (const Transition& t : transitions)
        if (t.from == state && t.event == event) return t.to;
    return std::nullopt;
}

bool is_finished(JobState state) { return state == S::done || state == S::failed || state == S::cancelled; }

bool is_running(JobState state) {
    return state == S::slicing || state == S::printing || state == S::paused || state == S::cancelling;
}

std::string refusal_message(JobState state, JobEvent event) {
    switch (event) {
        case E::start: return std::string("cannot start a job: a job is ") + to_string(state);
        case E::pause: return "cannot pause: not printing";
        case E::resume: return "cannot resume: not paused";
        case E::cancel: return "cannot cancel: no job is running";
        default: return std::string("cannot ") + to_string(event) + " while " + to_string(state);
    }
}

bool JobStateMachine::apply(JobEvent event) {
    auto next = next_state(state_, event);
    if (!next) return false;
    state_ = *next;
    return true;
}

}  // namespace lamina
