// Volume by the divergence theorem and oriented normals (see solid_checks.hpp).
#include "tests/core/nurbs/support/solid_checks.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/nurbs/knot_vector.hpp"
#include "core/nurbs/surface_eval.hpp"

namespace lamina::test {
namespace {

constexpr int kGaussOrder = 16;

// Gauss-Legendre nodes and weights on [-1, 1] by Newton's method on P_n.
struct GaussRule {
    std::array<double, kGaussOrder> nodes{}, weights{};
    GaussRule() {
        const int n = kGaussOrder;
        for (int i = 0; i < n; ++i) {
            double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
            double derivative = 0;
            for (int iteration = 0; iteration < 100; ++iteration) {
                double p0 = 1, p1 = x;
                for (int k = 2; k <= n; ++k) {
                    const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                    p0 = p1;
                    p1 = p2;
                }
                derivative = n * (x * p1 - p0) / (x * x - 1);
                const double step = p1 / derivative;
                x -= step;
                if (std::abs(step) < 1e-16) break;
            }
            nodes[static_cast<std::size_t>(i)] = x;
            weights[static_cast<std::size_t>(i)] = 2 / ((1 - x * x) * derivative * derivative);
        }
    }
};

const GaussRule& gauss() {
    static const GaussRule rule;
    return rule;
}

double flux_integral(const NurbsSurface& s) {
    const auto& rule = gauss();
    const auto us = distinct_knots(s.knots_u, s.degree_u, s.rows);
    const auto vs = distinct_knots(s.knots_v, s.degree_v, s.cols);
    double total = 0;
    for (std::size_t a = 0; a + 1 < us.size(); ++a) {
        for (std::size_t b = 0; b + 1 < vs.size(); ++b) {
            const double hu = 0.5 * (us[a + 1] - us[a]);
            const double hv = 0.5 * (vs[b + 1] - vs[b]);
            for (std::size_t i = 0; i < kGaussOrder; ++i) {
                for (std::size_t j = 0; j < kGaussOrder; ++j) {
                    const double u = us[a] + hu * (rule.nodes[i] + 1);
                    const double v = vs[b] + hv * (rule.nodes[j] + 1);
                    const SurfacePoint p = evaluate(s, u, v);
                    total += rule.weights[i] * rule.weights[j] * hu * hv *
                             dot(p.point, cross(p.du, p.dv));
                }
            }
        }
    }
    return total / 3;
}

}  // namespace

Vec3 outward_normal(const Face& face, double u, double v) {
    const Vec3 n = unit_normal(face.surface, u, v);
    return face.reversed ? -n : n;
}

double enclosed_volume(const Body& body) {
    double volume = 0;
    for (const Face& face : body.faces) {
        const double flux = flux_integral(face.surface);
        volume += face.reversed ? -flux : flux;
    }
    return volume;
}

double enclosed_volume(const NurbsSurface& closed_surface) {
    return flux_integral(closed_surface);
}

UV random_parameters(SeededRandom& random, const NurbsSurface& surface) {
    return {random.uniform(surface.u_min(), surface.u_max()),
            random.uniform(surface.v_min(), surface.v_max())};
}

}  // namespace lamina::test
