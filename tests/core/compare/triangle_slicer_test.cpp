// The tessellation baseline's triangle slicer (bench/compare/lib/triangle_slicer):
// a vertex on the plane counts as above it, segments chain by shared edges
// into counter-clockwise outers and clockwise holes, non-matching face
// borders are closed, overlapping bodies are united (non-zero), in-plane
// triangles flag their region planar, and on tessellated solids the
// sections agree with the exact ones within the chord tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bench/compare/lib/triangle_slicer.hpp"
#include "core/mesh/tessellation.hpp"
#include "core/model/examples.hpp"
#include "tests/core/slice/support/section_metrics.hpp"

namespace lamina::compare {
namespace {

// The octahedron |x| + |y| + |z| = 1, outward winding.
std::vector<Triangle> octahedron() {
    const Vec3 px{1, 0, 0}, nx{-1, 0, 0}, py{0, 1, 0}, ny{0, -1, 0}, pz{0, 0, 1}, nz{0, 0, -1};
    return {{px, py, pz}, {py, nx, pz}, {nx, ny, pz}, {ny, px, pz},
            {py, px, nz}, {nx, py, nz}, {ny, nx, nz}, {px, ny, nz}};
}

double total_area(const Layer& layer) {
    double a = 0;
    for (const Region& r : layer.regions) a += testing::region_area(r);
    return a;
}

TEST(TriangleSlicer, VertexOnThePlaneCountsAsAboveSoTheWaistIsTheSquareOfTheFourVertices) {
    const TriangleSlicer slicer(octahedron(), 0.01);
    const Layer layer = slicer.slice(0);
    ASSERT_EQ(layer.regions.size(), 1u);
    EXPECT_EQ(layer.regions[0].outer.size(), 4u);
    EXPECT_NEAR(total_area(layer), 2.0, 1e-9);
    EXPECT_TRUE(layer.regions[0].holes.empty());
    EXPECT_TRUE(layer.warnings.empty());
}

TEST(TriangleSlicer, OuterRingIsCounterClockwiseAndSectionScalesWithHeight) {
    const TriangleSlicer slicer(octahedron(), 0.01);
    const Layer layer = slicer.slice(0.5);  // the square |x| + |y| = 0.5
    ASSERT_EQ(layer.regions.size(), 1u);
    EXPECT_NEAR(signed_area(layer.regions[0].outer), 0.5, 1e-9);
}

TEST(TriangleSlicer, PlaneThroughTheTopVertexOrBelowTheSolidGivesNothing) {
    const TriangleSlicer slicer(octahedron(), 0.01);
    EXPECT_TRUE(slicer.slice(1).regions.empty());  // every vertex counts as below or on: no crossing
    EXPECT_TRUE(slicer.slice(-2).regions.empty());
    EXPECT_TRUE(slicer.slice(-1).regions.empty());  // the bottom vertex counts as above
}

TEST(TriangleSlicer, NeverReportsTouchFeatures) {
    const TriangleSlicer slicer(tessellate(example_model("sphere"), 0.1).triangles, 0.4);
    EXPECT_TRUE(slicer.slice(0).touches.empty());
    EXPECT_TRUE(slicer.slice(40).touches.empty());
}

TEST(TriangleSlicer, BoxMidHeightIsTheExactRectangle) {
    const TriangleSlicer slicer(tessellate(example_model("box"), 0.1).triangles, 0.4);
    const Layer layer = slicer.slice(9.1);
    ASSERT_EQ(layer.regions.size(), 1u);
    EXPECT_NEAR(total_area(layer), 40.0 * 30.0, 1e-6);
    EXPECT_FALSE(layer.regions[0].planar);
}

TEST(TriangleSlicer, BoxTopFaceInThePlaneFlagsTheRegionPlanar) {
    const TriangleSlicer slicer(tessellate(example_model("box"), 0.1).triangles, 0.4);
    const Layer layer = slicer.slice(20);
    ASSERT_EQ(layer.regions.size(), 1u);
    EXPECT_TRUE(layer.regions[0].planar);
    EXPECT_NEAR(total_area(layer), 1200.0, 1e-6);
}

TEST(TriangleSlicer, SphereEquatorIsWithinTheChordToleranceOfTheExactCircle) {
    const double t = 0.02;
    const TriangleSlicer slicer(tessellate(example_model("sphere"), t).triangles, 4 * t);
    TriangleSliceStats stats;
    const Layer layer = slicer.slice(20, &stats);
    EXPECT_EQ(stats.chains_dropped, 0u);
    ASSERT_EQ(layer.regions.size(), 1u);
    EXPECT_TRUE(layer.regions[0].holes.empty());
    const testing::ExactLoop circle = testing::ExactLoop::circle({0, 0}, 20);
    const testing::Hausdorff h = testing::hausdorff({&layer.regions[0].outer}, {&circle}, t / 10);
    EXPECT_LE(h.value(), t * 1.01);
    // An inscribed polygon: its area lies between the circles of radius r − t and r.
    EXPECT_LE(total_area(layer), std::numbers::pi * 400 + 1e-9);
    EXPECT_GE(total_area(layer), std::numbers::pi * (20 - t) * (20 - t));
}

TEST(TriangleSlicer, HollowSphereEquatorHasOneClockwiseHole) {
    const TriangleSlicer slicer(tessellate(example_model("hollow_sphere"), 0.05).triangles, 0.2);
    const Layer layer = slicer.slice(20);
    ASSERT_EQ(layer.regions.size(), 1u);
    ASSERT_EQ(layer.regions[0].holes.size(), 1u);
    EXPECT_LT(signed_area(layer.regions[0].holes[0]), 0);
    EXPECT_NEAR(total_area(layer), std::numbers::pi * (400 - 225), 2 * std::numbers::pi * 35 * 0.05);
}

TEST(TriangleSlicer, OverlappingSpheresAreUnitedByTheNonZeroRule) {
    const TriangleSlicer slicer(tessellate(example_model("two_spheres"), 0.05).triangles, 0.2);
    const Layer layer = slicer.slice(15);
    ASSERT_EQ(layer.regions.size(), 1u);
    EXPECT_TRUE(layer.regions[0].holes.empty());
}

TEST(TriangleSlicer, CylinderOnItsSideClosesTheGapsBetweenCapsAndSideIntoOneRectangle) {
    const double t = 0.1;
    const TriangleSlicer slicer(tessellate(example_model("cylinder"), t).triangles, 4 * t);
    TriangleSliceStats stats;
    const Layer layer = slicer.slice(10, &stats);
    EXPECT_EQ(stats.chains_dropped, 0u);
    ASSERT_EQ(layer.regions.size(), 1u);
    EXPECT_NEAR(total_area(layer), 60.0 * 20.0, 60.0 * 2 * t);
}

}  // namespace
}  // namespace lamina::compare
