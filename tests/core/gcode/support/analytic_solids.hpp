// Exact plane sections of the example solids (MODELS/PEERS shapes), written
// for the tests independently of the slicer: for a height z, the regions as
// finely discretised circles, rectangles and their unions, and the exact
// signed distance to the section (negative inside), so a test can check any
// point against the true region without trusting a polygon.
#pragma once

#include <string>
#include <vector>

#include "core/geometry/box.hpp"
#include "core/slice/layer.hpp"

namespace lamina::testing {

enum class Solid { sphere, cone, torus, cylinder, box, stepped, two_spheres, hollow_sphere };

std::vector<Solid> all_solids();
std::string name_of(Solid solid);
Box3 bounds_of(Solid solid);

// The section at height z (model coordinates) as a Layer: regions
// counter-clockwise with clockwise holes, no touches.
Layer section(Solid solid, double z);

// Signed distance from p to the section at z: < 0 inside, > 0 outside.
double signed_distance(Solid solid, double z, Vec2 p);

// Radius of the largest disc inside the section (0 when empty).
double inscribed_radius(Solid solid, double z);

}  // namespace lamina::testing
