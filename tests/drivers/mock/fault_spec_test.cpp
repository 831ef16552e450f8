// The fault spec: every documented key parses, errors name the key, and the
// dice are reproducible from the seed.
#include "drivers/mock/fault_spec.hpp"

#include <gtest/gtest.h>

namespace lamina {
namespace {

TEST(FaultSpec, ParsesTheIssueExample) {
    FaultSpec spec = parse_fault_spec(
        "seed=7,rx_flip=0.02,tx_flip=0.02,ok_drop=0.005,resend_repeat=3,no_ok_after_resend,busy=0."
        "01,"
        "reset_at=5000,vanish_at=8000,fatal_at=9000");
    EXPECT_EQ(spec.seed, 7u);
    EXPECT_DOUBLE_EQ(spec.rx_flip, 0.02);
    EXPECT_DOUBLE_EQ(spec.tx_flip, 0.02);
    EXPECT_DOUBLE_EQ(spec.ok_drop, 0.005);
    EXPECT_EQ(spec.resend_repeat, 3);
    EXPECT_TRUE(spec.no_ok_after_resend);
    EXPECT_DOUBLE_EQ(spec.busy, 0.01);
    EXPECT_EQ(spec.reset_at, 5000);
    EXPECT_EQ(spec.vanish_at, 8000);
    EXPECT_EQ(spec.fatal_at, 9000);
    EXPECT_FALSE(spec.silence_at.has_value());
}

TEST(FaultSpec, ParsesTheRemainingKeys) {
    FaultSpec spec = parse_fault_spec(
        " silence_at=12 , "
        "ok_dup=0.1,ok_garble=0.2,rx_drop=0.3,rx_insert=0.4,advanced_ok,resend=0.5,no_timeouts="
        "1000");
    EXPECT_DOUBLE_EQ(spec.no_timeouts_ms, 1000);
    EXPECT_EQ(spec.silence_at, 12);
    EXPECT_DOUBLE_EQ(spec.ok_dup, 0.1);
    EXPECT_DOUBLE_EQ(spec.ok_garble, 0.2);
    EXPECT_DOUBLE_EQ(spec.rx_drop, 0.3);
    EXPECT_DOUBLE_EQ(spec.rx_insert, 0.4);
    EXPECT_DOUBLE_EQ(spec.resend, 0.5);
    EXPECT_TRUE(spec.advanced_ok);
}

TEST(FaultSpec, EmptySpecMeansNoFaults) {
    FaultSpec spec = parse_fault_spec("");
    EXPECT_EQ(spec.rx_flip, 0);
    EXPECT_EQ(spec.resend_repeat, 1);
    EXPECT_FALSE(spec.reset_at.has_value());
}

void expect_error(const std::string& spec, const std::string& fragment) {
    try {
        parse_fault_spec(spec);
        ADD_FAILURE() << "no error for " << spec;
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

TEST(FaultSpec, UnknownKeyIsAnErrorNamingIt) {
    expect_error("seed=1,rx_flop=0.1", "unknown key 'rx_flop'");
}

TEST(FaultSpec, BadValuesAreErrorsNamingTheKey) {
    expect_error("rx_flip=2", "rx_flip=2: a probability must be between 0 and 1");
    expect_error("rx_flip=abc", "rx_flip=abc: not a number");
    expect_error("ok_drop", "ok_drop: needs a probability");
    expect_error("reset_at=x", "reset_at=x: not a whole number");
    expect_error("resend_repeat=0", "resend_repeat=0: must be at least 1");
    expect_error("no_ok_after_resend=5", "no_ok_after_resend=5: is a flag");
}

TEST(FaultSpec, HelpDocumentsEveryKey) {
    const std::string help = fault_spec_help();
    for (const char* key :
         {"seed=", "rx_flip=", "rx_drop=", "rx_insert=", "tx_flip=", "ok_drop=", "ok_dup=",
          "ok_garble=", "busy=", "resend=", "resend_repeat=", "no_ok_after_resend", "advanced_ok",
          "no_timeouts=", "reset_at=", "vanish_at=", "fatal_at=", "silence_at="})
        EXPECT_NE(help.find(key), std::string::npos) << key;
}

TEST(FaultDice, SameSeedAndStreamGiveTheSameDecisions) {
    FaultDice a(7, "rx"), b(7, "rx"), other_stream(7, "tx"), other_seed(8, "rx");
    std::string sa, sb, so, ss;
    for (int i = 0; i < 200; ++i) {
        sa += a.chance(0.3) ? '1' : '0';
        sb += b.chance(0.3) ? '1' : '0';
        so += other_stream.chance(0.3) ? '1' : '0';
        ss += other_seed.chance(0.3) ? '1' : '0';
    }
    EXPECT_EQ(sa, sb);
    EXPECT_NE(sa, so);
    EXPECT_NE(sa, ss);
}

TEST(FaultDice, RateIsRespected) {
    FaultDice dice(1, "rate");
    int hits = 0;
    for (int i = 0; i < 100000; ++i) hits += dice.chance(0.02);
    EXPECT_NEAR(hits / 100000.0, 0.02, 0.003);
    EXPECT_FALSE(dice.chance(0));
}

}  // namespace
}  // namespace lamina
