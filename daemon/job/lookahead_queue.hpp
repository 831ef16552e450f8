// The bounded queue between the slicing worker (producer, its own thread) and
// the event loop (consumer): whole layers of G-code lines. push() waits while
// the queue holds `capacity` layers — that wait is what keeps the worker only
// a few layers ahead of the printer — and gives up when the job's stop token
// is triggered (pause costs nothing: the loop just stops taking; cancel stops
// the token). The loop never blocks: it uses try_pop().
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

namespace lamina {

struct LayerGcode {
    // −1 for the start G-code; 0 … n−1 the layer; n for the end G-code.
    int layer_index = -1;
    double z = 0;
    std::vector<std::string> lines;
};

class LookaheadQueue {
public:
    explicit LookaheadQueue(std::size_t capacity_layers);

    // Waits for room; false when `stop` was requested (the item is dropped).
    bool push(LayerGcode layer, std::stop_token stop);
    // Non-blocking; frees room for the producer.
    std::optional<LayerGcode> try_pop();
    // The producer has pushed everything it will (finished or failed).
    void close();
    bool closed() const;
    std::size_t size() const;
    std::size_t capacity() const;
    // The worker sizes the queue once it knows the planner's hold
    // (lookahead_budget.hpp), before its first push.
    void set_capacity(std::size_t capacity_layers);

private:
    mutable std::mutex mutex_;
    std::condition_variable_any room_;
    std::deque<LayerGcode> layers_;
    std::size_t capacity_;
    bool closed_ = false;
};

}  // namespace lamina
