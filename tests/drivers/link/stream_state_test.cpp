// The stream state machine (drivers/link/stream_state.hpp).
#include "drivers/link/stream_state.hpp"

#include <gtest/gtest.h>

namespace lamina::link {
namespace {

using S = StreamState;
using E = StreamEvent;

TEST(StreamState, StreamsDrainsAndReturnsToIdle) {
    EXPECT_EQ(next_state(S::idle, E::start), S::streaming);
    EXPECT_EQ(next_state(S::streaming, E::source_exhausted), S::draining);
    EXPECT_EQ(next_state(S::draining, E::all_acknowledged), S::idle);
}

TEST(StreamState, PausesAndResumes) {
    EXPECT_EQ(next_state(S::streaming, E::pause), S::paused);
    EXPECT_EQ(next_state(S::draining, E::pause), S::paused);
    EXPECT_EQ(next_state(S::paused, E::resume), S::streaming);
}

TEST(StreamState, FailsFromEveryActiveStateAndIsClearedExplicitly) {
    for (S s : {S::streaming, S::paused, S::draining}) EXPECT_EQ(next_state(s, E::fail), S::failed);
    EXPECT_FALSE(next_state(S::failed, E::start));
    EXPECT_EQ(next_state(S::failed, E::clear), S::idle);
}

TEST(StreamState, RefusesNonsense) {
    EXPECT_FALSE(next_state(S::idle, E::pause));
    EXPECT_FALSE(next_state(S::idle, E::all_acknowledged));
    EXPECT_FALSE(next_state(S::streaming, E::start));
    EXPECT_FALSE(next_state(S::paused, E::source_exhausted));
}

}  // namespace
}  // namespace lamina::link
