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

#include "core/geometry/vec.hpp"
#include "core/model/model.hpp"
#include "core/nurbs/revolution.hpp"
#include "core/nurbs/surface.hpp"

namespace lamina {

// Sphere, poles on the z axis (one face, two degenerate pole rows; v runs
// from the south pole to the north pole).
Body make_sphere(Vec3 center, double radius, std::string name = "sphere");
// Torus with axis z: major radius to the tube's centre circle, minor radius of the tube.
Body make_torus(Vec3 center, double major_radius, double minor_radius, std::string name = "torus");
// Cone, apex up at base_center + (0, 0, height). Faces: lateral (v from the
// base rim to the apex), base disk.
Body make_cone(Vec3 base_center, double base_radius, double height, std::string name = "cone");
// Cylinder along any axis. Faces: wall (v from axis_start to axis_end), the
// cap disk at axis_start, the cap disk at axis_end.
Body make_cylinder(Vec3 axis_start, Vec3 axis_end, double radius, std::string name = "cylinder");
// Axis-aligned box: six bilinear faces, in the order −z, +z, −x, +x, −y, +y.
Body make_box(Vec3 min, Vec3 max, std::string name = "box");
// ONE closed body: a base block [base_min, base_min + base_size] with a block
// of top_size (smaller in x and y) centred on its top. The base's top face is
// split into four rectangles around the upper block's footprint. Faces: the
// base's bottom and four sides (−x, +x, −y, +y), the four step rectangles,
// the upper block's top and four sides (14 bilinear faces).
Body make_stepped_block(Vec3 base_min, Vec3 base_size, Vec3 top_size, std::string name = "stepped");
// A spherical shell. Faces: the outer sphere (facing out), the inner sphere
// (reversed: its outward normal points towards the centre, into the void).
Body make_hollow_sphere(Vec3 center, double outer_radius, double inner_radius,
                        std::string name = "hollow_sphere");

}  // namespace lamina
