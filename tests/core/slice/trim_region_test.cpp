// Trim loops in (u, v): the first loop keeps its inside, later loops cut holes.
#include "core/slice/trim_region.hpp"

#include <gtest/gtest.h>

namespace lamina {
namespace {

const TrimLoop kSquare{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
const TrimLoop kHole{{0.4, 0.4}, {0.4, 0.6}, {0.6, 0.6}, {0.6, 0.4}};

TEST(TrimRegion, AnEmptyTrimKeepsTheWholeDomain) {
    EXPECT_TRUE(inside_trim({}, {5, -7}));
}

TEST(TrimRegion, PointsInsideTheOuterLoopAndOutsideItsHolesAreKept) {
    std::vector<TrimLoop> trim{kSquare, kHole};
    EXPECT_TRUE(inside_trim(trim, {0.2, 0.2}));
    EXPECT_FALSE(inside_trim(trim, {0.5, 0.5})) << "in the hole";
    EXPECT_FALSE(inside_trim(trim, {1.5, 0.5})) << "outside the outer loop";
}

TEST(TrimRegion, PointInLoopWorksForConcaveLoops) {
    TrimLoop l_shape{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    EXPECT_TRUE(point_in_loop(l_shape, {0.5, 1.5}));
    EXPECT_FALSE(point_in_loop(l_shape, {1.5, 1.5}));
}

}  // namespace
}  // namespace lamina
