// End-to-end tests of the layer slicer on the builders' exact solids: each
// compares with the analytic section (circle radii, areas, touch points).
#include "core/slice/layer_slicer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/nurbs/builders.hpp"
#include "core/slice/contour_chains.hpp"

namespace lamina {
namespace {

constexpr double kPi = std::numbers::pi;

Model model_of(std::vector<Body> bodies) {
    Model model;
    model.bodies = std::move(bodies);
    return model;
}

double ring_area(const Ring& ring) { return signed_area(ring); }

// Largest |distance to (cx, cy) − r| over the ring's vertices.
double radial_error(const Ring& ring, Vec2 centre, double radius) {
    double worst = 0;
    for (const Vec2& p : ring) worst = std::max(worst, std::abs(distance(p, centre) - radius));
    return worst;
}

struct Sliced {
    Layer layer;
    SliceDiagnostics diagnostics;
};

Sliced slice(const Model& model, double z, double tau) {
    SliceSettings settings{tau, 0.2};
    PatchIndex index = PatchIndex::build(model, settings);
    Sliced result;
    result.layer = slice_layer(index, z, settings, &result.diagnostics);
    return result;
}

TEST(LayerSlicer, SphereAtOrdinaryHeightIsOneCircleOfTheExactRadius) {
    Model model = model_of({make_sphere({0, 0, 20}, 20)});
    for (double tau : {0.1, 0.02}) {
        Layer layer = slice(model, 10, tau).layer;
        ASSERT_EQ(layer.regions.size(), 1u) << "tau " << tau;
        EXPECT_TRUE(layer.regions[0].holes.empty());
        EXPECT_TRUE(layer.touches.empty());
        double radius = std::sqrt(400.0 - 100.0);
        EXPECT_LT(radial_error(layer.regions[0].outer, {0, 0}, radius), tau);
        EXPECT_GT(ring_area(layer.regions[0].outer), 0) << "outer ring counter-clockwise";
        EXPECT_NEAR(ring_area(layer.regions[0].outer), kPi * radius * radius,
                    2 * kPi * radius * tau);
        EXPECT_FALSE(layer.regions[0].planar);
        EXPECT_TRUE(layer.warnings.empty());
    }
}

TEST(LayerSlicer, SphereExactlyAtTheTopPoleIsAPointTouchWithMaterialBelow) {
    Layer layer = slice(model_of({make_sphere({0, 0, 20}, 20)}), 40, 0.02).layer;
    EXPECT_TRUE(layer.regions.empty());
    ASSERT_EQ(layer.touches.size(), 1u);
    EXPECT_EQ(layer.touches[0].type, TouchType::point);
    EXPECT_EQ(layer.touches[0].side, MaterialSide::below);
    ASSERT_EQ(layer.touches[0].points.size(), 1u);
    EXPECT_LT(norm(layer.touches[0].points[0]), 0.02);
}

TEST(LayerSlicer, SphereExactlyAtTheBottomPoleIsAPointTouchWithMaterialAbove) {
    Layer layer = slice(model_of({make_sphere({0, 0, 20}, 20)}), 0, 0.02).layer;
    EXPECT_TRUE(layer.regions.empty());
    ASSERT_EQ(layer.touches.size(), 1u);
    EXPECT_EQ(layer.touches[0].type, TouchType::point);
    EXPECT_EQ(layer.touches[0].side, MaterialSide::above);
}

TEST(LayerSlicer, SphereJustAboveTheBottomPoleIsASmallRealDisc) {
    for (double tau : {0.1, 0.02, 0.005}) {
        Layer layer = slice(model_of({make_sphere({0, 0, 20}, 20)}), 1e-3, tau).layer;
        ASSERT_EQ(layer.regions.size(), 1u) << "tau " << tau;
        EXPECT_TRUE(layer.touches.empty());
        double radius = std::sqrt(2 * 20 * 1e-3 - 1e-6);
        EXPECT_LT(radial_error(layer.regions[0].outer, {0, 0}, radius), tau);
    }
}

TEST(LayerSlicer, SphereJustOutsideItsPolesIsEmpty) {
    Model model = model_of({make_sphere({0, 0, 20}, 20)});
    for (double z : {-1e-3, 40 + 1e-3}) {
        Layer layer = slice(model, z, 0.02).layer;
        EXPECT_TRUE(layer.regions.empty()) << z;
        EXPECT_TRUE(layer.touches.empty()) << z;
    }
}

}  // namespace
}  // namespace lamina
