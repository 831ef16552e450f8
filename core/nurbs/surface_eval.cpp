// Rational B-spline surface evaluation: homogeneous sums over the non-zero
// basis functions, then the quotient rule for the first derivatives
// (The NURBS Book A4.3/A4.4 for first order).
#include "core/nurbs/surface_eval.hpp"

#include <algorithm>
#include <array>

#include "core/nurbs/basis.hpp"
#include "core/nurbs/knot_vector.hpp"
#include "core/nurbs/regular_normal.hpp"
#include "core/nurbs/surface_check.hpp"

namespace lamina {

SurfacePoint evaluate(const NurbsSurface& surface, double u, double v) {
    check_surface_shape(surface);
    const int p = surface.degree_u;
    const int q = surface.degree_v;
    u = std::clamp(u, surface.u_min(), surface.u_max());
    v = std::clamp(v, surface.v_min(), surface.v_max());
    const int span_u = find_span(surface.knots_u, p, surface.rows, u);
    const int span_v = find_span(surface.knots_v, q, surface.cols, v);
    std::array<double, kMaxDegree + 1> nu{}, dnu{}, nv{}, dnv{};
    basis_with_first_derivatives(surface.knots_u, p, span_u, u, nu.data(), dnu.data());
    basis_with_first_derivatives(surface.knots_v, q, span_v, v, nv.data(), dnv.data());

    Vec4 a{0, 0, 0, 0}, a_u{0, 0, 0, 0}, a_v{0, 0, 0, 0};
    for (int k = 0; k <= p; ++k) {
        Vec4 row{0, 0, 0, 0}, row_v{0, 0, 0, 0};
        for (int l = 0; l <= q; ++l) {
            const Vec4 pw = surface.cp(span_u - p + k, span_v - q + l).homogeneous();
            row = row + pw * nv[static_cast<std::size_t>(l)];
            row_v = row_v + pw * dnv[static_cast<std::size_t>(l)];
        }
        const auto uk = static_cast<std::size_t>(k);
        a = a + row * nu[uk];
        a_u = a_u + row * dnu[uk];
        a_v = a_v + row_v * nu[uk];
    }
    const Vec3 point = a.project();
    const Vec3 du = (Vec3{a_u.x, a_u.y, a_u.z} - point * a_u.w) / a.w;
    const Vec3 dv = (Vec3{a_v.x, a_v.y, a_v.z} - point * a_v.w) / a.w;
    return {point, du, dv};
}

Vec3 evaluate_point(const NurbsSurface& surface, double u, double v) {
    return evaluate(surface, u, v).point;
}

Vec3 unit_normal(const NurbsSurface& surface, double u, double v) {
    check_surface_shape(surface);  // before reading the domain from the knots
    return detail::unit_normal_near(
        [&surface](double a, double b) { return evaluate(surface, a, b); }, u, v, surface.u_min(),
        surface.u_max(), surface.v_min(), surface.v_max());
}

}  // namespace lamina
