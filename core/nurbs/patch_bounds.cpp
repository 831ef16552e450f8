// Control-net bounds and the flatness bound of a rational Bezier patch.
//
// Flatness: with A the homogeneous patch, W its weight and B the bilinear
// interpolation of the corner points, S − B = (A − W·B) / W. A − W·B is a
// polynomial of degree (p + 1, q + 1); its Bernstein coefficients C_kl follow
// from the product rule for Bernstein polynomials, and
//   |S − B| <= max |C_kl| / min w_ij
// because Bernstein polynomials are a non-negative partition of unity and W is
// a convex combination of the (positive) weights. For a polynomial patch this
// is the classic bound max |P_ij − B(i/p, j/q)| or better; it is zero for a
// bilinear patch.
#include "core/nurbs/patch_bounds.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/nurbs/knot_vector.hpp"

namespace lamina {

Box3 control_bounds(const BezierPatch& patch) {
    Box3 box;
    for (const Vec4& p : patch.control_points) box.add(p.project());
    return box;
}

namespace {

double min_weight_of(const BezierPatch& patch) {
    double min_weight = std::numeric_limits<double>::infinity();
    for (const Vec4& cp : patch.control_points) min_weight = std::min(min_weight, cp.w);
    return min_weight;
}

// Visits the squared lengths |C_kl|² of the bound's coefficients, the middle
// one first (the farthest from the corners, where a patch too curved shows
// it), while `visit` returns true.
template <typename Visit>
void visit_coefficients(const BezierPatch& patch, Visit&& visit) {
    const int p = patch.degree_u;
    const int q = patch.degree_v;
    // Corners Q[i'][j'] of the bilinear interpolation (i' along u).
    const std::array<std::array<Vec3, 2>, 2> corner{
        {{patch.cp(0, 0).project(), patch.cp(0, q).project()},
         {patch.cp(p, 0).project(), patch.cp(p, q).project()}}};
    // C(p, i) / C(p + 1, k) for i = k − i': (p + 1 − k)/(p + 1) if i' = 0, k/(p + 1) if i' = 1;
    // tabled once per call (each is used by up to four coefficients).
    std::array<std::array<double, 2>, kMaxDegree + 2> factor_u, factor_v;
    auto table = [](int degree, std::array<std::array<double, 2>, kMaxDegree + 2>& out) {
        for (int k = 0; k <= degree + 1; ++k)
            out[static_cast<std::size_t>(k)] = {double(degree + 1 - k) / (degree + 1), double(k) / (degree + 1)};
    };
    table(p, factor_u);
    table(q, factor_v);
    auto squared = [&](int k, int l) {
        Vec3 c;
        for (int di = 0; di <= 1; ++di) {
            for (int dj = 0; dj <= 1; ++dj) {
                const int i = k - di;
                const int j = l - dj;
                if (i < 0 || i > p || j < 0 || j > q) continue;
                const Vec4& a = patch.cp(i, j);
                const Vec3 offset =
                    Vec3{a.x, a.y, a.z} -
                    corner[static_cast<std::size_t>(di)][static_cast<std::size_t>(dj)] * a.w;
                c = c + offset * (factor_u[static_cast<std::size_t>(k)][static_cast<std::size_t>(di)] *
                                  factor_v[static_cast<std::size_t>(l)][static_cast<std::size_t>(dj)]);
            }
        }
        return dot(c, c);
    };
    const int middle_k = (p + 1) / 2, middle_l = (q + 1) / 2;
    if (!visit(squared(middle_k, middle_l))) return;
    for (int k = 0; k <= p + 1; ++k)
        for (int l = 0; l <= q + 1; ++l)
            if ((k != middle_k || l != middle_l) && !visit(squared(k, l))) return;
}

}  // namespace

// max_kl |C_kl| / min w = sqrt(max_kl |C_kl|²) / min w exactly: the square
// root and the division by one positive number are monotone and correctly
// rounded, so they commute with the maximum. One root instead of one per
// coefficient.
double flatness_deviation(const BezierPatch& patch) {
    double largest = 0;
    visit_coefficients(patch, [&](double squared) {
        largest = std::max(largest, squared);
        return true;
    });
    return std::sqrt(largest) / min_weight_of(patch);
}

bool flat_within(const BezierPatch& patch, double limit) {
    if (!(limit >= 0)) return false;  // the bound is never negative
    // Stops at the first coefficient surely beyond the limit (most pieces
    // tested are far from flat): |C|² above (limit · min w)² by far more than
    // rounding. Otherwise the answer is flatness_deviation's, compared.
    const double min_weight = min_weight_of(patch);
    const double surely_beyond = (limit * min_weight) * (limit * min_weight) * (1 + 1e-9);
    double largest = 0;
    bool beyond = false;
    visit_coefficients(patch, [&](double squared) {
        largest = std::max(largest, squared);
        beyond = squared > surely_beyond;
        return !beyond;
    });
    return !beyond && std::sqrt(largest) / min_weight <= limit;
}

}  // namespace lamina
