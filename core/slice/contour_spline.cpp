// The interpolation solves (direct, O(n)) and the layout of the spans of
// the pieces between corners on one uniform control polygon.
#include "core/slice/contour_spline.hpp"

#include <algorithm>

namespace lamina {
namespace {

// Control points P so that (P[i-1] + 4 P[i] + P[i+1]) / 6 = Q[i], cyclic
// (indices mod n): the periodic cyclic-tridiagonal system, solved directly in
// O(n) by the Thomas algorithm on the matrix with its corners folded into the
// first and last diagonal entries, corrected by Sherman–Morrison. The matrix
// is strictly diagonally dominant (4 > 1 + 1): no pivoting is needed.
std::vector<Vec2> solve_closed(const std::vector<Vec2>& q) {
    const std::size_t n = q.size();
    if (n < 3) {
        // n = 1: 6 P = 6 Q; n = 2: 4 P0 + 2 P1 = 6 Q0 and 2 P0 + 4 P1 = 6 Q1.
        if (n < 2) return q;
        return {(q[0] * 2 - q[1]), (q[1] * 2 - q[0])};
    }
    // A = A' + u vᵀ with u = (γ, 0 … 0, 1), v = (1, 0 … 0, 1/γ), γ = −4.
    const double gamma = -4;
    std::vector<double> diagonal(n, 4.0);  // becomes the pivots
    diagonal[0] = 4 - gamma;
    diagonal[n - 1] = 4 - 1 / gamma;
    // Forward elimination of A' (sub- and super-diagonal 1), for both right-hand sides.
    std::vector<Vec2> x(n);
    std::vector<double> z(n);
    double pivot = diagonal[0];
    x[0] = q[0] * 6 / pivot;
    z[0] = gamma / pivot;
    for (std::size_t i = 1; i < n; ++i) {
        pivot = diagonal[i] - 1 / pivot;
        const double u = i + 1 == n ? 1.0 : 0.0;
        x[i] = (q[i] * 6 - x[i - 1]) / pivot;
        z[i] = (u - z[i - 1]) / pivot;
        diagonal[i] = pivot;
    }
    for (std::size_t i = n - 1; i-- > 0;) {
        x[i] = x[i] - x[i + 1] / diagonal[i];
        z[i] = z[i] - z[i + 1] / diagonal[i];
    }
    const Vec2 vx = x[0] + x[n - 1] / gamma;
    const double vz = z[0] + z[n - 1] / gamma;
    const Vec2 correction = vx / (1 + vz);
    for (std::size_t i = 0; i < n; ++i) x[i] = x[i] - correction * z[i];
    return x;
}

// Open: natural ends (P[-1] = 2P[0] − P[1]), so P[0] = Q[0], P[n-1] = Q[n-1];
// the interior rows are a tridiagonal system, solved directly (Thomas).
// Returns P[-1] … P[n].
std::vector<Vec2> solve_open(const std::vector<Vec2>& q) {
    const std::size_t n = q.size();
    std::vector<Vec2> p = q;
    if (n > 2) {
        // Rows i = 1 … n−2: P[i-1] + 4 P[i] + P[i+1] = 6 Q[i], the ends known.
        std::vector<double> pivot(n, 4.0);
        std::vector<Vec2> rhs(n);
        for (std::size_t i = 1; i + 1 < n; ++i) rhs[i] = q[i] * 6;
        rhs[1] = rhs[1] - q[0];
        rhs[n - 2] = rhs[n - 2] - q[n - 1];
        for (std::size_t i = 2; i + 1 < n; ++i) {
            const double m = 1 / pivot[i - 1];
            pivot[i] = 4 - m;
            rhs[i] = rhs[i] - rhs[i - 1] * m;
        }
        p[n - 2] = rhs[n - 2] / pivot[n - 2];
        for (std::size_t i = n - 2; i-- > 1;) p[i] = (rhs[i] - p[i + 1]) / pivot[i];
    }
    std::vector<Vec2> result;
    result.reserve(n + 2);
    result.push_back(p[0] * 2 - (n > 1 ? p[1] : p[0]));
    result.insert(result.end(), p.begin(), p.end());
    result.push_back(p[n - 1] * 2 - (n > 1 ? p[n - 2] : p[n - 1]));
    return result;
}

void add_uniform_knots(ContourCurve& curve) {
    const std::size_t m = curve.control_points.size();
    curve.knots.reserve(m + 4);
    for (std::size_t j = 0; j < m + 4; ++j) curve.knots.push_back(static_cast<double>(j) - 3);
}

ContourCurve make_curve(const std::vector<Vec2>& q, bool closed) {
    ContourCurve curve;
    curve.degree = 3;
    curve.closed = closed;
    if (closed) {
        std::vector<Vec2> p = solve_closed(q);
        std::size_t n = p.size();
        curve.control_points.push_back(p[n - 1]);
        curve.control_points.insert(curve.control_points.end(), p.begin(), p.end());
        curve.control_points.push_back(p[0]);
        curve.control_points.push_back(p[1 % n]);
    } else {
        curve.control_points = solve_open(q);
    }
    add_uniform_knots(curve);
    return curve;
}

// No corners: the chosen points at the integer parameters.
LaidOutCurve smooth_curve(const std::vector<Vec2>& points, const std::vector<std::size_t>& chosen, bool closed) {
    const std::size_t n = points.size(), m = chosen.size();
    std::vector<Vec2> q;
    q.reserve(m);
    for (std::size_t i : chosen) q.push_back(points[i]);
    LaidOutCurve laid;
    laid.curve = make_curve(q, closed);
    const std::size_t spans = closed ? m : m - 1;
    laid.spans.reserve(spans);
    for (std::size_t s = 0; s < spans; ++s) {
        CurveSpan span;
        span.position = s;
        span.from = chosen[s];
        span.to = s + 1 < m ? chosen[s + 1] : chosen[0] + n;
        span.first_segment = static_cast<int>(s);
        laid.spans.push_back(span);
    }
    return laid;
}

}  // namespace

LaidOutCurve interpolate_chosen(const std::vector<Vec2>& points, const std::vector<std::size_t>& chosen,
                                const std::vector<std::size_t>& corners, bool closed) {
    const std::size_t n = points.size(), m = chosen.size();
    std::vector<bool> is_corner(m, false);
    bool any = false;
    for (std::size_t k = 0, c = 0; k < m && c < corners.size(); ++k) {
        while (c < corners.size() && corners[c] < chosen[k]) ++c;
        if (c < corners.size() && corners[c] == chosen[k] && (closed || (k > 0 && k + 1 < m))) {
            is_corner[k] = true;
            any = true;
        }
    }
    if (!any) return smooth_curve(points, chosen, closed);

    // The positions in curve order: closed from the first corner round to
    // it again; open from 0 to m − 1.
    const std::size_t first = closed ? static_cast<std::size_t>(std::find(is_corner.begin(), is_corner.end(), true) -
                                                                is_corner.begin())
                                     : 0;
    const std::size_t last = closed ? first + m : m - 1;
    auto position = [&](std::size_t p) { return p < m ? p : p - m; };
    auto point_index = [&](std::size_t p) {  // unwrapped along the curve
        const std::size_t i = chosen[position(p)];
        return p >= m ? i + n : i;
    };

    LaidOutCurve laid;
    std::vector<Vec2>& control = laid.curve.control_points;
    control.reserve(m + 3 * corners.size() + 3);
    std::vector<Vec2> q;
    int segment = 0;
    for (std::size_t start = first; start < last;) {
        std::size_t end = start + 1;
        while (end < last && !is_corner[position(end)]) ++end;
        q.clear();
        for (std::size_t p = start; p <= end; ++p) q.push_back(points[chosen[position(p)]]);
        const std::vector<Vec2> piece = solve_open(q);  // P[-1], P[0] … P[M], P[M+1]
        const std::size_t spans = end - start;
        const bool corner_start = is_corner[position(start)], corner_end = is_corner[position(end)];
        if (corner_start) {
            control.insert(control.end(), 3, q.front());
        } else {
            control.push_back(piece[0]);
            control.push_back(piece[1]);
        }
        control.insert(control.end(), piece.begin() + 2, piece.begin() + 1 + static_cast<std::ptrdiff_t>(spans));
        if (!corner_end) {
            control.push_back(piece[spans + 1]);
            control.push_back(piece[spans + 2]);
        }
        for (std::size_t t = 0; t < spans; ++t) {
            CurveSpan span;
            span.position = position(start + t);
            span.from = point_index(start + t);
            span.to = point_index(start + t + 1);
            span.first_segment = segment;
            span.corner_start = corner_start && t == 0;
            span.corner_end = corner_end && t + 1 == spans;
            span.segments = 1 + (span.corner_start ? 1 : 0) + (span.corner_end ? 1 : 0);
            span.straight = corner_start && corner_end && spans == 1;
            segment += span.segments;
            laid.spans.push_back(span);
        }
        start = end;
    }
    if (closed) control.insert(control.end(), 3, points[chosen[first]]);
    laid.curve.degree = 3;
    laid.curve.closed = closed;
    add_uniform_knots(laid.curve);
    return laid;
}

}  // namespace lamina
