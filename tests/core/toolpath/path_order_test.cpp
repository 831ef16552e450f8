// Nearest-neighbour ordering of paths.
#include "core/toolpath/path_order.hpp"

#include <gtest/gtest.h>

namespace lamina::toolpath {
namespace {

ExtrusionPath line(Vec2 a, Vec2 b) { return {PathRole::infill, {a, b}, false}; }

TEST(PathOrder, NextPathIsTheNearestAndLinesMayBeReversed) {
    Vec2 position{0, 0};
    auto ordered = order_nearest({line({10, 0}, {10, 5}), line({5, 1}, {1, 1})}, position);
    ASSERT_EQ(ordered.size(), 2u);
    EXPECT_EQ(ordered[0].points.front(), (Vec2{1, 1}));  // the near end first
    EXPECT_EQ(ordered[1].points.front(), (Vec2{10, 0}));
    EXPECT_EQ(position, (Vec2{10, 5}));
}

TEST(PathOrder, LoopsStartAtTheVertexNearestTheNozzleAndEndThere) {
    Vec2 position{11, 11};
    ExtrusionPath square{PathRole::outer_wall, {{0, 0}, {10, 0}, {10, 10}, {0, 10}}, true};
    auto ordered = order_nearest({square}, position);
    EXPECT_EQ(ordered[0].points, (std::vector<Vec2>{{10, 10}, {0, 10}, {0, 0}, {10, 0}}));
    EXPECT_EQ(position, (Vec2{10, 10}));
}

TEST(PathOrder, ZigZagFillTravelsOnlyBetweenNeighbours) {
    std::vector<ExtrusionPath> lines;
    for (int i : {3, 0, 4, 1, 2}) lines.push_back(line({0, static_cast<double>(i)}, {10, static_cast<double>(i)}));
    Vec2 position{0, -1};
    auto ordered = order_nearest(lines, position);
    double travel = 0;
    Vec2 at{0, -1};
    for (const ExtrusionPath& p : ordered) {
        travel += distance(at, p.points.front());
        at = p.points.back();
    }
    EXPECT_NEAR(travel, 1 + 4 * 1, 1e-9);
}

}  // namespace
}  // namespace lamina::toolpath
