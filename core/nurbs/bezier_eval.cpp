// Rational Bezier patch evaluation from Bernstein polynomials on the
// homogeneous control net, with the quotient rule for the derivatives.
#include "core/nurbs/bezier_eval.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "core/error.hpp"
#include "core/nurbs/knot_vector.hpp"
#include "core/nurbs/regular_normal.hpp"

namespace lamina {
namespace {

using Scratch = std::array<double, kMaxDegree + 1>;

// Bernstein polynomials B_{k,n}(t), k = 0..n, by the triangular recurrence.
void bernstein(int n, double t, double* values) {
    values[0] = 1.0;
    const double s = 1.0 - t;
    for (int j = 1; j <= n; ++j) {
        double saved = 0.0;
        for (int k = 0; k < j; ++k) {
            const double temp = values[k];
            values[k] = saved + s * temp;
            saved = t * temp;
        }
        values[j] = saved;
    }
}

// B_{k,n} and their derivatives n (B_{k-1,n-1} - B_{k,n-1}).
void bernstein_with_derivatives(int n, double t, double* values, double* derivatives) {
    bernstein(n, t, values);
    Scratch lower{};
    bernstein(n - 1, t, lower.data());
    for (int k = 0; k <= n; ++k) {
        const double before = k >= 1 ? lower[static_cast<std::size_t>(k - 1)] : 0.0;
        const double at = k <= n - 1 ? lower[static_cast<std::size_t>(k)] : 0.0;
        derivatives[k] = n * (before - at);
    }
}

void check_degrees(const BezierPatch& patch) {
    for (int degree : {patch.degree_u, patch.degree_v}) {
        if (degree < 1 || degree > kMaxDegree) {
            throw InputError("Bezier patch degree " + std::to_string(degree) +
                             " must be between 1 and " + std::to_string(kMaxDegree));
        }
    }
    if (patch.control_points.size() != static_cast<std::size_t>(patch.rows() * patch.cols())) {
        throw InputError("Bezier patch of degree " + std::to_string(patch.degree_u) + " x " +
                         std::to_string(patch.degree_v) + " has " +
                         std::to_string(patch.control_points.size()) + " control points, needs " +
                         std::to_string(patch.rows() * patch.cols()));
    }
}

}  // namespace

SurfacePoint evaluate(const BezierPatch& patch, double s, double t) {
    check_degrees(patch);
    s = std::clamp(s, 0.0, 1.0);
    t = std::clamp(t, 0.0, 1.0);
    const int p = patch.degree_u;
    const int q = patch.degree_v;
    Scratch bu{}, dbu{}, bv{}, dbv{};
    bernstein_with_derivatives(p, s, bu.data(), dbu.data());
    bernstein_with_derivatives(q, t, bv.data(), dbv.data());

    Vec4 a{0, 0, 0, 0}, a_s{0, 0, 0, 0}, a_t{0, 0, 0, 0};
    for (int i = 0; i <= p; ++i) {
        Vec4 row{0, 0, 0, 0}, row_t{0, 0, 0, 0};
        for (int j = 0; j <= q; ++j) {
            const Vec4& pw = patch.cp(i, j);
            row = row + pw * bv[static_cast<std::size_t>(j)];
            row_t = row_t + pw * dbv[static_cast<std::size_t>(j)];
        }
        const auto ui = static_cast<std::size_t>(i);
        a = a + row * bu[ui];
        a_s = a_s + row * dbu[ui];
        a_t = a_t + row_t * bu[ui];
    }
    const Vec3 point = a.project();
    const Vec3 ds = (Vec3{a_s.x, a_s.y, a_s.z} - point * a_s.w) / a.w;
    const Vec3 dt = (Vec3{a_t.x, a_t.y, a_t.z} - point * a_t.w) / a.w;
    return {point, ds, dt};
}

Vec3 evaluate_point(const BezierPatch& patch, double s, double t) {
    return evaluate(patch, s, t).point;
}

Vec3 unit_normal(const BezierPatch& patch, double s, double t) {
    return detail::unit_normal_near([&patch](double a, double b) { return evaluate(patch, a, b); },
                                    s, t, 0.0, 1.0, 0.0, 1.0);
}

}  // namespace lamina
