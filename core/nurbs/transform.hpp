// Rigid motions and uniform scaling of bodies and models, applied to the
// control points (NURBS are invariant under affine maps of the control points,
// weights unchanged), so the results stay exact. Orientation flags are kept:
// these maps preserve handedness. Pure functions; any thread.
#pragma once

#include "core/geometry/vec.hpp"
#include "core/model/model.hpp"

namespace lamina {

Body translated(Body body, Vec3 offset);
// Rotation by angle_radians about the axis through `about` along `axis`
// (right-hand rule). Throws InputError for a zero axis.
Body rotated(Body body, Vec3 axis, double angle_radians, Vec3 about = {});
// Uniform scaling about `about`. Throws InputError unless factor > 0.
Body scaled(Body body, double factor, Vec3 about = {});

Model translated(Model model, Vec3 offset);
Model rotated(Model model, Vec3 axis, double angle_radians, Vec3 about = {});
Model scaled(Model model, double factor, Vec3 about = {});

}  // namespace lamina
