// Test support: every solid builder with non-trivial placement, paired with
// the exact analytic description of the solid it should make (distance of a
// point from each face's analytic surface, the analytic outward normal, an
// inside test and the volume). Shared by the builder, transform, knot
// insertion and decomposition tests.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/model/model.hpp"

namespace lamina::test {

struct SolidCase {
    std::string label;
    Body body;
    double size = 1;    // characteristic length (tolerances are relative to it)
    double volume = 0;  // exact enclosed volume
    // How far p lies from face `face`'s analytic surface (including its extent):
    // zero on it.
    std::function<double(int face, Vec3 p)> off_shape;
    // The analytic outward unit normal of face `face` at a point p on it.
    std::function<Vec3(int face, Vec3 p)> outward;
    // Whether p is strictly inside the material.
    std::function<bool(Vec3 p)> inside;
};

// Sphere, torus, cone, three cylinders (along x, a skew axis, −z), box,
// stepped block, hollow sphere.
std::vector<SolidCase> builder_cases();

// Analytic descriptions that other tests reuse with their own placements.
SolidCase sphere_case(Vec3 center, double radius);
SolidCase cylinder_case(Vec3 axis_start, Vec3 axis_end, double radius);

}  // namespace lamina::test
