// Tessellation of a model's faces into triangles within a chord tolerance:
// the conventional route that triangle slicers take, used to write STL files
// of Lamina's models and as the baseline the point-based slicer is compared
// with. Each face gets a uniform grid in its (u, v) domain, refined until the
// surface is within the tolerance of every grid cell's bilinear interpolant;
// for a trimmed face, triangles whose centre lies outside the trim are left
// out. Pure computation.
#pragma once

#include <vector>

#include "core/geometry/triangle.hpp"
#include "core/model/model.hpp"

namespace lamina {

struct Tessellation {
    std::vector<Triangle> triangles;  // outward winding (counter-clockwise seen from outside)
    std::vector<int> body_of_triangle;
};

Tessellation tessellate(const Model& model, double chord_tolerance_mm);
Tessellation tessellate(const Body& body, double chord_tolerance_mm);

}  // namespace lamina
