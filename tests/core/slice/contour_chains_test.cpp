// The contour chainer on hand-made crossings: a ridge lying in the plane (the
// surface below it on both sides, like a mesh's ring of edges at the top of
// a torus) is traced from both sides, so each of its pieces is an edge twice
// over between the same two on-plane points. That is a touch, not a
// boundary: no contour, its points reported as degenerate. Walked as chains,
// the two copies gave two loops round the ridge with the same nodes, hence
// the same orientation, which the union filled. Traced from one side only
// (a wall going down from the plane) the same ring is a contour.
#include <gtest/gtest.h>

#include <cmath>

#include "core/slice/contour_chains.hpp"
#include "core/slice/layer_samples.hpp"

namespace lamina {
namespace {

// A flat slope through the square's corners: any patch gives the crossings a
// normal to evaluate; the chainer's topology does not depend on it.
TinyPatch slope() {
    TinyPatch tiny;
    tiny.patch.degree_u = 1;
    tiny.patch.degree_v = 1;
    tiny.patch.control_points = {Vec4::from_point({0, 0, 0}, 1), Vec4::from_point({0, 10, 0}, 1),
                                 Vec4::from_point({10, 0, -1}, 1), Vec4::from_point({10, 10, -1}, 1)};
    return tiny;
}

// The corners of the 10 mm square, as on-plane crossings (one per side that
// traces them), linked round the square once per side.
LayerSamples square_ring(const TinyPatch& patch, int sides) {
    const Vec2 corners[4] = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    LayerSamples samples;
    for (int side = 0; side < sides; ++side) {
        const int first = static_cast<int>(samples.crossings.size());
        for (const Vec2& p : corners)
            samples.crossings.push_back(Crossing{p, &patch, p.x / 10, p.y / 10, 0, side, false, true});
        for (int k = 0; k < 4; ++k) samples.links.push_back(CrossingLink{first + k, first + (k + 1) % 4});
    }
    return samples;
}

TEST(ContourChains, RidgeTracedFromBothSidesIsNoContour) {
    const TinyPatch patch = slope();
    const LayerSamples samples = square_ring(patch, 2);
    ContourChainer chainer;
    std::vector<Vec2> degenerate;
    const std::vector<Contour> contours = chainer.build(samples, 0, 0.02, &degenerate);
    EXPECT_TRUE(contours.empty()) << contours.size() << " contour(s), the first of area "
                                  << (contours.empty() ? 0.0 : signed_area(contours.front().points));
    for (const Vec2 corner : {Vec2{0, 0}, Vec2{10, 0}, Vec2{10, 10}, Vec2{0, 10}}) {
        bool reported = false;
        for (const Vec2& p : degenerate) reported = reported || distance(p, corner) == 0;
        EXPECT_TRUE(reported) << "corner (" << corner.x << ", " << corner.y << ") as a degenerate point";
    }
}

TEST(ContourChains, RingTracedFromOneSideIsAClosedContour) {
    const TinyPatch patch = slope();
    const LayerSamples samples = square_ring(patch, 1);
    ContourChainer chainer;
    const std::vector<Contour> contours = chainer.build(samples, 0, 0.02);
    ASSERT_EQ(contours.size(), 1u);
    EXPECT_TRUE(contours.front().closed);
    EXPECT_EQ(contours.front().points.size(), 4u);
    EXPECT_DOUBLE_EQ(std::abs(signed_area(contours.front().points)), 100.0);
}

// A speck of a ring a few nanometres across, far out on the bed (what
// Clipper leaves where touching bodies meet): its area is ~1e-17 mm², not the
// ~7e-12 mm² of rounding that the plain shoelace sum gives at coordinates
// ~200 mm (which made such specks holes wider than the sliver width: AS1 at
// τ = 0.005 had seven), and a unit square there has area 1 to the last digits.
TEST(SignedArea, IsExactEnoughFarFromTheOrigin) {
    const std::vector<Vec2> speck{{237.83340378971732, 160.57191525859304},
                                  {237.83340379271732, 160.57191525659303},
                                  {237.83340379171733, 160.57191526059304}};
    EXPECT_LT(std::abs(signed_area(speck)), 1e-16);
    const std::vector<Vec2> square{{237.5, 160.5}, {238.5, 160.5}, {238.5, 161.5}, {237.5, 161.5}};
    EXPECT_NEAR(signed_area(square), 1.0, 1e-12);
}

}  // namespace
}  // namespace lamina
