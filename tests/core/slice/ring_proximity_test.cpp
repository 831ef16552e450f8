// Which rings of a layer come close to another boundary, or to a far
// stretch of themselves.
#include "core/slice/ring_proximity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace lamina {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Vec2> circle(Vec2 centre, double r, int n) {
    std::vector<Vec2> points;
    for (int k = 0; k < n; ++k) {
        const double a = 2 * kPi * k / n;
        points.push_back({centre.x + r * std::cos(a), centre.y + r * std::sin(a)});
    }
    return points;
}

TEST(RingProximity, RingsFarApartAreNotNear) {
    const std::vector<Vec2> a = circle({0, 0}, 10, 150), b = circle({21, 0}, 10, 150);
    const std::vector<bool> near = rings_near_boundaries({{&a, true}, {&b, true}}, 2, 0.03, 0.09);
    EXPECT_EQ(near, (std::vector<bool>{false, false}));
}

TEST(RingProximity, RingsCloserThanTheDistanceAreBothNear) {
    // 0.02 apart where they come closest (vertices there on both).
    const std::vector<Vec2> a = circle({0, 0}, 10, 150), b = circle({20.02, 0}, 10, 150);
    EXPECT_EQ(rings_near_boundaries({{&a, true}, {&b, true}}, 2, 0.03, 0.09), (std::vector<bool>{true, true}));
    // Crossing rings are near too.
    const std::vector<Vec2> c = circle({19.9, 0.3}, 10, 150);
    EXPECT_EQ(rings_near_boundaries({{&a, true}, {&c, true}}, 2, 0.03, 0.09), (std::vector<bool>{true, true}));
}

TEST(RingProximity, ObstaclesMarkOnlyTheCheckedRings) {
    const std::vector<Vec2> a = circle({0, 0}, 10, 150), far = circle({40, 0}, 10, 150);
    const std::vector<Vec2> face{{10.01, -5}, {20, -5}, {20, 5}, {10.01, 5}};  // 0.01 beside a
    const std::vector<bool> near =
        rings_near_boundaries({{&a, true}, {&far, true}, {&face, true}}, 2, 0.03, 0.09);
    EXPECT_EQ(near, (std::vector<bool>{true, false}));
}

TEST(RingProximity, ANarrowNeckIsNearItselfButACircleIsNot) {
    // Two 5 × 5 squares joined by a neck 0.01 wide and 1 long.
    const std::vector<Vec2> dumbbell{{0, 0},   {5, 0},      {5, 2.495}, {6, 2.495}, {6, 0},  {11, 0},
                                     {11, 5},  {6, 5},      {6, 2.505}, {5, 2.505}, {5, 5},  {0, 5}};
    EXPECT_EQ(rings_near_boundaries({{&dumbbell, true}}, 1, 0.03, 0.09), (std::vector<bool>{true}));
    // Coarse edges of a circle: each edge's neighbours are near it, but only
    // along the ring, and they do not count.
    const std::vector<Vec2> ring = circle({0, 0}, 0.5, 24);
    EXPECT_EQ(rings_near_boundaries({{&ring, true}}, 1, 0.03, 0.09), (std::vector<bool>{false}));
}

TEST(RingProximity, AnOpenPolylineEndingNearARingIsNearIt) {
    const std::vector<Vec2> a = circle({0, 0}, 10, 150);
    const std::vector<Vec2> open{{30, 0}, {10.02, 0}};
    EXPECT_EQ(rings_near_boundaries({{&a, true}, {&open, false}}, 1, 0.03, 0.09), (std::vector<bool>{true}));
}

}  // namespace
}  // namespace lamina
