// A point on a surface together with its first partial derivatives: what
// evaluation of a NURBS surface or a Bezier patch returns. Plain value.
#pragma once

#include "core/geometry/vec.hpp"

namespace lamina {

struct SurfacePoint {
    Vec3 point;
    Vec3 du;  // ∂S/∂u (or ∂/∂s for a Bezier patch's local parameter)
    Vec3 dv;  // ∂S/∂v (or ∂/∂t)
};

}  // namespace lamina
