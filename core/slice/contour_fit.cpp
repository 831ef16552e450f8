// Decimation, interpolation (direct solves of the (1, 4, 1)/6 system) and
// discretisation of contour B-splines.
#include "core/slice/contour_fit.hpp"

#include <algorithm>
#include <cmath>

namespace lamina {
namespace {

constexpr int min_closed_points = 12;

double point_segment_distance_squared(Vec2 p, Vec2 a, Vec2 b) {
    Vec2 ab = b - a;
    double length2 = dot(ab, ab);
    double t = length2 > 0 ? std::clamp(dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
    Vec2 d = p - (a + ab * t);
    return dot(d, d);
}

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
    return std::sqrt(point_segment_distance_squared(p, a, b));
}

// Indices of a subset: each span at most max_span long with its skipped
// points within chord_tolerance of the chord.
std::vector<std::size_t> decimate(const std::vector<Vec2>& points, bool closed,
                                  double chord_tolerance, double max_span) {
    std::size_t n = points.size();
    std::size_t end = closed ? n : n - 1;  // closed: index n means point 0 again
    auto at = [&](std::size_t i) { return points[i % n]; };
    std::vector<std::size_t> chosen{0};
    std::size_t anchor = 0;
    const double max_span2 = max_span * max_span;
    const double chord_tolerance2 = chord_tolerance * chord_tolerance;
    while (anchor < end) {
        std::size_t next = anchor + 1;
        for (std::size_t candidate = anchor + 2; candidate <= end; ++candidate) {
            const Vec2 span = at(candidate) - at(anchor);
            if (dot(span, span) > max_span2) break;
            bool fits = true;
            for (std::size_t k = anchor + 1; k < candidate && fits; ++k)
                fits = point_segment_distance_squared(at(k), at(anchor), at(candidate)) <=
                       chord_tolerance2;
            if (!fits) break;
            next = candidate;
        }
        if (next < end || !closed) chosen.push_back(next);
        anchor = next;
    }
    if (closed && chosen.size() < static_cast<std::size_t>(min_closed_points) &&
        n > chosen.size()) {
        chosen.clear();
        std::size_t count = std::min<std::size_t>(n, min_closed_points);
        for (std::size_t k = 0; k < count; ++k) chosen.push_back(k * n / count);
    }
    return chosen;
}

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
    std::size_t m = curve.control_points.size();
    for (std::size_t j = 0; j < m + 4; ++j) curve.knots.push_back(static_cast<double>(j) - 3);
    return curve;
}

}  // namespace

int curve_segments(const ContourCurve& curve) {
    return static_cast<int>(curve.control_points.size()) - 3;
}

namespace {

// The point at x in [0, 1] of segment i (evaluate_curve at u = i + x).
Vec2 segment_point(const ContourCurve& curve, int i, double x) {
    double b0 = (1 - x) * (1 - x) * (1 - x) / 6;
    double b1 = (3 * x * x * x - 6 * x * x + 4) / 6;
    double b2 = (-3 * x * x * x + 3 * x * x + 3 * x + 1) / 6;
    double b3 = x * x * x / 6;
    const auto& c = curve.control_points;
    auto k = static_cast<std::size_t>(i);
    return c[k] * b0 + c[k + 1] * b1 + c[k + 2] * b2 + c[k + 3] * b3;
}

}  // namespace

Vec2 evaluate_curve(const ContourCurve& curve, double u) {
    int segments = curve_segments(curve);
    int i = std::clamp(static_cast<int>(std::floor(u)), 0, segments - 1);
    return segment_point(curve, i, u - i);
}

FittedContour fit_contour(const std::vector<Vec2>& points, bool closed, double tolerance) {
    FittedContour result;
    std::size_t n = points.size();
    // Coarse subset first; finer ones if the curve strays beyond τ/2.
    const double chord_tolerances[] = {tolerance / 8, tolerance / 32, 0};
    const double spans[] = {2 * tolerance, tolerance, 0};
    for (int attempt = 0; attempt < 3; ++attempt) {
        std::vector<std::size_t> chosen;
        if (attempt == 2) {
            for (std::size_t i = 0; i < n; ++i) chosen.push_back(i);
            if (!closed) chosen.back() = n - 1;
        } else {
            chosen = decimate(points, closed, chord_tolerances[attempt], spans[attempt]);
        }
        std::vector<Vec2> q;
        for (std::size_t i : chosen) q.push_back(points[i]);
        ContourCurve curve = make_curve(q, closed);
        // Discretise: knots plus subdivision where the chord strays > τ/4.
        std::vector<Vec2> polyline;
        std::vector<double> params;
        int segments = curve_segments(curve);
        for (int s = 0; s < segments; ++s) {
            polyline.push_back(q[static_cast<std::size_t>(s)]);
            params.push_back(s);
            Vec2 a = q[static_cast<std::size_t>(s)];
            Vec2 b = q[(static_cast<std::size_t>(s) + 1) % q.size()];
            // (segment_point(curve, s, x) is evaluate_curve(curve, s + x) for x < 1.)
            Vec2 middle = segment_point(curve, s, 0.5);
            if (point_segment_distance(middle, a, b) > tolerance / 4) {
                for (int k = 1; k < 8; ++k) {
                    polyline.push_back(segment_point(curve, s, k / 8.0));
                    params.push_back(s + k / 8.0);
                }
            }
        }
        if (!closed) polyline.push_back(q.back());
        // Deviation of every input point from the curve (via a fine polyline per span).
        double worst_squared = 0;  // the square root once: it keeps the order
        for (std::size_t c = 0; c + 1 < chosen.size() || (closed && c < chosen.size()); ++c) {
            std::size_t from = chosen[c];
            std::size_t to = c + 1 < chosen.size() ? chosen[c + 1] : chosen[0] + n;
            Vec2 fine[9];
            for (int k = 0; k < 8; ++k) fine[k] = segment_point(curve, static_cast<int>(c), k / 8.0);
            fine[8] = evaluate_curve(curve, static_cast<double>(c) + 1);
            for (std::size_t k = from + 1; k < to; ++k) {
                double d2 = 1e300;
                for (int f = 0; f < 8; ++f)
                    d2 = std::min(d2, point_segment_distance_squared(points[k % n], fine[f], fine[f + 1]));
                worst_squared = std::max(worst_squared, d2);
            }
        }
        const double worst = std::sqrt(worst_squared);
        result.curve = std::move(curve);
        result.polyline = std::move(polyline);
        result.max_deviation = worst;
        if (worst <= tolerance / 2) break;
    }
    return result;
}

}  // namespace lamina
