// Private to core/nurbs: the unit normal of a parametric surface given only an
// evaluator of (point, ∂/∂a, ∂/∂b) on a parameter rectangle, with the rule
// every evaluator shares: where the cross product of the partial derivatives
// vanishes (a pole row, a cone apex), take the normal of a nearby regular
// point, stepping towards the inside of the rectangle. Never NaN.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/geometry/vec.hpp"
#include "core/nurbs/surface_point.hpp"

namespace lamina::detail {

// A point counts as degenerate when one tangent is this small relative to the
// other (a pole row evaluates to |Su| ≈ 1e-16 |Sv|: rounding noise, no
// direction) or the tangents are this close to parallel. Just above the
// threshold the rounding noise turns the normal by at most ~1e-7 rad.
inline constexpr double kDegenerateRatio = 1e-9;

inline bool regular_normal(const SurfacePoint& p, Vec3& normal) {
    const double a = norm(p.du);
    const double b = norm(p.dv);
    const Vec3 n = cross(p.du, p.dv);
    const double length = norm(n);
    if (!std::isfinite(length) || !std::isfinite(a) || !std::isfinite(b)) return false;
    if (!(std::min(a, b) > kDegenerateRatio * std::max(a, b))) return false;
    if (!(length > kDegenerateRatio * a * b)) return false;
    normal = n / length;
    return true;
}

// evaluate(a, b) -> SurfacePoint on [a0, a1] × [b0, b1]. Returns the zero
// vector only for a surface collapsed to a curve or point around (a, b).
template <typename Evaluate>
Vec3 unit_normal_near(Evaluate&& evaluate, double a, double b, double a0, double a1, double b0,
                      double b1) {
    Vec3 normal;
    if (regular_normal(evaluate(a, b), normal)) return normal;
    // Step towards the centre of the rectangle, growing the step until the
    // point is regular; the first steps are small enough that the normal is
    // that of the degenerate point's limit to within ~1e-7 rad.
    double da = 0.5 * (a0 + a1) - a;
    double db = 0.5 * (b0 + b1) - b;
    const double wa = a1 - a0;
    const double wb = b1 - b0;
    const double length = std::hypot(da / wa, db / wb);
    if (length > 0) {
        da /= length;
        db /= length;
    } else {
        da = wa;
        db = wb;
    }
    for (double step = 1e-7; step <= 0.5; step *= 10) {
        const double sa = std::clamp(a + step * da, a0, a1);
        const double sb = std::clamp(b + step * db, b0, b1);
        if (regular_normal(evaluate(sa, sb), normal)) return normal;
    }
    return {};
}

}  // namespace lamina::detail
