// History of framed lines for exact resends (see send_history.hpp).
#include "drivers/link/send_history.hpp"

#include <algorithm>
#include <stdexcept>

namespace lamina::link {

std::size_t SendHistory::capacity_for_window(int window_lines) {
    return std::max<std::size_t>(256, 4 * static_cast<std::size_t>(std::max(window_lines, 1)));
}

SendHistory::SendHistory(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {}

void SendHistory::record(long long n, std::string framed, int tag) {
    if (lines_.empty() || n != newest() + 1) {
        lines_.clear();
        first_ = n;
    }
    lines_.push_back({std::move(framed), tag});
    if (lines_.size() > capacity_) {
        lines_.pop_front();
        ++first_;
    }
}

bool SendHistory::contains(long long n) const {
    return !lines_.empty() && n >= first_ && n <= newest();
}

const std::string& SendHistory::line(long long n) const {
    if (!contains(n)) throw std::out_of_range("line " + std::to_string(n) + " is not in the history");
    return lines_[static_cast<std::size_t>(n - first_)].framed;
}

int SendHistory::tag(long long n) const {
    if (!contains(n)) throw std::out_of_range("line " + std::to_string(n) + " is not in the history");
    return lines_[static_cast<std::size_t>(n - first_)].tag;
}

}  // namespace lamina::link
