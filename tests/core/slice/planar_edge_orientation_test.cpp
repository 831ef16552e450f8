// Contours along the edge where a face lying in the plane meets a face that
// is tangent to the plane there (a rounded top edge sliced exactly at the
// top): the crossings' outward normals point straight up, so their
// horizontal part — what orients a contour — is rounding noise; the side
// must come from the surface just below the plane (material_side.hpp).
// The solid: a ring about the z axis (hole radius 1.5, outer radius 4,
// height 3) whose outer top edge is rounded with radius 1, as four revolved
// faces: the bottom annulus, the outer wall with its quarter-round fillet,
// the flat top annulus (radii 1.5 to 3) and the hole's wall. Sliced at
// z = 3 its section is the top face: the annulus of radii 1.5 and 3 (the
// fillet meets the plane only along the circle of radius 3), planar. With
// the outer contour oriented like the hole's, the non-zero union filled the
// hole.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/model/model.hpp"
#include "core/nurbs/revolution.hpp"
#include "core/slice/layer_slicer.hpp"
#include "core/slice/patch_index.hpp"
#include "tests/core/slice/support/exact_sections.hpp"
#include "tests/core/slice/support/section_metrics.hpp"

namespace lamina {
namespace {

constexpr double kHole = 1.5, kOuter = 4, kHeight = 3, kFillet = 1;

RationalProfile line(Vec3 a, Vec3 b) { return {1, {0, 0, 1, 1}, {{a, 1}, {b, 1}}}; }

Face revolved(const RationalProfile& profile) {
    Face face;
    face.surface = make_revolution(profile, {0, 0, 0}, {0, 0, 1});
    return face;
}

// Profiles in the (radius, height) plane, each running so that the material
// is on its left (make_revolution: Su × Sv then points out of the solid).
Model rounded_ring() {
    const double w = std::sqrt(0.5);
    const RationalProfile wall_and_fillet{
        2,
        {0, 0, 0, 0.5, 0.5, 1, 1, 1},
        {{{kOuter, 0, 0}, 1},
         {{kOuter, 0, (kHeight - kFillet) / 2}, 1},
         {{kOuter, 0, kHeight - kFillet}, 1},
         {{kOuter, 0, kHeight}, w},
         {{kOuter - kFillet, 0, kHeight}, 1}}};
    Body body{"rounded_ring",
              {revolved(line({kHole, 0, 0}, {kOuter, 0, 0})), revolved(wall_and_fillet),
               revolved(line({kOuter - kFillet, 0, kHeight}, {kHole, 0, kHeight})),
               revolved(line({kHole, 0, kHeight}, {kHole, 0, 0}))}};
    Model model;
    model.bodies.push_back(std::move(body));
    return model;
}

std::string joined(const std::vector<std::string>& lines) {
    std::string out;
    for (const std::string& line : lines) out += "\n  " + line;
    return out;
}

TEST(PlanarEdgeOrientation, RoundedTopEdgeSlicedAtTheTopGivesTheTopAnnulus) {
    const SliceSettings settings{0.05, 0.2};
    const PatchIndex index = PatchIndex::build(rounded_ring(), settings);
    const Layer layer = slice_layer(index, kHeight, settings);
    testing::ExactSection exact;
    exact.z = kHeight;
    testing::ExactRegion top;
    top.outer = testing::ExactLoop::circle({0, 0}, kOuter - kFillet);
    top.holes.push_back({testing::ExactLoop::circle({0, 0}, kHole, true), std::nullopt, "the hole"});
    top.planar = true;
    top.description = "the top annulus";
    exact.regions.push_back(top);
    const std::vector<std::string> problems = testing::compare_layer(layer, exact, settings.tolerance_mm);
    EXPECT_TRUE(problems.empty()) << joined(problems);
}

// A hair below the top the fillet's circle lies just outside radius 3: the
// same annulus within τ, not planar. The orientation there comes from the
// crossings' own normals, tilted outwards.
TEST(PlanarEdgeOrientation, RoundedTopEdgeSlicedJustBelowTheTopGivesTheAnnulus) {
    const SliceSettings settings{0.05, 0.2};
    const PatchIndex index = PatchIndex::build(rounded_ring(), settings);
    const double z = kHeight - 1e-4;
    const Layer layer = slice_layer(index, z, settings);
    testing::ExactSection exact;
    exact.z = z;
    testing::ExactRegion ring;
    const double below = kFillet - 1e-4;
    ring.outer = testing::ExactLoop::circle({0, 0}, kOuter - kFillet + std::sqrt(kFillet * kFillet - below * below));
    ring.holes.push_back({testing::ExactLoop::circle({0, 0}, kHole, true), std::nullopt, "the hole"});
    ring.description = "the annulus";
    exact.regions.push_back(ring);
    const std::vector<std::string> problems = testing::compare_layer(layer, exact, settings.tolerance_mm);
    EXPECT_TRUE(problems.empty()) << joined(problems);
}

}  // namespace
}  // namespace lamina
