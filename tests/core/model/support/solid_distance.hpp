// Test support: the exact solids the example and shared models describe, as
// implicit functions (negative inside, zero on the surface, positive outside),
// and checks that a body's faces lie on such a solid's boundary with their
// outward normals pointing out of it.
#pragma once

#include <functional>
#include <string>

#include "core/geometry/box.hpp"
#include "core/model/model.hpp"

namespace lamina::test {

using ImplicitSolid = std::function<double(Vec3)>;

ImplicitSolid sphere_solid(Vec3 center, double radius);
ImplicitSolid shell_solid(Vec3 center, double outer_radius, double inner_radius);
ImplicitSolid torus_solid(Vec3 center, double major_radius, double minor_radius);  // axis z
ImplicitSolid cone_solid(Vec3 base_center, double base_radius, double height);     // apex up
ImplicitSolid cylinder_x_solid(double x0, double x1, double y, double z, double radius);
ImplicitSolid box_solid(Vec3 min, Vec3 max);
ImplicitSolid union_solid(ImplicitSolid a, ImplicitSolid b);

struct SurfaceCheck {
    double max_residual = 0;  // largest |f(p)| over the samples
    int samples = 0;
    int wrong_normals = 0;    // samples where f(p + εn) <= 0 or f(p − εn) >= 0
    std::string first_wrong;  // where the first wrong normal was found
};

// Samples every face on an n × n grid of interior parameters; n = 12.
SurfaceCheck check_body_on_solid(const Body& body, const ImplicitSolid& solid, double epsilon);

// The box of points sampled on every face, each knot span cut into 8, the
// knots themselves included (where the extremes of the example solids are).
Box3 sampled_bounds(const Body& body);

}  // namespace lamina::test
