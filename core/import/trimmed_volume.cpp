// Volume of a trimmed body (see trimmed_volume.hpp).
//
// For one face, g(u, v) = ⅓ S · (Su × Sv) and D its trimmed domain (outer loop
// counter-clockwise, holes clockwise; the whole parameter rectangle when it
// has no trim). With G(u, v) = ∫ from u_min to u of g(s, v) ds, Green's
// theorem gives ∬_D g du dv = ∮_∂D G dv. G is integrated knot span by knot
// span (g is smooth inside a span), the loop integral segment by segment (the
// loops are polylines in (u, v)) and within each segment between the knot
// lines it crosses; segments along u (dv = 0) cost nothing.
// Outside the surface's parameter rectangle g counts as 0, so a loop that
// strays past the domain edge adds nothing there.
#include "core/import/trimmed_volume.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/nurbs/surface_eval.hpp"

namespace lamina {

namespace {

struct GaussRule {
    std::vector<double> nodes;    // on [0, 1]
    std::vector<double> weights;  // summing to 1
};

// Gauss-Legendre nodes by Newton's iteration on the Legendre polynomial.
GaussRule gauss_legendre(int n) {
    GaussRule rule;
    constexpr double pi = 3.14159265358979323846;
    for (int i = 1; i <= n; ++i) {
        double x = std::cos(pi * (i - 0.25) / (n + 0.5));
        double derivative = 1;
        for (int iteration = 0; iteration < 100; ++iteration) {
            double p0 = 1, p1 = x;
            for (int k = 2; k <= n; ++k) {
                const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            if (n == 1) p0 = 1, p1 = x;
            derivative = n * (x * p1 - p0) / (x * x - 1);
            const double step = p1 / derivative;
            x -= step;
            if (std::abs(step) < 1e-16) break;
        }
        rule.nodes.push_back((1 - x) / 2);
        rule.weights.push_back(1 / ((1 - x * x) * derivative * derivative));
    }
    return rule;
}

class FaceIntegral {
public:
    FaceIntegral(const Face& face, const GaussRule& rule) : face_(face), rule_(rule) {
        const NurbsSurface& s = face.surface;
        breaks_.push_back(s.u_min());
        for (double k : s.knots_u)
            if (k > breaks_.back() && k < s.u_max()) breaks_.push_back(k);
        breaks_.push_back(s.u_max());
        for (double k : s.knots_v)
            if (k > s.v_min() && k < s.v_max() && (v_knots_.empty() || k > v_knots_.back())) v_knots_.push_back(k);
    }

    // ∮ G dv along one closed loop.
    double loop(const TrimLoop& points) const {
        double sum = 0;
        for (std::size_t i = 0, n = points.size(); i < n; ++i) {
            const Vec2 a = points[i], b = points[(i + 1) % n];
            if (b.y == a.y) continue;
            // Piece by piece between the knot lines the segment crosses.
            std::vector<double> cuts{0, 1};
            auto add_cuts = [&](const std::vector<double>& knots, double from, double to) {
                for (double k : knots)
                    if ((k - from) * (k - to) < 0) cuts.push_back((k - from) / (to - from));
            };
            add_cuts(v_knots_, a.y, b.y);
            if (b.x != a.x) add_cuts(breaks_, a.x, b.x);
            std::sort(cuts.begin(), cuts.end());
            for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
                const double lo = cuts[c], hi = cuts[c + 1];
                if (hi <= lo) continue;
                double piece = 0;
                for (std::size_t k = 0; k < rule_.nodes.size(); ++k) {
                    const Vec2 p = a + (b - a) * (lo + (hi - lo) * rule_.nodes[k]);
                    piece += rule_.weights[k] * antiderivative(p.x, p.y);
                }
                sum += piece * (hi - lo) * (b.y - a.y);
            }
        }
        return sum;
    }

private:
    double integrand(double u, double v) const {
        const SurfacePoint p = evaluate(face_.surface, u, v);
        return dot(p.point, cross(p.du, p.dv)) / 3;
    }

    // G(u, v) = ∫ from u_min to u of g(s, v) ds, 0 outside the v range.
    double antiderivative(double u, double v) const {
        const NurbsSurface& s = face_.surface;
        if (v < s.v_min() || v > s.v_max()) return 0;
        u = std::min(u, s.u_max());
        double sum = 0;
        for (std::size_t j = 0; j + 1 < breaks_.size() && breaks_[j] < u; ++j) {
            const double lo = breaks_[j], hi = std::min(breaks_[j + 1], u);
            double span = 0;
            for (std::size_t k = 0; k < rule_.nodes.size(); ++k)
                span += rule_.weights[k] * integrand(lo + (hi - lo) * rule_.nodes[k], v);
            sum += span * (hi - lo);
        }
        return sum;
    }

    const Face& face_;
    const GaussRule& rule_;
    std::vector<double> breaks_;   // the distinct u knots of the domain
    std::vector<double> v_knots_;  // the distinct interior v knots
};

}  // namespace

double trimmed_body_volume(const Body& body, int gauss_points) {
    const GaussRule rule = gauss_legendre(std::max(gauss_points, 1));
    double volume = 0;
    for (const Face& face : body.faces) {
        const FaceIntegral integral(face, rule);
        double face_sum = 0;
        if (face.trim.empty()) {
            const NurbsSurface& s = face.surface;
            face_sum = integral.loop({{s.u_min(), s.v_min()}, {s.u_max(), s.v_min()},
                                      {s.u_max(), s.v_max()}, {s.u_min(), s.v_max()}});
        } else {
            for (const TrimLoop& loop : face.trim) face_sum += integral.loop(loop);
        }
        volume += face.reversed ? -face_sum : face_sum;
    }
    return volume;
}

}  // namespace lamina
