// LookaheadQueue: the bound between the slicing worker and the event loop.
#include "daemon/job/lookahead_queue.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace lamina {
namespace {

using namespace std::chrono_literals;

LayerGcode layer(int i) { return LayerGcode{i, 0.2 * i, {"G1 X" + std::to_string(i)}}; }

TEST(LookaheadQueue, PushWaitsWhileFullAndResumesWhenALayerIsTaken) {
    LookaheadQueue queue(2);
    std::stop_source stop;
    ASSERT_TRUE(queue.push(layer(0), stop.get_token()));
    ASSERT_TRUE(queue.push(layer(1), stop.get_token()));
    std::atomic<bool> third_pushed{false};
    std::thread producer([&] {
        queue.push(layer(2), stop.get_token());
        third_pushed = true;
    });
    std::this_thread::sleep_for(50ms);
    EXPECT_FALSE(third_pushed.load()) << "the producer must wait while the queue is full";
    EXPECT_EQ(queue.size(), 2u);
    auto first = queue.try_pop();
    producer.join();
    EXPECT_TRUE(third_pushed.load());
    ASSERT_TRUE(first.has_value());
    EXPECT_EQ(first->layer_index, 0);
    EXPECT_EQ(queue.try_pop()->layer_index, 1);
    EXPECT_EQ(queue.try_pop()->layer_index, 2);
    EXPECT_FALSE(queue.try_pop().has_value());
}

TEST(LookaheadQueue, AStopRequestReleasesAWaitingProducerWithoutPushing) {
    LookaheadQueue queue(1);
    std::stop_source stop;
    ASSERT_TRUE(queue.push(layer(0), stop.get_token()));
    std::atomic<int> result{-1};
    std::thread producer([&] { result = queue.push(layer(1), stop.get_token()) ? 1 : 0; });
    std::this_thread::sleep_for(20ms);
    stop.request_stop();
    producer.join();
    EXPECT_EQ(result.load(), 0);
    EXPECT_EQ(queue.size(), 1u);
}

TEST(LookaheadQueue, CapacityIsAtLeastOne) {
    LookaheadQueue queue(0);
    EXPECT_EQ(queue.capacity(), 1u);
}

TEST(LookaheadQueue, CloseIsSeenByTheConsumer) {
    LookaheadQueue queue(3);
    EXPECT_FALSE(queue.closed());
    queue.close();
    EXPECT_TRUE(queue.closed());
}

}  // namespace
}  // namespace lamina
