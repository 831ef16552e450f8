// Lines-and-bytes flow window (see flow_window.hpp).
#include "drivers/link/flow_window.hpp"

#include <algorithm>

namespace lamina::link {

FlowWindow::FlowWindow(FlowLimits limits) : limits_(limits), fallback_lines_(0) {
    limits_.max_lines = std::max(limits_.max_lines, 1);
    limits_.recovery_acks = std::max(limits_.recovery_acks, 1);
    fallback_lines_ = limits_.max_lines;
}

int FlowWindow::effective_lines() const {
    int lines = std::min(limits_.max_lines, fallback_lines_);
    if (advanced_cap_) lines = std::min(lines, std::max(*advanced_cap_, 1));
    return lines;
}

bool FlowWindow::may_send(std::size_t bytes) const {
    if (in_flight_.empty()) return true;
    return lines_in_flight() < effective_lines() && bytes_in_flight_ + bytes <= limits_.max_bytes;
}

void FlowWindow::on_sent(long long n, std::size_t bytes, std::chrono::steady_clock::time_point sent_at) {
    in_flight_.push_back({n, bytes, sent_at});
    bytes_in_flight_ += bytes;
}

void FlowWindow::count_clean_ack() {
    if (fallback_lines_ >= limits_.max_lines) return;
    if (++clean_acks_ >= limits_.recovery_acks) {
        ++fallback_lines_;
        clean_acks_ = 0;
    }
}

std::optional<long long> FlowWindow::acknowledge_oldest() {
    if (in_flight_.empty()) return std::nullopt;
    const InFlightLine line = in_flight_.front();
    in_flight_.pop_front();
    bytes_in_flight_ -= line.bytes;
    count_clean_ack();
    return line.n;
}

int FlowWindow::acknowledge_through(long long n) {
    int count = 0;
    while (!in_flight_.empty() && in_flight_.front().n <= n) {
        acknowledge_oldest();
        ++count;
    }
    return count;
}

int FlowWindow::forget_from(long long n) {
    while (!in_flight_.empty() && in_flight_.front().n < n) {
        bytes_in_flight_ -= in_flight_.front().bytes;
        in_flight_.pop_front();
    }
    const int dropped = lines_in_flight();
    clear();
    return dropped;
}

void FlowWindow::on_buffer_free(int free_slots) { advanced_cap_ = free_slots; }

void FlowWindow::fall_back() {
    fallback_lines_ = 1;
    clean_acks_ = 0;
}

}  // namespace lamina::link
