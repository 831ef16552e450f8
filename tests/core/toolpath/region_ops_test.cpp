// Region booleans and offsets: exact areas of rectangles, orientation of the
// results, and the opening that drops what a line cannot reach.
#include "core/toolpath/region_ops.hpp"

#include <gtest/gtest.h>

#include "tests/core/toolpath/support/shapes.hpp"

namespace lamina::toolpath {
namespace {

using testing::rectangle;
using testing::rectangle_ring;

TEST(RegionOps, ShrinkingASquareMovesEverySideInByTheDistance) {
    Regions r = offset_regions({rectangle({0, 0}, {10, 10})}, -1);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_NEAR(regions_area(r), 64, 1e-6);
}

TEST(RegionOps, GrowingASquareKeepsItsCornersSquare) {
    EXPECT_NEAR(regions_area(offset_regions({rectangle({0, 0}, {10, 10})}, 1)), 144, 1e-6);
}

TEST(RegionOps, ResultsHaveCounterClockwiseOutersAndClockwiseHoles) {
    Region frame{rectangle_ring({0, 0}, {10, 10}, true), {rectangle_ring({3, 3}, {7, 7})}, false};
    Regions r = unite_regions({frame});
    ASSERT_EQ(r.size(), 1u);
    ASSERT_EQ(r[0].holes.size(), 1u);
    EXPECT_GT(signed_area(r[0].outer), 0);
    EXPECT_LT(signed_area(r[0].holes[0]), 0);
    EXPECT_NEAR(regions_area(r), 100 - 16, 1e-6);
}

TEST(RegionOps, OverlappingRegionsBecomeOne) {
    Regions r = unite_regions({rectangle({0, 0}, {10, 10}), rectangle({5, 0}, {15, 10})});
    ASSERT_EQ(r.size(), 1u);
    EXPECT_NEAR(regions_area(r), 150, 1e-6);
}

TEST(RegionOps, IntersectionAndDifferenceHaveTheExactAreas) {
    Regions a{rectangle({0, 0}, {10, 10})}, b{rectangle({6, -1}, {12, 4})};
    EXPECT_NEAR(regions_area(intersect_regions(a, b)), 4 * 4, 1e-6);
    EXPECT_NEAR(regions_area(subtract_regions(a, b)), 100 - 16, 1e-6);
}

TEST(RegionOps, OpeningDropsABarNarrowerThanTwiceTheWidth) {
    Regions dumbbell{rectangle({0, 0}, {10, 10}), rectangle({10, 4.8}, {20, 5.2}),
                     rectangle({20, 0}, {30, 10})};
    Regions opened = open_regions(dumbbell, 0.25);
    EXPECT_EQ(opened.size(), 2u);
    EXPECT_NEAR(regions_area(opened), 200, 0.1);
}

}  // namespace
}  // namespace lamina::toolpath
