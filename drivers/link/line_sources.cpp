// VectorLineSource and BoundedLineQueue (see line_sources.hpp).
#include "drivers/link/line_sources.hpp"

#include <algorithm>

namespace lamina::link {

std::optional<std::string> VectorLineSource::next() {
    if (next_ >= lines_.size()) return std::nullopt;
    return lines_[next_++];
}

BoundedLineQueue::BoundedLineQueue(std::size_t capacity, std::function<void()> on_available)
    : capacity_(std::max<std::size_t>(capacity, 1)), on_available_(std::move(on_available)) {}

bool BoundedLineQueue::push(std::string line) {
    bool was_empty = false;
    {
        std::unique_lock lock(mutex_);
        space_.wait(lock, [&] { return lines_.size() < capacity_ || cancelled_; });
        if (cancelled_ || closed_) return false;
        was_empty = lines_.empty();
        lines_.push_back(std::move(line));
    }
    if (was_empty && on_available_) on_available_();
    return true;
}

void BoundedLineQueue::close() {
    {
        std::lock_guard lock(mutex_);
        closed_ = true;
    }
    if (on_available_) on_available_();  // the consumer may be waiting to see the end
}

void BoundedLineQueue::cancel() {
    {
        std::lock_guard lock(mutex_);
        cancelled_ = true;
        lines_.clear();
    }
    space_.notify_all();
}

std::optional<std::string> BoundedLineQueue::next() {
    std::optional<std::string> line;
    {
        std::lock_guard lock(mutex_);
        if (lines_.empty()) return std::nullopt;
        line = std::move(lines_.front());
        lines_.pop_front();
    }
    space_.notify_one();
    return line;
}

bool BoundedLineQueue::exhausted() const {
    std::lock_guard lock(mutex_);
    return (closed_ || cancelled_) && lines_.empty();
}

}  // namespace lamina::link
