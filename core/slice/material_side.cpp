// The horizontal outward normal at a crossing, probed off a horizontal spot.
#include "core/slice/material_side.hpp"

#include <algorithm>

#include "core/nurbs/bezier_eval.hpp"
#include "core/slice/patch_sampler.hpp"

namespace lamina {
namespace {

// Below this horizontal length (of the unit normal: the face within 0.06° of
// horizontal) the normal at the crossing itself does not say the side.
constexpr double vertical_normal_limit = 1e-3;

}  // namespace

Vec2 outward_horizontal(const Crossing& crossing, double tolerance) {
    const Vec3 normal = crossing_normal(crossing);
    const Vec2 horizontal{normal.x, normal.y};
    if (norm(horizontal) >= vertical_normal_limit) return horizontal;
    // A step of about τ in space along ±s and ±t (inside the tiny patch);
    // the lowest of the probes is on the side the face leaves the plane by.
    const BezierPatch& patch = crossing.patch->patch;
    const SurfacePoint at = evaluate(patch, crossing.s, crossing.t);
    double lowest = at.point.z;
    double best_s = crossing.s, best_t = crossing.t;
    for (int direction = 0; direction < 4; ++direction) {
        const bool along_s = direction < 2;
        const double speed = norm(along_s ? at.du : at.dv);
        if (!(speed > 0)) continue;
        const double step = (direction % 2 == 0 ? 1.0 : -1.0) * std::min(0.5, tolerance / speed);
        const double s = std::clamp(crossing.s + (along_s ? step : 0.0), 0.0, 1.0);
        const double t = std::clamp(crossing.t + (along_s ? 0.0 : step), 0.0, 1.0);
        const double z = evaluate_point(patch, s, t).z;
        if (z < lowest) {
            lowest = z;
            best_s = s;
            best_t = t;
        }
    }
    if (best_s == crossing.s && best_t == crossing.t) return horizontal;
    const Vec3 probed = unit_normal(patch, best_s, best_t) * (crossing.reversed ? -1.0 : 1.0);
    // A probe no steeper than the crossing is no better a witness: the lowest
    // probe may be the bottom of a valley just under the plane (a torus on the
    // bed sliced 1e-7 above it: the probe, clamped to the patch border, lands
    // on the bottom circle, whose horizontal normal is rounding noise; the inner
    // loop came out counter-clockwise and the disc r = 20 was filled).
    if (norm(Vec2{probed.x, probed.y}) <= norm(horizontal)) return horizontal;
    return {probed.x, probed.y};
}

}  // namespace lamina
