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

// Su × Sv counts as vanishing when it is this small relative to the larger
// squared tangent length (a pole evaluates to |Su| ≈ 1e-16 |Sv|).
inline constexpr double kDegenerateCrossRatio = 1e-10;

inline bool regular_normal(const SurfacePoint& p, Vec3& normal) {
    const Vec3 n = cross(p.du, p.dv);
    const double length = norm(n);
    const double scale = std::max(dot(p.du, p.du), dot(p.dv, p.dv));
    if (!std::isfinite(length) || !(length > kDegenerateCrossRatio * scale)) return false;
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
