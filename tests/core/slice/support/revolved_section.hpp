// The exact section of a solid of revolution tilted about the world y axis,
// from its meridian alone. The solid is the region a closed meridian curve in
// the (ρ, ζ) half-plane sweeps about the local z axis; it is rotated by `tilt`
// about the y axis through the origin (right-hand rule) and then moved by
// `offset`. A horizontal plane Z = z meets the local frame in a plane that
// contains the y direction, so each meridian point (ρ, ζ) fixes the plane's
// local x and gives the two section points y = ±√(ρ² − x²) when ρ ≥ |x|: the
// section's curves are the meridian's arcs where g = ρ² − x² ≥ 0, each traced
// out along y = +√g and back along y = −√g. An arc where g only touches 0 is a
// point touch, one where g vanishes identically a line touch (a ruling in the
// plane), a zero of g inside an arc a pinch where two loops meet at a point.
// Covers any tilt of a sphere, cylinder, cone or torus — elliptic, parabolic
// and spiric sections included — without knowing which conic or quartic it is.
#pragma once

#include <vector>

#include "core/geometry/vec.hpp"
#include "tests/core/slice/support/exact_sections.hpp"

namespace lamina::testing {

struct MeridianEdge {
    CurvePiece curve;      // in (ρ, ζ): x = ρ, y = ζ
    bool on_axis = false;  // a piece of the axis, where the revolution closes: no surface
};

struct RevolvedSolid {
    std::vector<MeridianEdge> meridian;  // the closed boundary of the meridian region, end to end
    double tilt = 0;                     // radians about the world y axis; sin(tilt) must not be 0
    Vec3 offset;
    double z_min = 0, z_max = 0;         // the placed solid's extent (touches of the planes beyond it)
};

// Whether the world point p is inside the solid (the meridian sampled: for
// deciding on which side of a touch the material is, not for geometry).
bool contains(const RevolvedSolid& solid, Vec3 p);

// The exact section at world height z: regions from the sampled curves (chord
// error below 1e-5 mm), touches, and the tolerated touches of the planes
// just outside [z_min, z_max].
ExactSection revolved_section(const RevolvedSolid& solid, double z);

}  // namespace lamina::testing
