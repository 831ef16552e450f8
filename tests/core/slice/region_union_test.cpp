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

// boxed_sphere at z = -3.5232, τ = 0.05: where the box's flat side meets a
// blend, its fitted ring overshot by 1e-4 mm and left a lobe of 6e-8 mm²
// beside the box, a region of its own. The same lobe is no region; a strip
// thinner than the sliver width but 3 mm long (a cylinder on its side 1e-7
// mm below the plane) still is.
TEST(RegionUnion, ALobeThinnerThanTheSliverWidthIsNoRegionButAThinStripIs) {
    const double sliver = 0.005;  // τ/10 at τ = 0.05
    const Ring box{{-5, -5}, {3.6, -5}, {3.6, 4.9}, {-5, 4.9}};  // beside the lobe, not under it
    const Ring lobe{{3.698137803, 5.0}, {3.697057473, 5.0}, {3.674125557, 4.999886929}};
    const std::vector<Region> regions = union_regions({box, lobe}, {}, sliver);
    ASSERT_EQ(regions.size(), 1u);
    EXPECT_NEAR(area(regions[0].outer), 8.6 * 9.9, 1e-9);
    const Ring strip{{0, 0}, {3, 0}, {3, 0.0024}, {0, 0.0024}};
    EXPECT_EQ(union_regions({strip}, {}, sliver).size(), 1u);
}

}  // namespace
}  // namespace lamina
