// ReconnectBackoff (see reconnect_backoff.hpp).
#include "drivers/link/reconnect_backoff.hpp"

#include <algorithm>
#include <cmath>

namespace lamina::link {

ReconnectBackoff::ReconnectBackoff(ReconnectOptions options) : options_(options) {
    options_.factor = std::max(1.0, options_.factor);
    options_.first_delay = std::max(options_.first_delay, std::chrono::milliseconds(1));
    options_.max_delay = std::max(options_.max_delay, options_.first_delay);
}

std::chrono::milliseconds ReconnectBackoff::next_delay() {
    const double first = static_cast<double>(options_.first_delay.count());
    const double ceiling = static_cast<double>(options_.max_delay.count());
    // factor^attempts can overflow a double long before the ceiling matters.
    const double grown = attempts_ > 60 ? ceiling : first * std::pow(options_.factor, attempts_);
    ++attempts_;
    return std::chrono::milliseconds(static_cast<long long>(std::min(grown, ceiling)));
}

}  // namespace lamina::link
