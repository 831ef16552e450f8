// The printer → host line splitter (drivers/link/line_reader.hpp).
#include "drivers/link/line_reader.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace lamina::link {
namespace {

struct Collected {
    std::vector<std::string> lines;
    std::vector<std::string> overlong;
    LineReader reader{[this](std::string_view l) { lines.emplace_back(l); },
                      [this](std::string_view p) { overlong.emplace_back(p); }};
};

TEST(LineReader, SplitsAtLfCrLfAndCrOnly) {
    Collected c;
    c.reader.feed("ok\nstart\r\nwait\rok T:20\r");
    c.reader.feed("\nlast");
    EXPECT_EQ(c.lines, (std::vector<std::string>{"ok", "start", "wait", "ok T:20"}));
    EXPECT_EQ(c.reader.buffered_bytes(), 4u);
    c.reader.feed("\n");
    EXPECT_EQ(c.lines.back(), "last");
}

TEST(LineReader, JoinsLinesSplitAcrossReadsByteByByte) {
    Collected c;
    for (char ch : std::string("Resend: 12\r\nok\n")) c.reader.feed(std::string_view(&ch, 1));
    EXPECT_EQ(c.lines, (std::vector<std::string>{"Resend: 12", "ok"}));
}

TEST(LineReader, DropsNulBytesSoAResetBannerIsReadable) {
    Collected c;
    c.reader.feed(std::string("\0\0start\n", 8));
    EXPECT_EQ(c.lines, (std::vector<std::string>{"start"}));
    c.reader.feed(std::string(1 << 20, '\0'));
    EXPECT_EQ(c.reader.buffered_bytes(), 0u);
}

TEST(LineReader, ReportsAnOverlongLineOnceAndNeverBuffersPastTheCap) {
    Collected c;
    c.reader.feed(std::string(64 * 1024, 'x'));
    EXPECT_LE(c.reader.buffered_bytes(), kMaxReplyLineBytes);
    ASSERT_EQ(c.overlong.size(), 1u);
    EXPECT_EQ(c.overlong[0], std::string(64, 'x'));
    EXPECT_TRUE(c.lines.empty());
    c.reader.feed("tail of it\nok\n");
    EXPECT_EQ(c.lines, (std::vector<std::string>{"ok"}));  // the rest of the long line is skipped
}

TEST(LineReader, ALineOfExactlyTheCapIsDelivered) {
    Collected c;
    c.reader.feed(std::string(kMaxReplyLineBytes, 'y') + "\n");
    ASSERT_EQ(c.lines.size(), 1u);
    EXPECT_EQ(c.lines[0].size(), kMaxReplyLineBytes);
    EXPECT_TRUE(c.overlong.empty());
}

TEST(LineReader, EmptyLinesAreSkipped) {
    Collected c;
    c.reader.feed("\n\r\n\r\rok\n\n");
    EXPECT_EQ(c.lines, (std::vector<std::string>{"ok"}));
}

}  // namespace
}  // namespace lamina::link
