// End-to-end tests of the layer slicer on the builders' exact solids: each
// compares with the analytic section (circle radii, areas, touch points).
#include "core/slice/layer_slicer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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

TEST(LayerSlicer, TorusOnTheBedIsACurveTouchNotARegion) {
    Layer layer = slice(model_of({make_torus({0, 0, 5}, 20, 5)}), 0, 0.02).layer;
    EXPECT_TRUE(layer.regions.empty());
    ASSERT_EQ(layer.touches.size(), 1u);
    EXPECT_EQ(layer.touches[0].type, TouchType::curve);
    EXPECT_EQ(layer.touches[0].side, MaterialSide::above);
    for (const Vec2& p : layer.touches[0].points) EXPECT_NEAR(norm(p), 20, 0.02);
}

TEST(LayerSlicer, TorusAtItsWaistIsAnAnnulusWithAClockwiseHole) {
    Layer layer = slice(model_of({make_torus({0, 0, 5}, 20, 5)}), 5, 0.02).layer;
    ASSERT_EQ(layer.regions.size(), 1u);
    ASSERT_EQ(layer.regions[0].holes.size(), 1u);
    EXPECT_LT(radial_error(layer.regions[0].outer, {0, 0}, 25), 0.02);
    EXPECT_LT(radial_error(layer.regions[0].holes[0], {0, 0}, 15), 0.02);
    EXPECT_LT(ring_area(layer.regions[0].holes[0]), 0);
}

TEST(LayerSlicer, CylinderOnItsSideTouchesTheBedAlongALine) {
    Layer layer = slice(model_of({make_cylinder({-30, 0, 10}, {30, 0, 10}, 10)}), 0, 0.02).layer;
    EXPECT_TRUE(layer.regions.empty());
    ASSERT_EQ(layer.touches.size(), 1u);
    EXPECT_EQ(layer.touches[0].type, TouchType::line);
    EXPECT_EQ(layer.touches[0].side, MaterialSide::above);
    ASSERT_EQ(layer.touches[0].points.size(), 2u);
    double x0 = std::min(layer.touches[0].points[0].x, layer.touches[0].points[1].x);
    double x1 = std::max(layer.touches[0].points[0].x, layer.touches[0].points[1].x);
    EXPECT_NEAR(x0, -30, 0.02);
    EXPECT_NEAR(x1, 30, 0.02);
}

TEST(LayerSlicer, BoxTopFaceInThePlaneIsAPlanarRegion) {
    Layer layer = slice(model_of({make_box({-20, -15, 0}, {20, 15, 20})}), 20, 0.1).layer;
    ASSERT_EQ(layer.regions.size(), 1u);
    EXPECT_TRUE(layer.regions[0].planar);
    EXPECT_NEAR(ring_area(layer.regions[0].outer), 40 * 30, 1e-6);
    EXPECT_TRUE(layer.touches.empty());
    Layer above = slice(model_of({make_box({-20, -15, 0}, {20, 15, 20})}), 20 + 1e-3, 0.1).layer;
    EXPECT_TRUE(above.regions.empty());
}

TEST(LayerSlicer, ATrimmedPlaneInThePlaneGivesItsTrimmedPlanarRegionWithItsHoles) {
    // The box's top face alone, trimmed to an annulus in its (u, v) domain (as STEP
    // gives planes: a square surface, the face's edges as trim loops): the
    // square's border lies wholly outside the trim. Its disc of radius 0.3 of
    // the domain is an ellipse with semi-axes 12 and 9 mm on the 40 × 30 mm
    // top, its hole of radius 0.1 one of 4 and 3 mm.
    Body box = make_box({-20, -15, 0}, {20, 15, 20});
    Face* top = nullptr;
    for (Face& face : box.faces) {
        bool flat = true;
        for (const WeightedPoint& p : face.surface.control_points) flat = flat && p.point.z == 20;
        if (flat) top = &face;
    }
    ASSERT_NE(top, nullptr);
    const NurbsSurface& s = top->surface;
    auto loop = [&](double radius, bool counter_clockwise) {
        TrimLoop l;
        for (int k = 0; k < 400; ++k) {
            const double a = 2 * std::numbers::pi * k / 400 * (counter_clockwise ? 1 : -1);
            l.push_back({s.u_min() + (s.u_max() - s.u_min()) * (0.5 + radius * std::cos(a)),
                         s.v_min() + (s.v_max() - s.v_min()) * (0.5 + radius * std::sin(a))});
        }
        return l;
    };
    top->trim = {loop(0.3, true), loop(0.1, false)};
    const Body face_alone{"annulus", {*top}};  // no walls: only the face in the plane
    const Layer layer = slice(model_of({face_alone}), 20, 0.02).layer;
    ASSERT_EQ(layer.regions.size(), 1u);
    EXPECT_TRUE(layer.regions[0].planar);
    EXPECT_NEAR(std::abs(ring_area(layer.regions[0].outer)), std::numbers::pi * 12 * 9, 0.02 * 2 * std::numbers::pi * 12);
    ASSERT_EQ(layer.regions[0].holes.size(), 1u);
    EXPECT_NEAR(std::abs(ring_area(layer.regions[0].holes[0])), std::numbers::pi * 4 * 3, 0.02 * 2 * std::numbers::pi * 4);
}

