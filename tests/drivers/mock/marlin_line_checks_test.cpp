// Marlin's line reader and line checks: Marlin's order, Marlin's strings.
#include "drivers/mock/marlin_line_checks.hpp"

#include <gtest/gtest.h>

#include "tests/drivers/mock/support/pty_client.hpp"

namespace lamina {
namespace {

using Verdict = LineCheck::Verdict;

std::string without_newline(std::string framed) {
    framed.pop_back();
    return framed;
}

TEST(XorChecksum, MatchesTheProtocolVectors) {
    EXPECT_EQ(xor_checksum("N0 M110 N0"), 125);
    EXPECT_EQ(xor_checksum("N0 G0 X0"), 97);
}

TEST(MarlinLineChecks, AcceptsTheNextNumberedLineAndStripsNumberAndChecksum) {
    LineCheck check =
        check_marlin_line(without_newline(test::frame_line(42, "G1 X10 Y5 E0.4")), 41);
    EXPECT_EQ(check.verdict, Verdict::accepted);
    EXPECT_EQ(check.n, 42);
    EXPECT_EQ(check.new_last_n, 42);
    EXPECT_EQ(check.command, "G1 X10 Y5 E0.4");
}

TEST(MarlinLineChecks, AcceptsUnnumberedLinesWithoutChecks) {
    LineCheck check = check_marlin_line("M105", 41);
    EXPECT_EQ(check.verdict, Verdict::accepted);
    EXPECT_FALSE(check.n.has_value());
    EXPECT_EQ(check.command, "M105");
}

TEST(MarlinLineChecks, RefusesALineNumberThatIsNotLastPlusOne) {
    EXPECT_EQ(check_marlin_line(without_newline(test::frame_line(43, "G0 X0")), 41).verdict,
              Verdict::wrong_line_number);
    EXPECT_EQ(check_marlin_line(without_newline(test::frame_line(41, "G0 X0")), 41).verdict,
              Verdict::wrong_line_number);
}

TEST(MarlinLineChecks, ChecksTheLineNumberBeforeTheChecksum) {
    EXPECT_EQ(check_marlin_line("N43 G0 X0*1", 41).verdict, Verdict::wrong_line_number);
    EXPECT_EQ(check_marlin_line("N43 G0 X0", 41).verdict, Verdict::wrong_line_number);
}

TEST(MarlinLineChecks, RefusesANumberedLineWithoutChecksum) {
    EXPECT_EQ(check_marlin_line("N42 G0 X0", 41).verdict, Verdict::no_checksum);
}

TEST(MarlinLineChecks, RefusesAWrongChecksum) {
    EXPECT_EQ(check_marlin_line("N0 G0 X0*96", -1).verdict, Verdict::checksum_mismatch);
    EXPECT_EQ(check_marlin_line("N0 G0 X0*97", -1).verdict, Verdict::accepted);
}

TEST(MarlinLineChecks, M110TakesItsNumberFromItsOwnNWord) {
    LineCheck check = check_marlin_line("N0 M110 N0*125", 5000);
    EXPECT_EQ(check.verdict, Verdict::accepted);
    EXPECT_EQ(check.new_last_n, 0);
    EXPECT_TRUE(check.is_m110);
    LineCheck renumber = check_marlin_line(without_newline(test::frame_line(7, "M110 N99")), 3);
    EXPECT_EQ(renumber.verdict, Verdict::accepted);
    EXPECT_EQ(renumber.new_last_n, 99);
    EXPECT_EQ(renumber.n, 7);
}

TEST(MarlinLineChecks, ErrorTextsAreMarlins) {
    EXPECT_STREQ(marlin_error_text(Verdict::checksum_mismatch), "checksum mismatch, Last Line: ");
    EXPECT_STREQ(marlin_error_text(Verdict::wrong_line_number),
                 "Line Number is not Last Line Number+1, Last Line: ");
    EXPECT_STREQ(marlin_error_text(Verdict::no_checksum),
                 "No Checksum with line number, Last Line: ");
}

TEST(MarlinLineReader, SplitsOnCrOrLfAndSkipsEmptyLines) {
    MarlinLineReader reader;
    std::vector<std::string> lines;
    for (char c : std::string("G28\r\n\nM105\n\r")) {
        if (auto line = reader.feed(c)) lines.push_back(*line);
    }
    EXPECT_EQ(lines, (std::vector<std::string>{"G28", "M105"}));
}

TEST(MarlinLineReader, DropsCommentsToTheEndOfTheLine) {
    MarlinLineReader reader;
    std::optional<std::string> line;
    for (char c : std::string("G1 X1 ; move *12\n"))
        if (auto l = reader.feed(c)) line = l;
    ASSERT_TRUE(line);
    EXPECT_EQ(*line, "G1 X1 ");
}

TEST(MarlinLineReader, KeepsOnlyTheFirst95Characters) {
    MarlinLineReader reader;
    std::optional<std::string> line;
    for (char c : std::string(120, 'A') + "\n")
        if (auto l = reader.feed(c)) line = l;
    ASSERT_TRUE(line);
    EXPECT_EQ(line->size(), 95u);
}

}  // namespace
}  // namespace lamina
