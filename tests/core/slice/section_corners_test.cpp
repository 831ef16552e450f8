// Sections with sharp corners (two faces meeting) come out as their exact
// polygons: the box, the stepped part (as two bodies and as one), the
// cylinder lying on its side between its caps, each in place and rotated
// about z, and the boxes lying on an edge and standing on a vertex, at
// τ = 0.005, 0.02 and 0.1. Every corner is a vertex of the layer's ring
// within 1e-9 mm, the ring has no other vertex (nothing rounds or overshoots
// a corner: a uniform cubic through the corner point did, by up to 0.0034 mm
// on the box at z = 5, τ = 0.02, with 12 vertices), and the area is exact.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/geometry/ring_area.hpp"
#include "core/slice/layer_slicer.hpp"
#include "core/slice/patch_index.hpp"
#include "tests/core/slice/support/exact_sections.hpp"
#include "tests/core/slice/support/test_solids.hpp"
#include "tests/core/slice/support/tilted_solids.hpp"

namespace lamina::testing {
namespace {

constexpr double kLayerHeight = 0.2;
constexpr double kTolerances[] = {0.005, 0.02, 0.1};

Layer slice(const Model& model, double z, double tolerance) {
    const SliceSettings settings{tolerance, kLayerHeight};
    return slice_layer(PatchIndex::build(model, settings), z, settings);
}

// The exact polygon's vertices, in order: the ends of its segments.
std::vector<Vec2> polygon_corners(const ExactLoop& loop) {
    std::vector<Vec2> corners;
    for (const CurvePiece& piece : loop.pieces) {
        EXPECT_FALSE(piece.is_arc);
        corners.push_back(piece.a);
    }
    return corners;
}

// The layer is one region without holes whose outer ring is the polygon:
// as many vertices, each within 1e-9 of one of its corners, the same area.
void expect_polygon(const Layer& layer, const ExactSection& exact, const std::string& where) {
    ASSERT_EQ(exact.regions.size(), 1u) << where;
    ASSERT_EQ(layer.regions.size(), 1u) << where;
    EXPECT_TRUE(layer.regions[0].holes.empty()) << where;
    const Ring& ring = layer.regions[0].outer;
    const std::vector<Vec2> corners = polygon_corners(exact.regions[0].outer);
    ASSERT_EQ(ring.size(), corners.size()) << where;
    for (const Vec2& corner : corners) {
        double nearest = 1e300;
        for (const Vec2& p : ring) nearest = std::min(nearest, distance(p, corner));
        EXPECT_LT(nearest, 1e-9) << where << ": corner (" << corner.x << ", " << corner.y << ")";
    }
    EXPECT_NEAR(signed_area(ring), exact.regions[0].area(), 1e-6) << where;
}

struct Placed {
    SolidKind solid;
    double z;  // in the solid's frame
};

TEST(SectionCorners, BoxStepsAndCylinderBetweenItsCapsAreTheirExactPolygons) {
    const Placed cases[] = {
        {SolidKind::box, 5},      {SolidKind::box, 9.1},   {SolidKind::box, 0.3},
        {SolidKind::stepped_two_bodies, 5}, {SolidKind::stepped_two_bodies, 15.3},
        {SolidKind::stepped_one_body, 5},   {SolidKind::stepped_one_body, 14.5},
        {SolidKind::cylinder, 10.1},        {SolidKind::cylinder, 17.3}};
    const Placement placements[] = {{}, {0.6, {7.25, -3.5, 2.75}}, {2.2137, {0, 0, 0}}};
    for (const Placement& placement : placements) {
        for (const Placed& c : cases) {
            const Model model = solid_model(c.solid, placement);
            const double z = c.z + placement.offset.z;
            const ExactSection exact = exact_section(c.solid, z, placement);
            for (double tolerance : kTolerances)
                expect_polygon(slice(model, z, tolerance), exact,
                               solid_name(c.solid) + " " + placement.describe() + " z=" + std::to_string(z) +
                                   " τ=" + std::to_string(tolerance));
        }
    }
}

TEST(SectionCorners, TiltedBoxesAreTheirExactPolygons) {
    for (TiltedKind solid : {TiltedKind::box_on_edge, TiltedKind::box_on_vertex}) {
        const Model model = tilted_model(solid);
        for (double z : tilted_ordinary_heights(solid)) {
            const ExactSection exact = tilted_section(solid, z);
            for (double tolerance : kTolerances)
                expect_polygon(slice(model, z, tolerance), exact,
                               tilted_name(solid) + " z=" + std::to_string(z) + " τ=" + std::to_string(tolerance));
        }
    }
}

}  // namespace
}  // namespace lamina::testing
