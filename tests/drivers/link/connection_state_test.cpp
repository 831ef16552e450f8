// The connection state machine (drivers/link/connection_state.hpp).
#include "drivers/link/connection_state.hpp"

#include <gtest/gtest.h>

namespace lamina::link {
namespace {

using S = ConnectionState;
using E = ConnectionEvent;

TEST(ConnectionState, OpensThroughHandshakeToReady) {
    S state = S::closed;
    for (E event : {E::open_requested, E::transport_open, E::handshake_done}) {
        const auto next = next_state(state, event);
        ASSERT_TRUE(next) << to_string(state) << " + " << to_string(event);
        state = *next;
    }
    EXPECT_EQ(state, S::ready);
}

TEST(ConnectionState, AResetGoesBackToHandshake) {
    EXPECT_EQ(next_state(S::ready, E::printer_reset), S::handshake);
    EXPECT_EQ(next_state(S::handshake, E::printer_reset), S::handshake);
}

TEST(ConnectionState, FaultsFromEveryLiveStateAndReopens) {
    for (S s : {S::opening, S::handshake, S::ready}) EXPECT_EQ(next_state(s, E::fault), S::faulted);
    EXPECT_EQ(next_state(S::faulted, E::open_requested), S::opening);
    EXPECT_EQ(next_state(S::faulted, E::close_requested), S::closed);
}

TEST(ConnectionState, RefusesTransitionsThatSkipAStep) {
    EXPECT_FALSE(next_state(S::closed, E::handshake_done));
    EXPECT_FALSE(next_state(S::closed, E::transport_open));
    EXPECT_FALSE(next_state(S::opening, E::handshake_done));
    EXPECT_FALSE(next_state(S::ready, E::open_requested));
    EXPECT_FALSE(next_state(S::faulted, E::handshake_done));
}

}  // namespace
}  // namespace lamina::link
