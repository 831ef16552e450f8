// Test support: implicit solids and surface checks (see solid_distance.hpp).
#include "tests/core/model/support/solid_distance.hpp"

#include <algorithm>
#include <cmath>

#include "core/nurbs/knot_vector.hpp"
#include "core/nurbs/surface_eval.hpp"

namespace lamina::test {

ImplicitSolid sphere_solid(Vec3 center, double radius) {
    return [=](Vec3 p) { return distance(p, center) - radius; };
}

ImplicitSolid shell_solid(Vec3 center, double outer_radius, double inner_radius) {
    return [=](Vec3 p) {
        const double d = distance(p, center);
        return std::max(d - outer_radius, inner_radius - d);
    };
}

ImplicitSolid torus_solid(Vec3 center, double major_radius, double minor_radius) {
    return [=](Vec3 p) {
        const Vec3 q = p - center;
        return std::hypot(std::hypot(q.x, q.y) - major_radius, q.z) - minor_radius;
    };
}

ImplicitSolid cone_solid(Vec3 base_center, double base_radius, double height) {
    const double slant = std::hypot(base_radius, height);
    return [=](Vec3 p) {
        const Vec3 q = p - base_center;
        // Distance to the lateral surface's plane through the axis, signed.
        const double lateral =
            (std::hypot(q.x, q.y) - base_radius * (1 - q.z / height)) * height / slant;
        return std::max({lateral, -q.z, q.z - height});
    };
}

ImplicitSolid cylinder_x_solid(double x0, double x1, double y, double z, double radius) {
    return [=](Vec3 p) {
        return std::max({std::hypot(p.y - y, p.z - z) - radius, x0 - p.x, p.x - x1});
    };
}

ImplicitSolid box_solid(Vec3 min, Vec3 max) {
    return [=](Vec3 p) {
        return std::max(
            {min.x - p.x, p.x - max.x, min.y - p.y, p.y - max.y, min.z - p.z, p.z - max.z});
    };
}

ImplicitSolid union_solid(ImplicitSolid a, ImplicitSolid b) {
    return [a = std::move(a), b = std::move(b)](Vec3 p) { return std::min(a(p), b(p)); };
}

SurfaceCheck check_body_on_solid(const Body& body, const ImplicitSolid& solid, double epsilon) {
    constexpr int n = 12;
    SurfaceCheck check;
    for (std::size_t f = 0; f < body.faces.size(); ++f) {
        const Face& face = body.faces[f];
        const NurbsSurface& s = face.surface;
        for (int i = 0; i < n; ++i) {
            for (int j = 0; j < n; ++j) {
                const double u = s.u_min() + (s.u_max() - s.u_min()) * (i + 0.5) / n;
                const double v = s.v_min() + (s.v_max() - s.v_min()) * (j + 0.5) / n;
                const Vec3 p = evaluate_point(s, u, v);
                Vec3 normal = unit_normal(s, u, v);
                if (face.reversed) normal = -normal;
                ++check.samples;
                check.max_residual = std::max(check.max_residual, std::fabs(solid(p)));
                if (!(solid(p + normal * epsilon) > 0 && solid(p - normal * epsilon) < 0)) {
                    if (check.wrong_normals++ == 0) {
                        check.first_wrong = "face " + std::to_string(f) + " at (u, v) = (" +
                                            std::to_string(u) + ", " + std::to_string(v) + ")";
                    }
                }
            }
        }
    }
    return check;
}

namespace {
std::vector<double> sample_parameters(const std::vector<double>& knots, int degree, int count) {
    const std::vector<double> breaks = distinct_knots(knots, degree, count);
    std::vector<double> values;
    for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
        for (int m = 0; m < 8; ++m)
            values.push_back(breaks[k] + (breaks[k + 1] - breaks[k]) * m / 8);
    }
    values.push_back(breaks.back());
    return values;
}
}  // namespace

Box3 sampled_bounds(const Body& body) {
    Box3 box;
    for (const Face& face : body.faces) {
        const NurbsSurface& s = face.surface;
        for (double u : sample_parameters(s.knots_u, s.degree_u, s.rows)) {
            for (double v : sample_parameters(s.knots_v, s.degree_v, s.cols))
                box.add(evaluate_point(s, u, v));
        }
    }
    return box;
}

}  // namespace lamina::test
