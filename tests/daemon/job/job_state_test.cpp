// JobStateMachine: the lifecycle of CONTROL_API.md / issue 6, table-tested:
// every (state, event) pair is either the one allowed transition or refused.
#include "daemon/job/job_state.hpp"

#include <gtest/gtest.h>

#include <map>
#include <utility>

namespace lamina {
namespace {

using S = JobState;
using E = JobEvent;

const std::vector<S> all_states{S::idle, S::slicing, S::printing, S::paused,
                                S::cancelling, S::done, S::failed, S::cancelled};
const std::vector<E> all_events{E::start, E::first_line_sent, E::pause, E::resume,
                                E::cancel, E::cancel_finished, E::finished, E::fail};

TEST(JobState, EveryAllowedTransitionAndNothingElse) {
    const std::map<std::pair<S, E>, S> allowed{
        {{S::idle, E::start}, S::slicing},       {{S::done, E::start}, S::slicing},
        {{S::failed, E::start}, S::slicing},     {{S::cancelled, E::start}, S::slicing},
        {{S::slicing, E::first_line_sent}, S::printing},
        {{S::printing, E::pause}, S::paused},    {{S::paused, E::resume}, S::printing},
        {{S::printing, E::finished}, S::done},
        {{S::slicing, E::cancel}, S::cancelling}, {{S::printing, E::cancel}, S::cancelling},
        {{S::paused, E::cancel}, S::cancelling}, {{S::cancelling, E::cancel_finished}, S::cancelled},
        {{S::slicing, E::fail}, S::failed},      {{S::printing, E::fail}, S::failed},
        {{S::paused, E::fail}, S::failed},       {{S::cancelling, E::fail}, S::failed},
    };
    for (S s : all_states) {
        for (E e : all_events) {
            auto it = allowed.find({s, e});
            auto next = next_state(s, e);
            if (it == allowed.end()) {
                EXPECT_FALSE(next.has_value()) << to_string(s) << " + " << to_string(e);
            } else {
                ASSERT_TRUE(next.has_value()) << to_string(s) << " + " << to_string(e);
                EXPECT_EQ(*next, it->second) << to_string(s) << " + " << to_string(e);
            }
        }
    }
}

TEST(JobState, AFullPrintWithAPauseEndsDone) {
    JobStateMachine m;
    for (E e : {E::start, E::first_line_sent, E::pause, E::resume, E::finished}) ASSERT_TRUE(m.apply(e));
    EXPECT_EQ(m.state(), S::done);
    EXPECT_TRUE(is_finished(m.state()));
}

TEST(JobState, RefusedEventLeavesTheStateAlone) {
    JobStateMachine m;
    EXPECT_FALSE(m.apply(E::pause));
    EXPECT_EQ(m.state(), S::idle);
    EXPECT_EQ(refusal_message(S::idle, E::pause), "cannot pause: not printing");
    EXPECT_EQ(refusal_message(S::printing, E::resume), "cannot resume: not paused");
}

TEST(JobState, NamesRoundTrip) {
    for (S s : all_states) EXPECT_EQ(parse_job_state(to_string(s)), s);
    EXPECT_FALSE(parse_job_state("running").has_value());
}

TEST(JobState, RunningAndFinishedArePartitionsOfTheActiveStates) {
    for (S s : all_states) EXPECT_FALSE(is_running(s) && is_finished(s)) << to_string(s);
    EXPECT_TRUE(is_running(S::paused));
    EXPECT_TRUE(is_running(S::cancelling));
    EXPECT_FALSE(is_running(S::idle));
    EXPECT_FALSE(is_finished(S::idle));
}

}  // namespace
}  // namespace lamina
