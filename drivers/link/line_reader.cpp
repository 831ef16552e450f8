// The printer → host line splitter (see line_reader.hpp).
#include "drivers/link/line_reader.hpp"

#include <utility>

namespace lamina::link {

namespace {
constexpr std::size_t kOverlongPrefixBytes = 64;
}

LineReader::LineReader(LineHandler on_line, OverlongHandler on_overlong, std::size_t max_line_bytes)
    : on_line_(std::move(on_line)), on_overlong_(std::move(on_overlong)),
      max_line_bytes_(max_line_bytes) {
    partial_.reserve(max_line_bytes_);
}

void LineReader::feed(std::string_view bytes) {
    for (char c : bytes) {
        if (c == '\n' && last_was_cr_) {  // the LF of a CR LF pair: the line already ended
            last_was_cr_ = false;
            continue;
        }
        last_was_cr_ = (c == '\r');
        if (c == '\n' || c == '\r') {
            end_line();
            continue;
        }
        if (c == '\0' || skipping_overlong_) continue;
        if (partial_.size() == max_line_bytes_) {
            if (on_overlong_) on_overlong_(std::string_view(partial_).substr(0, kOverlongPrefixBytes));
            partial_.clear();
            skipping_overlong_ = true;
            continue;
        }
        partial_ += c;
    }
}

void LineReader::end_line() {
    if (skipping_overlong_) {
        skipping_overlong_ = false;
        return;
    }
    if (partial_.empty()) return;
    std::string line;
    line.swap(partial_);
    partial_.reserve(max_line_bytes_);
    on_line_(line);
}

void LineReader::clear() {
    partial_.clear();
    skipping_overlong_ = false;
    last_was_cr_ = false;
}

}  // namespace lamina::link
