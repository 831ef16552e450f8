// Walls: where each loop lies relative to the region's boundary, holes, and
// what happens where a wall does not fit.
#include "core/toolpath/perimeters.hpp"

#include <gtest/gtest.h>

#include "tests/core/toolpath/support/shapes.hpp"

namespace lamina::toolpath {
namespace {

using testing::distance_to_rectangle_boundary;

TEST(Perimeters, OuterWallIsInsetByHalfALineWidthAndEachFurtherWallByOneMore) {
    const double w = 0.4;
    WallSet set = generate_walls({testing::rectangle({0, 0}, {20, 10})}, 3, w);
    ASSERT_EQ(set.walls.size(), 3u);
    for (int k = 0; k < 3; ++k) {
        const ExtrusionPath& wall = set.walls[static_cast<std::size_t>(k)];
        EXPECT_EQ(wall.role, k == 0 ? PathRole::outer_wall : PathRole::inner_wall);
        EXPECT_TRUE(wall.closed);
        for (Vec2 p : wall.points) {
            EXPECT_NEAR(distance_to_rectangle_boundary(p, {0, 0}, {20, 10}), (k + 0.5) * w, 1e-4);
        }
        EXPECT_NEAR(path_length(wall), 2 * ((20 - (2 * k + 1) * w) + (10 - (2 * k + 1) * w)), 1e-3);
    }
    EXPECT_NEAR(regions_area(set.inner_area), (20 - 6 * w) * (10 - 6 * w), 1e-3);
}

TEST(Perimeters, HolesGetWallsToo) {
    const double w = 0.5;
    Region frame{testing::rectangle_ring({0, 0}, {20, 20}), {testing::rectangle_ring({5, 5}, {15, 15}, true)}, false};
    WallSet set = generate_walls({frame}, 2, w);
    ASSERT_EQ(set.walls.size(), 4u);  // outer and hole loop at each depth
    std::size_t around_hole = 0;
    for (const ExtrusionPath& wall : set.walls) {
        auto [lo, hi] = testing::ring_bounds(wall.points);
        if (hi.x - lo.x > 15) continue;  // an outer loop
        const double inset = around_hole == 0 ? 0.5 * w : 1.5 * w;  // the hole's own wall first
        EXPECT_NEAR(lo.x, 5 - inset, 1e-4);
        EXPECT_NEAR(lo.y, 5 - inset, 1e-4);
        EXPECT_NEAR(hi.x, 15 + inset, 1e-4);
        EXPECT_NEAR(hi.y, 15 + inset, 1e-4);
        ++around_hole;
    }
    EXPECT_EQ(around_hole, 2u);
}

TEST(Perimeters, RegionNarrowerThanAQuarterLineGetsNothing) {
    WallSet set = generate_walls({testing::rectangle({0, 0}, {30, 0.08})}, 2, 0.4);
    EXPECT_TRUE(set.walls.empty());
    EXPECT_TRUE(set.inner_area.empty());
}

TEST(Perimeters, RegionNarrowerThanALineGetsNoWallButIsLeftToTheFill) {
    WallSet set = generate_walls({testing::rectangle({0, 0}, {30, 0.3})}, 2, 0.4);
    EXPECT_TRUE(set.walls.empty());
    EXPECT_NEAR(regions_area(set.inner_area), 30 * 0.3, 1e-3);
}

TEST(Perimeters, BandTooNarrowForTheNextWallIsLeftToTheInfillNotOverlapped) {
    const double w = 0.4;
    WallSet set = generate_walls({testing::rectangle({0, 0}, {30, 1.1})}, 3, w);
    ASSERT_EQ(set.walls.size(), 1u);  // a second wall would need 1.6 mm
    for (Vec2 p : set.walls[0].points) {
        EXPECT_NEAR(distance_to_rectangle_boundary(p, {0, 0}, {30, 1.1}), w / 2, 1e-4);
    }
    EXPECT_NEAR(regions_area(set.inner_area), (30 - 2 * w) * (1.1 - 2 * w), 1e-3);
}

TEST(Perimeters, ConsecutiveWallsOfACircleAreOneLineWidthApart) {
    const double w = 0.45;
    WallSet set = generate_walls({testing::disc({3, -2}, 5)}, 3, w);
    ASSERT_EQ(set.walls.size(), 3u);
    for (int k = 0; k < 3; ++k) {
        for (Vec2 p : set.walls[static_cast<std::size_t>(k)].points) EXPECT_NEAR(distance(p, {3, -2}), 5 - (k + 0.5) * w, 2e-3);
    }
}

}  // namespace
}  // namespace lamina::toolpath
