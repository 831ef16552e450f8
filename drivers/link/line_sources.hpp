// Ready-made LineSources for the delivery engine. VectorLineSource serves a
// fixed list (a script, a whole file). BoundedLineQueue is filled by another
// thread (the daemon's slicing worker) and drained by the link on the
// io_context thread: push() blocks the producer while the queue is full, and
// `on_available` is called (on the producer's thread) whenever the queue goes
// from empty to non-empty, so the link can be woken (PrinterLink::lines_available)
// and never idles while lines exist.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "drivers/link/delivery_engine.hpp"

namespace lamina::link {

class VectorLineSource : public LineSource {
public:
    explicit VectorLineSource(std::vector<std::string> lines) : lines_(std::move(lines)) {}
    std::optional<std::string> next() override;
    bool exhausted() const override { return next_ >= lines_.size(); }
    std::size_t size() const { return lines_.size(); }

private:
    std::vector<std::string> lines_;
    std::size_t next_ = 0;
};

class BoundedLineQueue : public LineSource {
public:
    BoundedLineQueue(std::size_t capacity, std::function<void()> on_available);

    // Producer side (any thread). push() waits while the queue is full;
    // returns false if the queue was cancelled.
    bool push(std::string line);
    // No more lines will come.
    void close();
    // Consumer gave up (stream failed): wake and refuse the producer.
    void cancel();

    // Consumer side (the link's thread).
    std::optional<std::string> next() override;
    bool exhausted() const override;

private:
    const std::size_t capacity_;
    std::function<void()> on_available_;
    mutable std::mutex mutex_;
    std::condition_variable space_;
    std::deque<std::string> lines_;
    bool closed_ = false;
    bool cancelled_ = false;
};

}  // namespace lamina::link
