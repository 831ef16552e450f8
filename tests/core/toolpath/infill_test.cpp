// Straight-line fill: spacing, clipping to the area and its holes, angle.
#include "core/toolpath/infill.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "tests/core/toolpath/support/shapes.hpp"

namespace lamina::toolpath {
namespace {

double total_length(const std::vector<ExtrusionPath>& lines) {
    double sum = 0;
    for (const ExtrusionPath& l : lines) sum += path_length(l);
    return sum;
}

TEST(Infill, HorizontalLinesAreSpacedAndSpanTheArea) {
    auto lines = fill_lines({testing::rectangle({-5, -5}, {5, 5})}, 1.0, 0, PathRole::skin);
    ASSERT_EQ(lines.size(), 10u);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        EXPECT_FALSE(lines[i].closed);
        EXPECT_EQ(lines[i].role, PathRole::skin);
        EXPECT_NEAR(lines[i].points[0].y, -4.5 + static_cast<double>(i), 1e-9);
        EXPECT_NEAR(std::abs(lines[i].points[1].x - lines[i].points[0].x), 10, 1e-9);
    }
}

TEST(Infill, LinesStopAtHoles) {
    Region frame{testing::rectangle_ring({-5, -5}, {5, 5}), {testing::rectangle_ring({-2, -2}, {2, 2}, true)}, false};
    auto lines = fill_lines({frame}, 1.0, 0, PathRole::infill);
    EXPECT_EQ(lines.size(), 10u + 4u);  // four scan lines cross the hole and split in two
    EXPECT_NEAR(total_length(lines), (100 - 16) / 1.0, 1e-6);
}

TEST(Infill, AngleTurnsTheLines) {
    auto lines = fill_lines({testing::rectangle({-5, -5}, {5, 5})}, 1.0, 90, PathRole::infill);
    ASSERT_EQ(lines.size(), 10u);
    for (const ExtrusionPath& l : lines) EXPECT_NEAR(l.points[0].x, l.points[1].x, 1e-9);
}

TEST(Infill, LengthIsAreaOverSpacingAtAnyAngle) {
    for (double angle : {0.0, 30.0, 45.0, 135.0}) {
        auto lines = fill_lines({testing::disc({1, 2}, 10)}, 0.5, angle, PathRole::infill);
        EXPECT_NEAR(total_length(lines), std::numbers::pi * 100 / 0.5, 0.01 * std::numbers::pi * 100 / 0.5)
            << angle;
    }
}

TEST(Infill, EmptyAreaGivesNoLines) { EXPECT_TRUE(fill_lines({}, 1, 0, PathRole::infill).empty()); }

}  // namespace
}  // namespace lamina::toolpath
