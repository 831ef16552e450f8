// Uniform-grid tessellation within a chord tolerance (see tessellation.hpp).
#include "core/mesh/tessellation.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/slice/trim_region.hpp"
#include "core/nurbs/surface_eval.hpp"

namespace lamina {
namespace {

constexpr int kMaxCellsPerDirection = 4096;

struct Grid {
    int nu, nv;
};

// Largest distance between the surface and the bilinear interpolant of a
// cell's corners, probed at the cell's centre and edge midpoints.
double grid_error(const NurbsSurface& s, Grid g) {
    const double u0 = s.u_min(), v0 = s.v_min();
    const double du = (s.u_max() - u0) / g.nu, dv = (s.v_max() - v0) / g.nv;
    double worst = 0;
    for (int i = 0; i < g.nu; ++i) {
        for (int j = 0; j < g.nv; ++j) {
            const double ua = u0 + i * du, va = v0 + j * dv;
            const Vec3 p00 = evaluate_point(s, ua, va), p10 = evaluate_point(s, ua + du, va);
            const Vec3 p01 = evaluate_point(s, ua, va + dv), p11 = evaluate_point(s, ua + du, va + dv);
            const Vec3 centre = (p00 + p10 + p01 + p11) / 4;
            worst = std::max(worst, distance(evaluate_point(s, ua + du / 2, va + dv / 2), centre));
            worst = std::max(worst, distance(evaluate_point(s, ua + du / 2, va), (p00 + p10) / 2));
            worst = std::max(worst, distance(evaluate_point(s, ua, va + dv / 2), (p00 + p01) / 2));
        }
    }
    return worst;
}

// Start from a few cells per knot span and refine the direction whose
// halving helps most until the grid is within the tolerance.
Grid choose_grid(const NurbsSurface& s, double tolerance) {
    auto spans = [](const std::vector<double>& knots) {
        int n = 0;
        for (std::size_t i = 1; i < knots.size(); ++i) n += knots[i] > knots[i - 1];
        return std::max(n, 1);
    };
    Grid g{spans(s.knots_u) * std::max(1, s.degree_u), spans(s.knots_v) * std::max(1, s.degree_v)};
    double error = grid_error(s, g);
    while (error > tolerance) {
        if (g.nu >= kMaxCellsPerDirection && g.nv >= kMaxCellsPerDirection)
            throw InputError("tessellation: a face needs more than " +
                             std::to_string(kMaxCellsPerDirection) + " cells per direction for chord tolerance " +
                             std::to_string(tolerance) + " mm");
        const Grid finer_u{std::min(g.nu * 2, kMaxCellsPerDirection), g.nv};
        const Grid finer_v{g.nu, std::min(g.nv * 2, kMaxCellsPerDirection)};
        const double eu = g.nu < kMaxCellsPerDirection ? grid_error(s, finer_u) : error;
        const double ev = g.nv < kMaxCellsPerDirection ? grid_error(s, finer_v) : error;
        if (eu <= ev) {
            g = finer_u;
            error = eu;
        } else {
            g = finer_v;
            error = ev;
        }
    }
    return g;
}

void add(Tessellation& out, int body, Vec3 a, Vec3 b, Vec3 c) {
    if (norm(cross(b - a, c - a)) <= 1e-18) return;  // collapsed at a pole
    out.triangles.push_back({a, b, c});
    out.body_of_triangle.push_back(body);
}

void tessellate_face(const Face& face, double tolerance, int body, Tessellation& out) {
    const NurbsSurface& s = face.surface;
    const Grid g = choose_grid(s, tolerance);
    const double u0 = s.u_min(), v0 = s.v_min();
    const double du = (s.u_max() - u0) / g.nu, dv = (s.v_max() - v0) / g.nv;
    std::vector<Vec3> points(static_cast<std::size_t>((g.nu + 1) * (g.nv + 1)));
    auto at = [&](int i, int j) -> Vec3& { return points[static_cast<std::size_t>(i * (g.nv + 1) + j)]; };
    for (int i = 0; i <= g.nu; ++i)
        for (int j = 0; j <= g.nv; ++j) at(i, j) = evaluate_point(s, u0 + i * du, v0 + j * dv);
    for (int i = 0; i < g.nu; ++i) {
        for (int j = 0; j < g.nv; ++j) {
            if (!inside_trim(face.trim, {u0 + (i + 0.5) * du, v0 + (j + 0.5) * dv})) continue;
            // Su × Sv is the outward normal unless the face is reversed; the
            // counter-clockwise order (i,j) → (i+1,j) → (i+1,j+1) follows Su × Sv.
            Vec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            if (face.reversed) {
                std::swap(b, d);
            }
            add(out, body, a, b, c);
            add(out, body, a, c, d);
        }
    }
}

}  // namespace

Tessellation tessellate(const Body& body, double tolerance) {
    Tessellation out;
    for (const Face& face : body.faces) tessellate_face(face, tolerance, 0, out);
    return out;
}

Tessellation tessellate(const Model& model, double tolerance) {
    if (!(tolerance > 0)) throw InputError("tessellation: the chord tolerance must be positive");
    Tessellation out;
    for (std::size_t b = 0; b < model.bodies.size(); ++b)
        for (const Face& face : model.bodies[b].faces)
            tessellate_face(face, tolerance, static_cast<int>(b), out);
    return out;
}

}  // namespace lamina
