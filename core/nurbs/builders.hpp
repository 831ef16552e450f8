// Exact rational NURBS builders for the solids every test needs (The NURBS
// Book: 9-point quadratic circle with weights 1 and √2/2; surface of
// revolution A8.1). Every face is oriented with `reversed` so that its
// outward normal (Su × Sv, or its opposite when reversed) points out of the
// solid — for a void (the inner face of a hollow sphere) out of the material,
// i.e. towards the void's centre. Revolved faces: u runs around the axis
// (counter-clockwise seen from the axis' tip), v along the profile.
// Pure functions; any thread. Bad dimensions throw InputError naming the field.
#pragma once

#include <string>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/model/model.hpp"
#include "core/nurbs/surface.hpp"

namespace lamina {

// A rational B-spline curve in the half-plane containing the axis: point.x is
// the distance from the axis (>= 0), point.z the position along it; point.y
// is ignored. knots.size() == points.size() + degree + 1, clamped.
struct RationalProfile {
    int degree = 1;
    std::vector<double> knots;
    std::vector<WeightedPoint> points;
};

// The full revolution of `profile` about the axis through axis_origin along
// axis_direction (need not be unit). u in [0,1] goes once round the axis
// (degree 2, 9 control points, knots 0,0,0,¼,¼,½,½,¾,¾,1,1,1), v follows
// the profile's own knots. Su × Sv points to the right of the profile's
// direction of travel: for a profile running from the axis' start upwards at
// positive radius, that is away from the axis.
NurbsSurface make_revolution(const RationalProfile& profile, Vec3 axis_origin,
                             Vec3 axis_direction);

// Sphere, poles on the z axis (one face, two degenerate pole rows).
Body make_sphere(Vec3 center, double radius, std::string name = "sphere");
// Torus with axis z: major radius to the tube's centre circle, minor radius of the tube.
Body make_torus(Vec3 center, double major_radius, double minor_radius,
                std::string name = "torus");
// Cone, apex up at base_center + (0, 0, height), with its base disk.
Body make_cone(Vec3 base_center, double base_radius, double height, std::string name = "cone");
// Cylinder along any axis (wall + two cap disks).
Body make_cylinder(Vec3 axis_start, Vec3 axis_end, double radius,
                   std::string name = "cylinder");
// Axis-aligned box: six bilinear faces.
Body make_box(Vec3 min, Vec3 max, std::string name = "box");
// ONE closed body: a base block [base_min, base_min + base_size] with a block
// of top_size (smaller in x and y) centred on its top. The base's top face is
// split into four rectangles around the upper block's footprint.
Body make_stepped_block(Vec3 base_min, Vec3 base_size, Vec3 top_size,
                        std::string name = "stepped");
// A spherical shell: outer sphere facing out, inner sphere facing the centre.
Body make_hollow_sphere(Vec3 center, double outer_radius, double inner_radius,
                        std::string name = "hollow_sphere");

// A flat disk of `radius` centred at `center` in the plane perpendicular to
// `normal`, its Su × Sv pointing along `normal` (degree 2 × 1, u round the rim,
// v from the centre outwards; the centre row is degenerate).
NurbsSurface make_disk(Vec3 center, Vec3 normal, double radius);

}  // namespace lamina
