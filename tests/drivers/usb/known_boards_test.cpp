// The known-board table: the IDs of USB_IDS.md, generic bridges flagged,
// bootloaders marked as having no serial port.
#include "drivers/usb/known_boards.hpp"

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

namespace lamina {
namespace {

TEST(KnownBoards, FindsPrinterBoardsByVidPid) {
    const KnownBoard* mega = find_known_board(0x2341, 0x0042);
    ASSERT_NE(mega, nullptr);
    EXPECT_EQ(mega->confidence, BoardConfidence::sure);
    EXPECT_FALSE(mega->generic_bridge);
    const KnownBoard* mk3 = find_known_board(0x2c99, 0x0002);
    ASSERT_NE(mk3, nullptr);
    EXPECT_NE(std::string(mk3->name).find("MK3"), std::string::npos);
    EXPECT_EQ(find_known_board(0x046d, 0xc52b), nullptr);  // a mouse receiver
}

TEST(KnownBoards, FlagsTheGenericBridgesOfUsbIds) {
    for (auto [vid, pid] : {std::pair{0x1a86, 0x7523}, {0x0403, 0x6001}, {0x0483, 0x5740}}) {
        const KnownBoard* board =
            find_known_board(static_cast<std::uint16_t>(vid), static_cast<std::uint16_t>(pid));
        ASSERT_NE(board, nullptr) << format_usb_id(static_cast<std::uint16_t>(vid),
                                                   static_cast<std::uint16_t>(pid));
        EXPECT_TRUE(board->generic_bridge);
    }
}

TEST(KnownBoards, ProbableRowsAreMarkedProbable) {
    EXPECT_EQ(find_known_board(0x1a86, 0x55d4)->confidence, BoardConfidence::probable);
    EXPECT_EQ(find_known_board(0x2e8a, 0x000f)->confidence, BoardConfidence::probable);
}

TEST(KnownBoards, BootloadersHaveNoSerialPort) {
    EXPECT_FALSE(find_known_board(0x0483, 0xdf11)->has_tty);
    EXPECT_FALSE(find_known_board(0x2e8a, 0x0003)->has_tty);
    EXPECT_TRUE(find_known_board(0x1d50, 0x614e)->has_tty);
}

TEST(KnownBoards, ContainsEveryIdListedInUsbIdsMd) {
    std::ifstream file(LAMINA_SHARED_DIR "/docs/USB_IDS.md");
    if (!file) GTEST_SKIP() << "USB_IDS.md not beside the source tree";
    std::stringstream text;
    text << file.rdbuf();
    // Rows look like "| 2341:003d / 003e | …": a VID:PID and more PIDs after slashes.
    std::regex row(R"(\|\s*([0-9a-f]{4}):([0-9a-f]{4})((?:\s*/\s*[0-9a-f]{4})*)\s*\|)");
    std::set<std::string> listed;
    const std::string content = text.str();
    for (std::sregex_iterator it(content.begin(), content.end(), row), end; it != end; ++it) {
        const std::string vid = (*it)[1];
        listed.insert(vid + ":" + std::string((*it)[2]));
        std::string more = (*it)[3];
        std::regex pid(R"([0-9a-f]{4})");
        for (std::sregex_iterator p(more.begin(), more.end(), pid), e; p != e; ++p)
            listed.insert(vid + ":" + p->str());
    }
    ASSERT_GT(listed.size(), 35u);
    for (const std::string& id : listed) {
        const auto vid = static_cast<std::uint16_t>(std::stoul(id.substr(0, 4), nullptr, 16));
        const auto pid = static_cast<std::uint16_t>(std::stoul(id.substr(5, 4), nullptr, 16));
        EXPECT_NE(find_known_board(vid, pid), nullptr)
            << id << " is in USB_IDS.md but not in the table";
    }
    EXPECT_EQ(known_boards().size(), listed.size()) << "the table has IDs USB_IDS.md does not list";
}

TEST(KnownBoards, FormatsIdsAsLowercaseHex) {
    EXPECT_EQ(format_usb_id(0x2C99, 0x000D), "2c99:000d");
}

}  // namespace
}  // namespace lamina
