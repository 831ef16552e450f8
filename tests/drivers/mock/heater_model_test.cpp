// Heaters heat at their rate, hold their target, cool exponentially, and
// report as Marlin does.
#include "drivers/mock/heater_model.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace lamina {
namespace {

TEST(HeaterModel, HeatsLinearlyAndHoldsTheTarget) {
    Heater hotend{21.0, 200.0, 4.0, 90.0, 21.0};
    hotend.advance(10);
    EXPECT_DOUBLE_EQ(hotend.temperature, 61.0);
    EXPECT_EQ(hotend.power(), 127);
    hotend.advance(100);
    EXPECT_DOUBLE_EQ(hotend.temperature, 200.0);
    EXPECT_TRUE(hotend.reached(false));
}

TEST(HeaterModel, CoolsExponentiallyTowardsTheRoom) {
    Heater hotend{201.0, 0.0, 4.0, 90.0, 21.0};
    hotend.advance(90);
    EXPECT_NEAR(hotend.temperature, 21.0 + 180.0 * std::exp(-1.0), 1e-9);
    EXPECT_EQ(hotend.power(), 0);
}

TEST(HeaterModel, CoolingIsTheSameInOneStepOrMany) {
    Heater one{150.0, 0.0, 4.0, 90.0, 21.0}, many = one;
    one.advance(30);
    for (int i = 0; i < 300; ++i) many.advance(0.1);
    EXPECT_NEAR(one.temperature, many.temperature, 1e-9);
}

TEST(HeaterModel, HeatingOnlyWaitAcceptsAHotterHeater) {
    Heater hotend{220.0, 200.0, 4.0, 90.0, 21.0};
    EXPECT_TRUE(hotend.reached(true));
    EXPECT_FALSE(hotend.reached(false));
}

TEST(HeaterModel, ReportsInMarlinsFormat) {
    Heaters heaters;
    EXPECT_EQ(heaters.report(), "T:21.00 /0.00 B:20.50 /0.00 @:0 B@:0");
}

}  // namespace
}  // namespace lamina
