// The fuzzed entry points (see fuzz_entry_points.hpp).
#include "tests/fuzz/fuzz_entry_points.hpp"

#include <cstdlib>
#include <string_view>

#include "drivers/link/line_reader.hpp"
#include "drivers/link/reply.hpp"

namespace lamina::fuzz {

namespace {
void require(bool condition) {
    if (!condition) std::abort();
}

void classify(std::string_view line) {
    const link::Reply reply = link::parse_reply(line);
    require(link::reply_kind(reply) != nullptr);
    if (const auto* resend = std::get_if<link::ResendReply>(&reply)) require(resend->line >= 0);
}
}  // namespace

void fuzz_reply(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    classify(bytes);
    std::size_t start = 0;
    for (std::size_t i = 0; i <= bytes.size(); ++i) {
        if (i == bytes.size() || bytes[i] == '\n') {
            classify(bytes.substr(start, i - start));
            start = i + 1;
        }
    }
}

void fuzz_line_reader(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    std::size_t lines = 0;
    link::LineReader reader(
        [&](std::string_view line) {
            require(!line.empty() && line.size() <= link::kMaxReplyLineBytes);
            require(line.find('\n') == std::string_view::npos && line.find('\r') == std::string_view::npos);
            require(line.find('\0') == std::string_view::npos);
            classify(line);
            ++lines;
        },
        [](std::string_view prefix) { require(prefix.size() <= link::kMaxReplyLineBytes); });
    std::size_t pos = 0;
    std::size_t chunk = size > 0 ? 1 + data[0] % 64 : 1;
    while (pos < bytes.size()) {
        const std::string_view piece = bytes.substr(pos, chunk);
        reader.feed(piece);
        require(reader.buffered_bytes() <= link::kMaxReplyLineBytes);
        pos += piece.size();
        chunk = 1 + static_cast<unsigned char>(piece.back()) % 97;
    }
    require(lines <= size);
}

}  // namespace lamina::fuzz
