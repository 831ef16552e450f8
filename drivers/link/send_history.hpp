// The framed lines already sent, kept so a `Resend: N` can be answered byte
// for byte as first sent (PROTOCOL.md, "Delivery"). Holds the most recent
// `capacity` lines with consecutive numbers; a request for anything older (or
// never sent) is answered with "outside history", never with a guess. Pure.
#pragma once

#include <cstddef>
#include <deque>
#include <string>

namespace lamina::link {

class SendHistory {
public:
    // PROTOCOL.md: at least 256 lines and at least 4× the window.
    static std::size_t capacity_for_window(int window_lines);

    explicit SendHistory(std::size_t capacity);

    // Records line `n` (framed, without newline). Numbers must be consecutive;
    // a number that does not follow the last one starts a new history
    // (M110 renumbering).
    // `tag` is the caller's note about the line (the link marks job lines).
    void record(long long n, std::string framed, int tag = 0);
    bool contains(long long n) const;
    // The framed line `n`; precondition contains(n).
    const std::string& line(long long n) const;
    int tag(long long n) const;
    long long oldest() const { return first_; }
    long long newest() const { return first_ + static_cast<long long>(lines_.size()) - 1; }
    std::size_t size() const { return lines_.size(); }
    std::size_t capacity() const { return capacity_; }
    void clear() { lines_.clear(); }

private:
    std::size_t capacity_;
    long long first_ = 0;
    struct Entry {
        std::string framed;
        int tag = 0;
    };
    std::deque<Entry> lines_;
};

}  // namespace lamina::link
