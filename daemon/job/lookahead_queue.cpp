// See lookahead_queue.hpp.
#include "daemon/job/lookahead_queue.hpp"

#include <algorithm>

namespace lamina {

LookaheadQueue::LookaheadQueue(std::size_t capacity_layers) : capacity_(std::max<std::size_t>(1, capacity_layers)) {}

bool LookaheadQueue::push(LayerGcode layer, std::stop_token stop) {
    std::unique_lock lock(mutex_);
    if (!room_.wait(lock, stop, [this] { return layers_.size() < capacity_; })) return false;
    layers_.push_back(std::move(layer));
    return true;
}

std::optional<LayerGcode> LookaheadQueue::try_pop() {
    std::optional<LayerGcode> out;
    {
        std::lock_guard lock(mutex_);
        if (layers_.empty()) return std::nullopt;
        out = std::move(layers_.front());
        layers_.pop_front();
    }
    room_.notify_all();
    return out;
}

void LookaheadQueue::close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
}

bool LookaheadQueue::closed() const {
    std::lock_guard lock(mutex_);
    return closed_;
}

std::size_t LookaheadQueue::capacity() const {
    std::lock_guard lock(mutex_);
    return capacity_;
}

void LookaheadQueue::set_capacity(std::size_t capacity_layers) {
    {
        std::lock_guard lock(mutex_);
        capacity_ = std::max<std::size_t>(1, capacity_layers);
    }
    room_.notify_all();
}

std::size_t LookaheadQueue::size() const {
    std::lock_guard lock(mutex_);
    return layers_.size();
}

}  // namespace lamina
