// The mock printer over its pty, as a host sees it: banner on open, framing
// checks, wire timing at the emulated baud rate, M112 while full, the device
// vanishing, receive faults recovered by a simple resending host with the
// log as oracle, reproducible fault schedules, and the log format.
#include "drivers/mock/mock_printer.hpp"

#include <chrono>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "tests/drivers/mock/support/pty_client.hpp"

namespace lamina {
namespace {

using namespace std::chrono_literals;
using test::PtyClient;

MockOptions fast(const std::string& faults = "") {
    MockOptions options;
    options.baud = 250000;
    options.speed_factor = 50;
    options.faults = faults;
    return options;
}

TEST(MockPrinter, SendsTheBootBannerWhenThePortIsOpened) {
    MockPrinterThread mock(fast());
    mock.start();
    ASSERT_EQ(mock.pty_path().rfind("/dev/", 0), 0u);
    PtyClient host(mock.pty_path());
    auto lines = host.read_until("echo:Marlin", 2000ms);
    ASSERT_GE(lines.size(), 2u);
    EXPECT_EQ(lines[lines.size() - 2], "start");
}

TEST(MockPrinter, ReopeningThePortResetsThePrinter) {
    MockPrinterThread mock(fast());
    mock.start();
    {
        PtyClient host(mock.pty_path());
        ASSERT_TRUE(host.wait_for_start());
        host.send_line(0, "M110 N40");
        EXPECT_EQ(host.read_line(), "ok");
    }
    std::this_thread::sleep_for(100ms);  // a host reconnecting at once is not seen as a reset
    PtyClient again(mock.pty_path());
    ASSERT_TRUE(again.wait_for_start());
    again.send_line(41, "G90");  // the counter was cleared by the reset
    EXPECT_EQ(again.read_line(), "Error:Line Number is not Last Line Number+1, Last Line: 0");
}

TEST(MockPrinter, AnswersFramedLinesAndLogsThem) {
    MockPrinterThread mock(fast());
    mock.start();
    PtyClient host(mock.pty_path());
    ASSERT_TRUE(host.wait_for_start());
    host.send_raw("N0 M110 N0*125\n");
    EXPECT_EQ(host.read_line(), "ok");
    host.send_line(1, "G1 X10 Y5 E0.4");
    EXPECT_EQ(host.read_line(), "ok");
    host.send_raw("N2 G1 X1*0\n");
    EXPECT_EQ(host.read_line(), "Error:checksum mismatch, Last Line: 1");
    EXPECT_EQ(host.read_line(), "Resend: 2");
    EXPECT_EQ(host.read_line(), "ok");
    auto executed = mock.executed();
    ASSERT_EQ(executed.size(), 2u);
    EXPECT_EQ(executed[1].n, 1);
    EXPECT_EQ(executed[1].cmd, "G1 X10 Y5 E0.4");
}

TEST(MockPrinter, BytesArriveAtTheEmulatedBaudRate) {
    MockOptions options = fast();
    options.baud = 9600;  // 960 bytes per second
    MockPrinterThread mock(options);
    mock.start();
    PtyClient host(mock.pty_path());
    ASSERT_TRUE(host.wait_for_start());
    std::string burst;
    for (int i = 0; i < 40; ++i) burst += "G92 E0\n";  // 280 bytes: ≥ 0.29 s on the wire
    const auto start = std::chrono::steady_clock::now();
    host.send_raw(burst);
    int oks = 0;
    while (oks < 40) {
        auto line = host.read_line(3000ms);
        ASSERT_TRUE(line);
        oks += *line == "ok";
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_GE(seconds, 280 * 10.0 / 9600 - 0.01);
    EXPECT_LT(seconds, 1.5);
}

TEST(MockPrinter, M112OvertakesFullBuffers) {
    MockOptions options = fast();
    options.speed_factor = 1;
    options.planner_moves = 1;
    MockPrinterThread mock(options);
    mock.start();
    PtyClient host(mock.pty_path());
    ASSERT_TRUE(host.wait_for_start());
    std::string lines;
    for (int n = 1; n <= 20; ++n)
        lines += test::frame_line(n, "G1 X" + std::to_string(n * 100) + " F60");
    host.send_raw(lines);
    std::this_thread::sleep_for(100ms);
    const auto start = std::chrono::steady_clock::now();
    host.send_raw("M112\n");
    auto replies = host.read_until("Error:Printer halted", 2000ms);
    ASSERT_FALSE(replies.empty());
    EXPECT_EQ(replies.back(), "Error:Printer halted. kill() called!");
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.5);
    EXPECT_GT(mock.stats().rx_overflow_bytes, 0);  // 20 lines overran the 128-byte buffer
}

TEST(MockPrinter, VanishingClosesThePortUnderTheHost) {
    MockPrinterThread mock(fast("vanish_at=3"));
    mock.start();
    PtyClient host(mock.pty_path());
    ASSERT_TRUE(host.wait_for_start());
    for (int n = 1; n <= 3; ++n) host.send_line(n, "G90");
    EXPECT_EQ(host.read_line(), "ok");
    EXPECT_EQ(host.read_line(), "ok");
    EXPECT_FALSE(host.read_line(2000ms).has_value());
    EXPECT_TRUE(host.closed());
}

// Ping-pong with resends: what a minimal correct host does.
std::vector<MockLogEntry> stream_ping_pong(const std::string& faults, int count) {
    MockPrinterThread mock(fast(faults));
    mock.start();
    PtyClient host(mock.pty_path());
    // Generous waits: they only run out when something is wrong, and a busy
    // machine (the test suite runs two at a time) can stall a thread a while.
    if (!host.wait_for_start(10000ms)) {
        ADD_FAILURE() << "no boot banner from the mock printer (" << faults << ")";
        return {};
    }
    long long n = 1;
    while (n <= count) {
        host.send_line(n,
                       "G1 X" + std::to_string(n % 100) + " Y" + std::to_string(n % 7) + " F60000");
        long long next = n + 1;
        while (true) {
            auto line = host.read_line(10000ms);
            if (!line) {
                ADD_FAILURE() << "no answer to line " << n << " within 10 s (" << faults << ")";
                return {};
            }
            if (line->rfind("Resend: ", 0) == 0) next = std::stoll(line->substr(8));
            if (*line == "ok") break;
        }
        n = next;
    }
    mock.wait_until(
        [&](const auto& log) {
            for (auto it = log.rbegin(); it != log.rend(); ++it)
                if (!it->is_fault()) return it->n == count;
            return false;
        },
        10000ms);
    return mock.log();
}

TEST(MockPrinter, ReceiveFaultsAreRecoveredByResendsAndTheLogIsTheOracle) {
    auto log = stream_ping_pong("seed=3,rx_flip=0.02,rx_drop=0.005,rx_insert=0.005", 300);
    std::vector<long long> executed;
    int faults = 0;
    for (const auto& e : log) {
        if (e.is_fault())
            ++faults;
        else
            executed.push_back(e.n.value_or(-1));
    }
    EXPECT_GT(faults, 10);
    ASSERT_EQ(executed.size(), 300u);
    for (std::size_t i = 0; i < executed.size(); ++i)
        EXPECT_EQ(executed[i], static_cast<long long>(i + 1));
}

TEST(MockPrinter, TheSameSeedGivesTheSameFaultSchedule) {
    auto faults_of = [](const std::vector<MockLogEntry>& log) {
        std::vector<std::string> out;
        for (const auto& e : log)
            if (e.is_fault()) out.push_back(e.fault + "@" + std::to_string(e.at));
        return out;
    };
    auto a = faults_of(stream_ping_pong("seed=9,rx_flip=0.03", 150));
    auto b = faults_of(stream_ping_pong("seed=9,rx_flip=0.03", 150));
    auto c = faults_of(stream_ping_pong("seed=10,rx_flip=0.03", 150));
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
}

TEST(MockPrinter, ReceiveFaultsAreLoggedAtTheLineTheyHit) {
    MockPrinterThread mock(fast("rx_flip=1"));  // one flipped byte in every line
    mock.start();
    PtyClient host(mock.pty_path());
    ASSERT_TRUE(host.wait_for_start());
    host.send_line(1, "G90");
    auto replies = host.read_until("ok");
    ASSERT_EQ(replies.size(), 3u);
    EXPECT_EQ(replies[0].rfind("Error:", 0), 0u);
    EXPECT_EQ(replies[1], "Resend: 1");
    ASSERT_TRUE(mock.wait_until([](const auto& log) { return !log.empty(); }, 1000ms));
    auto log = mock.log();
    ASSERT_EQ(log.size(), 1u);
    EXPECT_EQ(log[0].fault, "rx_flip");
    EXPECT_EQ(log[0].at, 1);
}

TEST(MockPrinter, SentByteFlipsKeepLinesWhole) {
    MockPrinterThread mock(fast("tx_flip=1"));  // every byte but newlines flipped
    mock.start();
    PtyClient host(mock.pty_path());
    auto first = host.read_line(2000ms);  // the banner's "start", corrupted
    ASSERT_TRUE(first);
    EXPECT_EQ(first->size(), 5u);
    EXPECT_NE(*first, "start");
    host.read_until("zzz", 300ms);  // the rest of the banner
    host.send_line(1, "G90");
    auto ok = host.read_line(2000ms);
    ASSERT_TRUE(ok);
    EXPECT_EQ(ok->size(), 2u);
    EXPECT_NE(*ok, "ok");
    ASSERT_TRUE(mock.wait_until(
        [](const auto& log) {
            for (const auto& e : log)
                if (e.fault == "tx_flip" && e.at == 1) return true;
            return false;
        },
        1000ms));
}

TEST(MockPrinter, BadFaultSpecIsRefusedNamingTheKey) {
    try {
        MockPrinterThread mock(fast("seed=1,bogus=2"));
        mock.start();
        FAIL() << "accepted a bad spec";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("'bogus'"), std::string::npos);
    }
}

TEST(MockLog, CommandLinesAreJsonWithNumberTextAndTime) {
    EXPECT_EQ(to_json_line(MockLogEntry{17, "G1 X10 Y5 E0.4", 1.234, "", -1}),
              R"({"n": 17, "cmd": "G1 X10 Y5 E0.4", "t": 1.234})");
    EXPECT_EQ(to_json_line(MockLogEntry{std::nullopt, "M105", 2.0, "", -1}),
              R"({"n": null, "cmd": "M105", "t": 2.0})");
}

TEST(MockLog, FaultLinesNameTheFaultAndLine) {
    EXPECT_EQ(to_json_line(MockLogEntry{std::nullopt, "", 0, "rx_flip", 17}),
              R"({"fault": "rx_flip", "at": 17})");
}

TEST(MockLog, QuotesAndCommasInsideCommandsStayIntact) {
    EXPECT_EQ(to_json_line(MockLogEntry{3, "M117 a, \"b\": c", 0.5, "", -1}),
              R"({"n": 3, "cmd": "M117 a, \"b\": c", "t": 0.5})");
}

TEST(MockLog, WritesOneJsonLinePerEntry) {
    MockPrinterThread mock(fast());
    mock.start();
    PtyClient host(mock.pty_path());
    ASSERT_TRUE(host.wait_for_start());
    host.send_line(1, "G90");
    host.send_raw("N2 G90*0\n");
    host.read_until("ok");
    host.read_until("ok");
    std::ostringstream out;
    for (const auto& e : mock.log()) out << to_json_line(e) << "\n";
    EXPECT_EQ(out.str().substr(0, 20), R"({"n": 1, "cmd": "G90)");
}

}  // namespace
}  // namespace lamina
