// Nearest-segment distances and the ring Hausdorff distance
// (bench/compare/lib/segment_distance), against distances worked out by
// hand: the tree answers what the nearest of all segments answers, near the
// segments and far from them, and the Hausdorff distance is the farthest
// either outline gets from the other.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "bench/compare/lib/segment_distance.hpp"

namespace lamina::compare {
namespace {

Ring square(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

TEST(SegmentDistance, IsTheDistanceToTheNearestEdgeOfTheSquare) {
    SegmentDistance d;
    d.add(square(0, 0, 10, 10), true);
    d.build();
    EXPECT_NEAR(d.distance({5, 5}), 5, 1e-12);      // the centre
    EXPECT_NEAR(d.distance({1, 5}), 1, 1e-12);      // inside, near the left edge
    EXPECT_NEAR(d.distance({13, 14}), 5, 1e-12);    // beyond the corner (10, 10): a 3-4-5 triangle
    EXPECT_NEAR(d.distance({5, -100}), 100, 1e-12); // far below the bottom edge
    EXPECT_NEAR(d.distance({0, 7}), 0, 1e-12);      // on the closing edge (0, 10) → (0, 0)
}

TEST(SegmentDistance, AgreesWithEverySegmentTriedOneByOneOnAFineCircle) {
    std::vector<Vec2> circle;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
        const double a = 2 * std::numbers::pi * k / n;
        circle.push_back({20 * std::cos(a), 20 * std::sin(a)});
    }
    SegmentDistance d;
    d.add(circle, true);
    d.build();
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(-60, 60);
    for (int q = 0; q < 200; ++q) {
        const Vec2 p{coordinate(random), coordinate(random)};
        // The polygon is within 20·(1 − cos(π/n)) ≈ 2.5e-7 of the circle.
        EXPECT_NEAR(d.distance(p), std::abs(std::sqrt(p.x * p.x + p.y * p.y) - 20), 3e-7) << p.x << ", " << p.y;
    }
}

TEST(SegmentDistance, WithoutSegmentsEveryPointIsInfinitelyFar) {
    SegmentDistance d;
    d.build();
    EXPECT_TRUE(d.empty());
    EXPECT_TRUE(std::isinf(d.distance({0, 0})));
}

TEST(RingHausdorff, IsTheFarthestEitherOutlineGetsFromTheOther) {
    const Ring inner = square(0, 0, 10, 10), outer = square(-0.5, -0.5, 10.5, 10.5);
    EXPECT_NEAR(ring_hausdorff({&inner}, {&outer}, 0.01), std::sqrt(0.5), 1e-9);  // the corners
    const Ring shifted = square(0.01, 0, 10.01, 10);
    EXPECT_NEAR(ring_hausdorff({&inner}, {&shifted}, 0.001), 0.01, 1e-9);
}

TEST(RingHausdorff, AMissingRingIsAsFarAsItIsFromTheRest) {
    const Ring left = square(0, 0, 1, 1), right = square(30, 0, 31, 1);
    // b has the left square only: the right one's far corner (31, 1) is
    // √(30² + 0²) = 30 from the left square's edge x = 1.
    EXPECT_NEAR(ring_hausdorff({&left, &right}, {&left}, 0.01), 30, 1e-9);
    EXPECT_EQ(ring_hausdorff({&left}, {}, 0.01), -1);
    EXPECT_EQ(ring_hausdorff({}, {}, 0.01), 0);
}

}  // namespace
}  // namespace lamina::compare
