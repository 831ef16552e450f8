// A triangle in space: what STL files hold and what the tessellator makes.
// Counter-clockwise seen from outside when it bounds a solid.
#pragma once

#include "core/geometry/vec.hpp"

namespace lamina {

struct Triangle {
    Vec3 a, b, c;
};

}  // namespace lamina
