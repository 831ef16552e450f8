// The contact classification and the point-touch rule of the seed.
#include "core/slice/touch_classification.hpp"

#include <gtest/gtest.h>

namespace lamina {
namespace {

TEST(TouchClassification, WeakNeighboursOfBothSidesAreACrossing) {
    EXPECT_EQ(classify_contact(true, true), ContactKind::crossing);
    EXPECT_EQ(classify_contact(true, false), ContactKind::touch_above);
    EXPECT_EQ(classify_contact(false, true), ContactKind::touch_below);
    EXPECT_EQ(classify_contact(false, false), ContactKind::perpendicular);
}

TEST(TouchClassification, OneBoundaryPointIsTheTouchPoint) {
    Vec2 p = point_touch_position({{1.5, -2}});
    EXPECT_EQ(p, (Vec2{1.5, -2}));
}

TEST(TouchClassification, TwoBoundaryPointsAreAveraged) {
    Vec2 p = point_touch_position({{1, 2}, {3, 6}});
    EXPECT_DOUBLE_EQ(p.x, 2);
    EXPECT_DOUBLE_EQ(p.y, 4);
}

TEST(TouchClassification, StraightnessIsMeasuredAgainstTheEndToEndSegment) {
    EXPECT_TRUE(is_straight({{0, 0}, {1, 0.005}, {2, -0.005}, {3, 0}}, 0.01));
    EXPECT_FALSE(is_straight({{0, 0}, {1, 0.5}, {2, 0}}, 0.01));
}

}  // namespace
}  // namespace lamina
