// Loop simplification keeps the shape within the tolerance.
#include "core/toolpath/simplify.hpp"

#include <gtest/gtest.h>

#include "tests/core/toolpath/support/shapes.hpp"

namespace lamina::toolpath {
namespace {

TEST(Simplify, DenseCircleLosesVerticesButStaysWithinTolerance) {
    Ring dense = testing::circle_ring({0, 0}, 20, 3600);
    Ring simple = simplify_loop(dense, 0.01);
    EXPECT_LT(simple.size(), 200u);
    EXPECT_GT(simple.size(), 50u);
    // Every chord of the simplified loop stays within tolerance of the circle.
    for (std::size_t i = 0; i < simple.size(); ++i) {
        Vec2 mid = (simple[i] + simple[(i + 1) % simple.size()]) / 2;
        EXPECT_LT(20 - norm(mid), 0.01 + 1e-9);
    }
}

TEST(Simplify, CornersOfAPolygonAreKept) {
    Ring square{{0, 0}, {5, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 5}};
    Ring simple = simplify_loop(square, 0.01);
    EXPECT_EQ(simple, (Ring{{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
}

}  // namespace
}  // namespace lamina::toolpath
