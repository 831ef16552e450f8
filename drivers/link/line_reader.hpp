// Splits the byte stream from the printer into lines. A line ends at LF, CR
// or CR LF (some boards end lines with CR only); NUL bytes (sent by some boards
// on reset) are dropped. A line longer than kMaxReplyLineBytes is not buffered:
// it is reported once as too long and skipped to its end, so no input can make
// the reader hold more than the cap. Pure code; the link's thread runs it.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace lamina::link {

inline constexpr std::size_t kMaxReplyLineBytes = 4096;

class LineReader {
public:
    using LineHandler = std::function<void(std::string_view line)>;
    // `prefix`: the first bytes of the over-long line, for the log.
    using OverlongHandler = std::function<void(std::string_view prefix)>;

    LineReader(LineHandler on_line, OverlongHandler on_overlong,
               std::size_t max_line_bytes = kMaxReplyLineBytes);

    void feed(std::string_view bytes);
    // Bytes of the current unfinished line held (never more than the cap).
    std::size_t buffered_bytes() const { return partial_.size(); }
    // Forget a partial line (after a reset or reconnect).
    void clear();

private:
    void end_line();

    LineHandler on_line_;
    OverlongHandler on_overlong_;
    std::size_t max_line_bytes_;
    std::string partial_;
    bool skipping_overlong_ = false;
    bool last_was_cr_ = false;
};

}  // namespace lamina::link
