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
#include <limits>

#include "core/nurbs/knot_vector.hpp"

namespace lamina {

Box3 control_bounds(const BezierPatch& patch) {
    Box3 box;
    for (const Vec4& p : patch.control_points) box.add(p.project());
    return box;
}

namespace {

// The bound's largest |C_kl| / min w, or the first one found above
// `stop_above` (the middle coefficient first: the farthest from the
// corners, where a patch too curved shows it).
double flatness_up_to(const BezierPatch& patch, double stop_above) {
    const int p = patch.degree_u;
    const int q = patch.degree_v;
    // Corners Q[i'][j'] of the bilinear interpolation (i' along u).
    const std::array<std::array<Vec3, 2>, 2> corner{
        {{patch.cp(0, 0).project(), patch.cp(0, q).project()},
         {patch.cp(p, 0).project(), patch.cp(p, q).project()}}};
    double min_weight = std::numeric_limits<double>::infinity();
    for (const Vec4& cp : patch.control_points) min_weight = std::min(min_weight, cp.w);

    // C(p, i) / C(p + 1, k) for i = k − i': (p + 1 − k)/(p + 1) if i' = 0, k/(p + 1) if i' = 1;
    // tabled once per call (each is used by up to four coefficients).
    std::array<std::array<double, 2>, kMaxDegree + 2> factor_u, factor_v;
    auto table = [](int degree, std::array<std::array<double, 2>, kMaxDegree + 2>& out) {
        for (int k = 0; k <= degree + 1; ++k)
            out[static_cast<std::size_t>(k)] = {double(degree + 1 - k) / (degree + 1), double(k) / (degree + 1)};
    };
    table(p, factor_u);
    table(q, factor_v);
    auto coefficient = [&](int k, int l) {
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
        return norm(c) / min_weight;
    };
    double worst = coefficient((p + 1) / 2, (q + 1) / 2);
    if (worst > stop_above) return worst;
    for (int k = 0; k <= p + 1; ++k) {
        for (int l = 0; l <= q + 1; ++l) {
            worst = std::max(worst, coefficient(k, l));
            if (worst > stop_above) return worst;
        }
    }
    return worst;
}

}  // namespace

double flatness_deviation(const BezierPatch& patch) {
    return flatness_up_to(patch, std::numeric_limits<double>::infinity());
}

bool flat_within(const BezierPatch& patch, double limit) {
    return flatness_up_to(patch, limit) <= limit;
}

}  // namespace lamina
