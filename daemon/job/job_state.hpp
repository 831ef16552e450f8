// The job's lifecycle as one small state machine, every transition in one
// table (job_state.cpp):
//
//   idle ─start→ slicing ─first_line_sent→ printing ─finished→ done
//                   │                       │   ↑
//                   │                     pause resume
//                   │                       ↓   │
//                   │                       paused
//   slicing / printing / paused ─cancel→ cancelling ─cancel_finished→ cancelled
//   slicing / printing / paused / cancelling ─fail→ failed
//   done / failed / cancelled ─start→ slicing   (a new job)
//
// Pure value code; the job manager on the event loop owns the one instance.
#pragma once

#include <optional>
#include <string>

namespace lamina {

enum class JobState { idle, slicing, printing, paused, cancelling, done, failed, cancelled };
enum class JobEvent { start, first_line_sent, pause, resume, cancel, cancel_finished, finished, fail };

const char* to_string(JobState state);
const char* to_string(JobEvent event);
std::optional<JobState> parse_job_state(const std::string& name);

// The state after `event`, or nullopt when the event is not allowed in `state`.
std::optional<JobState> next_state(JobState state, JobEvent event);

// A job in one of these states has ended and keeps only its record.
bool is_finished(JobState state);
// slicing, printing, paused, cancelling: a worker or the printer is busy with it.
bool is_running(JobState state);

// Why `event` is refused in `state`, for the −32001 reply: "cannot pause: not printing".
std::string refusal_message(JobState state, JobEvent event);

class JobStateMachine {
public:
    JobState state() const { return state_; }
    // Applies the event; false (state unchanged) when it is not allowed.
    bool apply(JobEvent event);

private:
    JobState state_ = JobState::idle;
};

}  // namespace lamina
