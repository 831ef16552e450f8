// The union of loops and in-plane material: faces in the plane keep their holes.
#include "core/slice/region_union.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace lamina {
namespace {

Ring circle(Vec2 c, double r, bool counter_clockwise, int n = 720) {
    Ring ring;
    for (int k = 0; k < n; ++k) {
        const double a = 2 * std::numbers::pi * k / n * (counter_clockwise ? 1 : -1);
        ring.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
    }
    return ring;
}

double area(const Ring& ring) {
    double a = 0;
    for (std::size_t i = 0; i < ring.size(); ++i) a += cross(ring[i], ring[(i + 1) % ring.size()]);
    return a / 2;
}

TEST(RegionUnion, APlanarFaceWithAHoleGivesAPlanarRegionWithThatHole) {
    // A washer lying in the plane: outer radius 10, hole radius 4.
    const std::vector<std::vector<Ring>> faces{{circle({0, 0}, 10, true), circle({0, 0}, 4, false)}};
    const std::vector<Region> regions = union_regions({}, {}, faces, 0.002);
    ASSERT_EQ(regions.size(), 1u);
    EXPECT_TRUE(regions[0].planar);
    ASSERT_EQ(regions[0].holes.size(), 1u);
    EXPECT_NEAR(std::abs(area(regions[0].holes[0])), std::numbers::pi * 16, 0.01);
}

TEST(RegionUnion, AFaceHoleCoveredByABodyOrAnotherFaceIsFilled) {
    const std::vector<Ring> washer{circle({0, 0}, 10, true), circle({0, 0}, 4, false)};
    // A rod through the hole (a body's loop) fills it ...
    EXPECT_TRUE(union_regions({circle({0, 0}, 4.5, true)}, {}, {washer}, 0.002)[0].holes.empty());
    // ... and so does a coplanar disc face inside it (each face filled on its own).
    const auto regions = union_regions({}, {}, {washer, {circle({0, 0}, 4.5, true)}}, 0.002);
    ASSERT_EQ(regions.size(), 1u);
    EXPECT_TRUE(regions[0].holes.empty());
}

}  // namespace
}  // namespace lamina
