// Per-command deadlines (drivers/link/command_deadline.hpp).
#include "drivers/link/command_deadline.hpp"

#include <gtest/gtest.h>

namespace lamina::link {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

TEST(CommandDeadline, BudgetsFromTheProtocol) {
    const DeadlineOptions options;
    EXPECT_EQ(deadline_for("G1 X10 Y10 E1", options).budget, seconds(10));
    EXPECT_EQ(deadline_for("G28", options).budget, seconds(180));
    EXPECT_EQ(deadline_for("G28 X Y", options).budget, seconds(180));
    EXPECT_EQ(deadline_for("G29", options).budget, seconds(600));
    EXPECT_EQ(deadline_for("G4 P500", options).budget, milliseconds(10500));
    EXPECT_EQ(deadline_for("G4 S30", options).budget, seconds(40));
    EXPECT_EQ(deadline_for("G4", options).budget, seconds(10));
}

TEST(CommandDeadline, HeatingWaitsAreExtendedByTemperatureReports) {
    const DeadlineOptions options;
    EXPECT_TRUE(deadline_for("M109 S210", options).temperature_reports_extend);
    EXPECT_TRUE(deadline_for("M190 S60", options).temperature_reports_extend);
    EXPECT_FALSE(deadline_for("M104 S210", options).temperature_reports_extend);
    EXPECT_TRUE(deadline_for("M400", options).any_report_extends);
    EXPECT_FALSE(deadline_for("G1 X1", options).any_report_extends);
}

TEST(CommandDeadline, OptionsShortenEveryBudget) {
    DeadlineOptions options{milliseconds(50), milliseconds(100), milliseconds(200), milliseconds(20)};
    EXPECT_EQ(deadline_for("M105", options).budget, milliseconds(50));
    EXPECT_EQ(deadline_for("G28", options).budget, milliseconds(100));
    EXPECT_EQ(deadline_for("G29", options).budget, milliseconds(200));
    EXPECT_EQ(deadline_for("G4 P30", options).budget, milliseconds(50));
}

TEST(CommandWord, IsTheFirstGOrMWord) {
    EXPECT_EQ(command_word("M105"), "M105");
    EXPECT_EQ(command_word("G1 X1"), "G1");
    EXPECT_EQ(command_word("T1"), "T1");
    EXPECT_EQ(command_word("X1"), "");
}

}  // namespace
}  // namespace lamina::link