TEST(LayerSlicer, HollowSphereGivesARegionWithAHole) {
    Layer layer = slice(model_of({make_hollow_sphere({0, 0, 20}, 20, 15)}), 20, 0.02).layer;
    ASSERT_EQ(layer.regions.size(), 1u);
    ASSERT_EQ(layer.regions[0].holes.size(), 1u);
    EXPECT_LT(radial_error(layer.regions[0].holes[0], {0, 0}, 15), 0.02);
}

TEST(LayerSlicer, OverlappingBodiesMergeAndTouchingBoxesMerge) {
    Layer spheres = slice(model_of({make_sphere({-10, 0, 15}, 15, "a"), make_sphere({10, 0, 15}, 15, "b")}),
                          15, 0.02).layer;
    EXPECT_EQ(spheres.regions.size(), 1u);
    Layer boxes = slice(model_of({make_box({0, 0, 0}, {10, 10, 10}, "a"), make_box({10, 0, 0}, {20, 10, 10}, "b")}),
                        5, 0.1).layer;
    ASSERT_EQ(boxes.regions.size(), 1u);
    EXPECT_NEAR(ring_area(boxes.regions[0].outer), 200, 1e-6);
}

TEST(LayerSlicer, TwoSpheresJustBelowTheirTangencyStayTwoLoops) {
    double tangency = 15 - std::sqrt(125.0);
    Layer layer = slice(model_of({make_sphere({-10, 0, 15}, 15, "a"), make_sphere({10, 0, 15}, 15, "b")}),
                        tangency - 1e-3, 0.02).layer;
    EXPECT_EQ(layer.regions.size(), 2u);
}

TEST(LayerSlicer, AnOpenBodyGivesAnOpenContourAndAWarningNamingItNeverACrash) {
    Body box = make_box({-20, -15, 0}, {20, 15, 20}, "leaky");
    // Drop the wall at x = 20: the box is no longer closed.
    std::erase_if(box.faces, [](const Face& face) {
        return std::all_of(face.surface.control_points.begin(), face.surface.control_points.end(),
                           [](const WeightedPoint& p) { return std::abs(p.point.x - 20) < 1e-12; });
    });
    ASSERT_EQ(box.faces.size(), 5u);
    Layer layer = slice(model_of({box}), 10, 0.1).layer;
    ASSERT_EQ(layer.warnings.size(), 1u);
    EXPECT_NE(layer.warnings[0].find("'leaky'"), std::string::npos);
    EXPECT_NE(layer.warnings[0].find("z=10"), std::string::npos);
    bool open_curve = std::any_of(layer.curves.begin(), layer.curves.end(),
                                  [](const ContourCurve& c) { return !c.closed; });
    EXPECT_TRUE(open_curve);
}

TEST(LayerSlicer, LayerHeightsAreTheMiddlesOfTheLayers) {
    Box3 bounds;
    bounds.add(Vec3{0, 0, 0});
    bounds.add(Vec3{1, 1, 1});
    std::vector<double> heights = layer_heights(bounds, SliceSettings{0.02, 0.25});
    ASSERT_EQ(heights.size(), 4u);
    EXPECT_DOUBLE_EQ(heights[0], 0.125);
    EXPECT_DOUBLE_EQ(heights[3], 0.875);
}

TEST(LayerSlicer, DiagnosticsNameTheCellsOfASparseGrid) {
    Sliced sliced = slice(model_of({make_sphere({0, 0, 20}, 20)}), 10, 0.1);
    EXPECT_DOUBLE_EQ(sliced.diagnostics.cell_size, 0.1);
    EXPECT_GT(sliced.diagnostics.sample_count, 0u);
    EXPECT_GT(sliced.diagnostics.active_patch_count, 0u);
    // Proportional to the contour, not the disc: far fewer cells than the disc's area / τ².
    EXPECT_LT(sliced.diagnostics.cells.size(), 0.2 * kPi * 300 / 0.01);
    bool boundary = std::any_of(sliced.diagnostics.cells.begin(), sliced.diagnostics.cells.end(),
                                [](const CellView& c) { return c.state == CellState::boundary; });
    EXPECT_TRUE(boundary);
}

}  // namespace
}  // namespace lamina
