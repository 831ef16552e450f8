// The model every importer produces and the slicer consumes:
// Model → Body (a closed solid; bodies may overlap, the solid is their union)
// → Face (a NURBS surface, optional trim loops in its (u, v) domain, and
// whether its outward normal is Su × Sv or the opposite).
#pragma once

#include <string>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/nurbs/surface.hpp"

namespace lamina {

// A closed loop in a face's (u, v) domain, the last point not repeating the first.
using TrimLoop = std::vector<Vec2>;

struct Face {
    NurbsSurface surface;
    // Empty: the whole domain. Otherwise the first loop is the outer one
    // (counter-clockwise), the rest holes (clockwise).
    std::vector<TrimLoop> trim;
    bool reversed = false;  // true: the outward normal is −(Su × Sv)
};

struct Body {
    std::string name;
    std::vector<Face> faces;
};

struct Model {
    std::string units = "mm";
    std::vector<Body> bodies;
};

}  // namespace lamina
