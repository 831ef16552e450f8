// The uniform cubic B-spline through a contour's chosen points (contour_fit
// interpolates a subset of the exact points with it), with sharp corners
// (contour_corners.hpp) kept as exact C0 vertices.
//
// Without corners the curve interpolates the chosen points at its integer
// parameters: the (1, 4, 1)/6 system, periodic when closed (natural ends when
// open). At a corner C the control polygon holds C three times: a uniform
// cubic passes through a triple control point, with a C0 corner there, and
// the two segments next to it have control points C, C, C, d (a straight
// segment from C towards d) and C, C, d, d' (on to the next chosen point).
// Between corners the chosen points are interpolated as an open piece whose
// end control points are its corners: the interior rows of the same system,
// so a span next to a corner covers two segments, and a piece of a single
// span between two corners (control points a a a b b b) is the straight
// segment a b itself, three segments long.
//
// ContourCurve (degree 3, uniform knots k_j = j − 3): closed, control points
// c_0 … c_{N+2} with the first three repeated at the end (N segments; with
// corners the curve starts at the first corner); open, N + 3 control points.
// Pure computation; any thread.
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/slice/layer.hpp"

namespace lamina {

// Span `position` of the chosen points (from chosen[position] to the next)
// as laid out on the curve.
struct CurveSpan {
    std::size_t position = 0;
    std::size_t from = 0, to = 0;  // indices of points; to ≥ n where a closed contour wraps
    int first_segment = 0, segments = 1;
    bool corner_start = false, corner_end = false;
    bool straight = false;  // between two corners, nothing chosen between: the chord itself
};

struct LaidOutCurve {
    ContourCurve curve;
    std::vector<CurveSpan> spans;  // in the curve's order
};

// chosen: increasing indices of points (closed: any start, the last span
// back round to chosen[0]; open: 0 … n − 1). corners: increasing indices of
// points, each also in chosen (open: never an end).
LaidOutCurve interpolate_chosen(const std::vector<Vec2>& points, const std::vector<std::size_t>& chosen,
                                const std::vector<std::size_t>& corners, bool closed);

// The point at x in [0, 1] of segment i (inline: the fit's checks and
// discretisation evaluate it a few times per input point).
inline Vec2 segment_point(const ContourCurve& curve, int i, double x) {
    const double b0 = (1 - x) * (1 - x) * (1 - x) / 6;
    const double b1 = (3 * x * x * x - 6 * x * x + 4) / 6;
    const double b2 = (-3 * x * x * x + 3 * x * x + 3 * x + 1) / 6;
    const double b3 = x * x * x / 6;
    const auto& c = curve.control_points;
    const auto k = static_cast<std::size_t>(i);
    return c[k] * b0 + c[k + 1] * b1 + c[k + 2] * b2 + c[k + 3] * b3;
}

}  // namespace lamina
