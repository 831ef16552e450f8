// The shared command-line parser: what users type must be understood, and
// anything it does not understand must be named in the error.
#include "daemon/common/arguments.hpp"

#include <gtest/gtest.h>

namespace lamina {
namespace {

Arguments slice_like() {
    Arguments a;
    a.value("--tolerance").repeated("--at").flag("--svg-cells").value("-o");
    return a;
}

TEST(Arguments, ReadsValuesFlagsRepeatsAndPositionals) {
    Arguments a = slice_like();
    a.parse({"model.json", "--tolerance", "0.01", "--at", "1", "--at=2.5", "--svg-cells", "-o",
             "out.gcode"});
    EXPECT_EQ(a.positional(), std::vector<std::string>{"model.json"});
    EXPECT_DOUBLE_EQ(a.number_or("--tolerance", 0.02), 0.01);
    EXPECT_EQ(a.all("--at"), (std::vector<std::string>{"1", "2.5"}));
    EXPECT_TRUE(a.has("--svg-cells"));
    EXPECT_EQ(a.get_or("-o", ""), "out.gcode");
}

TEST(Arguments, UnknownOptionIsNamed) {
    Arguments a = slice_like();
    try {
        a.parse({"--tolerence", "0.1"});
        FAIL() << "expected a UsageError";
    } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(), "unknown option --tolerence");
    }
}

TEST(Arguments, MissingValueAndNonNumberAreErrors) {
    Arguments a = slice_like();
    EXPECT_THROW(a.parse({"--tolerance"}), UsageError);
    Arguments b = slice_like();
    b.parse({"--tolerance", "fine"});
    EXPECT_THROW(b.number("--tolerance"), UsageError);
}

TEST(Arguments, NegativeNumbersArePositional) {
    Arguments a = slice_like();
    a.parse({"--at", "-1.5", "-3"});
    EXPECT_EQ(a.all("--at"), std::vector<std::string>{"-1.5"});
    EXPECT_EQ(a.positional(), std::vector<std::string>{"-3"});
}

TEST(Arguments, SingleValueGivenTwiceIsAnError) {
    Arguments a = slice_like();
    EXPECT_THROW(a.parse({"--tolerance", "1", "--tolerance", "2"}), UsageError);
}

}  // namespace
}  // namespace lamina
