// The fit's strategies (spans by curvature, graded, split where they stray;
// short spans; every exact point near other boundaries), the deviation check
// and the discretisation of contour B-splines. The interpolated subset comes
// from contour_subset.hpp, the corners from contour_corners.hpp, the curve
// through them from contour_spline.hpp.
#include "core/slice/contour_fit.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "core/geometry/segment_distance.hpp"
#include "core/slice/contour_corners.hpp"
#include "core/slice/contour_spline.hpp"
#include "core/slice/contour_subset.hpp"

namespace lamina {
namespace {

constexpr int min_closed_points = 12;

// Closed subsets keep at least this many points (a tiny loop stays a loop),
// unless three corners or more make it a polygon: then the corners are kept
// among them.
void keep_enough_points(std::size_t n, bool closed, const std::vector<std::size_t>& corners,
                        std::vector<std::size_t>& chosen) {
    if (!closed || chosen.size() >= static_cast<std::size_t>(min_closed_points) || n <= chosen.size() ||
        corners.size() >= 3)
        return;
    std::vector<std::size_t> even;
    const std::size_t count = std::min<std::size_t>(n, min_closed_points);
    for (std::size_t k = 0; k < count; ++k) even.push_back(k * n / count);
    chosen.clear();
    std::set_union(even.begin(), even.end(), corners.begin(), corners.end(), std::back_inserter(chosen));
}

// Where points closer than this to a corner's chord may be skipped next to it
// although every exact point is to be interpolated (contour_subset's
// balance_corner_spans): a thousandth of τ, far below what the union can tell.
double exact_chord_tolerance(double tolerance) { return tolerance / 1000; }

// The chord subset of each piece between corners, as one closed or open
// subset. `whole`, if given: the closed contour's own chord subset with the
// same tolerances (from point 0); a piece between two corners that it holds,
// not past point 0, is the same in it (the pass is greedy and ends on the
// corner either way), so only the other pieces are passed over again.
std::vector<std::size_t> piecewise_chord_subset(const std::vector<Vec2>& points, bool closed,
                                                const std::vector<std::size_t>& corners, double chord_tolerance,
                                                double max_span, const std::vector<std::size_t>* whole = nullptr) {
    const std::size_t n = points.size(), c = corners.size();
    std::vector<std::size_t> chosen;
    auto held = [&](std::size_t i) { return std::binary_search(whole->begin(), whole->end(), i < n ? i : i - n); };
    if (closed) {
        for (std::size_t j = 0; j < c; ++j) {
            const std::size_t from = corners[j], to = j + 1 < c ? corners[j + 1] : corners[0] + n;
            if (whole && to <= n && held(from) && held(to))
                chosen.insert(chosen.end(), std::lower_bound(whole->begin(), whole->end(), from),
                              std::lower_bound(whole->begin(), whole->end(), to));
            else
                append_chord_subset(points, from, to, chord_tolerance, max_span, chosen);
        }
        std::rotate(chosen.begin(), std::min_element(chosen.begin(), chosen.end()), chosen.end());
    } else {
        std::size_t from = 0;
        for (std::size_t corner : corners) {
            append_chord_subset(points, from, corner, chord_tolerance, max_span, chosen);
            from = corner;
        }
        append_chord_subset(points, from, n - 1, chord_tolerance, max_span, chosen);
        chosen.push_back(n - 1);
    }
    return chosen;
}

}  // namespace

int curve_segments(const ContourCurve& curve) {
    return static_cast<int>(curve.control_points.size()) - 3;
}

Vec2 evaluate_curve(const ContourCurve& curve, double u) {
    int segments = curve_segments(curve);
    int i = std::clamp(static_cast<int>(std::floor(u)), 0, segments - 1);
    return segment_point(curve, i, u - i);
}

namespace {

// How far the piece [x0, x1] of segment i strays from its chord (a bound):
// the offset from the chord's line is a cubic d(t) = t (1 − t) (p + q t) on
// the piece (zero at both ends, which lie on the line), found from its values
// at t = 1/3 and 2/3, and |d| <= max t (1 − t) · max(|p|, |p + q|) = max(|p|, |p + q|) / 4.
// A piece reaching beyond its chord's ends counts as straying by that much.
double chord_error(const ContourCurve& curve, int i, double x0, double x1) {
    const Vec2 a = segment_point(curve, i, x0), b = segment_point(curve, i, x1);
    const Vec2 m1 = segment_point(curve, i, x0 + (x1 - x0) / 3) - a;
    const Vec2 m2 = segment_point(curve, i, x0 + 2 * (x1 - x0) / 3) - a;
    const Vec2 chord = b - a;
    const double length = std::sqrt(dot(chord, chord));
    if (length <= 0) return 2 * std::sqrt(std::max(dot(m1, m1), dot(m2, m2)));
    const Vec2 u = chord / length;
    const double A = 4.5 * cross(u, m1), B = 4.5 * cross(u, m2);
    double error = std::max(std::abs(2 * A - B), std::abs(2 * B - A)) / 4;
    for (double t : {dot(u, m1), dot(u, m2)}) error = std::max({error, -t, t - length});
    return error;
}

// Pieces of equal parameter length for segment i, each within `limit` of its chord.
int chord_pieces(const ContourCurve& curve, int i, double limit) {
    constexpr int max_pieces = 64;
    const double whole = chord_error(curve, i, 0, 1);
    if (whole <= limit) return 1;
    int pieces = std::clamp(static_cast<int>(std::ceil(std::sqrt(whole / limit))), 2, max_pieces);
    for (;; pieces = std::min(2 * pieces, max_pieces)) {
        bool fits = true;
        for (int k = 0; k < pieces && fits; ++k)
            fits = chord_error(curve, i, static_cast<double>(k) / pieces, static_cast<double>(k + 1) / pieces) <= limit;
        if (fits || pieces == max_pieces) return pieces;
    }
}

// The curve through the chosen points, checked against every input point.
struct CurveCheck {
    double worst_squared = 0;        // largest squared distance of an input point to the curve
    std::vector<int> failing;        // positions of the spans with a point beyond the limit, or straying from the points
};

// Each span against its own input points, both ways, through a polyline of
// 8 pieces of each of its segments (its error from the curve is ~1/64 of the
// segment's chord error, far below the limit): every skipped point's
// distance to that polyline, and every interior polyline vertex's distance
// to the input polyline between the span's ends. Both nearest pieces are
// found by a pointer that only moves forward along the span (points and
// curve run the same way), on to the next piece while the point lies beyond
// the current one's end; the distance to the piece it stops at is never too
// small. A span leaving a corner must leave it towards its far end (the
// straight segment from the corner, towards the next control point, not
// back beyond it): else the span after it is split, which evens them out.
CurveCheck check_curve(const LaidOutCurve& laid, const std::vector<Vec2>& points, double limit) {
    CurveCheck check;
    const ContourCurve& curve = laid.curve;
    const std::size_t n = points.size();
    const double limit2 = limit * limit;
    auto at = [&](std::size_t i) { return points[i < n ? i : i - n]; };
    constexpr int per_segment = 8, max_pieces = 3 * per_segment;
    Vec2 fine[max_pieces + 1], along[max_pieces];
    double inverse_length2[max_pieces];
    for (std::size_t s = 0; s < laid.spans.size(); ++s) {
        const CurveSpan& span = laid.spans[s];
        const std::size_t from = span.from, to = span.to;
        if (span.corner_start && !span.straight) {
            const Vec2 corner = curve.control_points[static_cast<std::size_t>(span.first_segment)];
            const Vec2 leaving = curve.control_points[static_cast<std::size_t>(span.first_segment) + 3] - corner;
            if (dot(leaving, at(to) - corner) <= 0 && s + 1 < laid.spans.size())
                check.failing.push_back(static_cast<int>(laid.spans[s + 1].position));
        }
        if (span.corner_end && !span.straight) {
            const auto last = static_cast<std::size_t>(span.first_segment + span.segments - 1);
            const Vec2 corner = curve.control_points[last + 3];
            const Vec2 arriving = corner - curve.control_points[last];
            if (dot(arriving, corner - at(from)) <= 0 && s > 0)
                check.failing.push_back(static_cast<int>(laid.spans[s - 1].position));
        }
        if (to - from < 2 && span.segments == 1) continue;  // nothing skipped: the curve interpolates both ends
        const int pieces = per_segment * span.segments;
        fine[0] = at(from);
        fine[pieces] = at(to);
        for (int k = 1; k < pieces; ++k)
            fine[k] = segment_point(curve, span.first_segment + k / per_segment,
                                    static_cast<double>(k % per_segment) / per_segment);
        for (int k = 0; k < pieces; ++k) {
            along[k] = fine[k + 1] - fine[k];
            const double length2 = dot(along[k], along[k]);
            inverse_length2[k] = length2 > 0 ? 1 / length2 : 0;
        }
        double span_worst = 0;
        int f = 0;
        for (std::size_t k = from + 1; k < to; ++k) {
            const Vec2 p = at(k);
            // On to the next piece while p lies beyond this one's end.
            double t = dot(p - fine[f], along[f]) * inverse_length2[f];
            while (t > 1 && f < pieces - 1) {
                ++f;
                t = dot(p - fine[f], along[f]) * inverse_length2[f];
            }
            const Vec2 d = p - (fine[f] + along[f] * std::clamp(t, 0.0, 1.0));
            span_worst = std::max(span_worst, dot(d, d));
        }
        double stray = 0;
        std::size_t g = from;
        for (int k = 1; k < pieces; ++k) {
            const Vec2 q = fine[k];
            while (g + 1 < to) {
                const Vec2 edge = at(g + 1) - at(g);
                if (dot(q - at(g), edge) <= dot(edge, edge)) break;
                ++g;
            }
            stray = std::max(stray, segment_distance_squared(q, at(g), at(g + 1)));
        }
        check.worst_squared = std::max(check.worst_squared, span_worst);
        if (span_worst > limit2 || stray > limit2) check.failing.push_back(static_cast<int>(span.position));
    }
    std::sort(check.failing.begin(), check.failing.end());
    check.failing.erase(std::unique(check.failing.begin(), check.failing.end()), check.failing.end());
    return check;
}

// The ring or polyline: each span's exact start point, then the curve's
// points at chord error ≤ τ/4 (and the start of each further segment of a
// span next to a corner); a straight span between corners is its chord.
FittedContour discretise(LaidOutCurve laid, const std::vector<Vec2>& points, bool closed, double worst,
                         double tolerance) {
    FittedContour result;
    const std::size_t n = points.size();
    const ContourCurve& curve = laid.curve;
    for (const CurveSpan& span : laid.spans) {
        result.polyline.push_back(points[span.from < n ? span.from : span.from - n]);
        if (span.straight) continue;
        for (int s = span.first_segment; s < span.first_segment + span.segments; ++s) {
            if (s > span.first_segment) result.polyline.push_back(segment_point(curve, s, 0));
            const int pieces = chord_pieces(curve, s, tolerance / 4);
            for (int k = 1; k < pieces; ++k)
                result.polyline.push_back(segment_point(curve, s, static_cast<double>(k) / pieces));
        }
    }
    if (!closed) result.polyline.push_back(points.back());
    result.curve = std::move(laid.curve);
    result.max_deviation = worst;
    return result;
}

// Short spans (at most 2τ, then τ apart); last every point.
FittedContour fit_short_spans(const std::vector<Vec2>& points, bool closed, double tolerance,
                              const std::vector<std::size_t>& corners) {
    const std::size_t n = points.size();
    const double limit = tolerance / 2;
    const double chord_tolerances[] = {tolerance / 8, tolerance / 32};
    const double spans[] = {2 * tolerance, tolerance};
    for (int attempt = 0; attempt < 2; ++attempt) {
        std::vector<std::size_t> chosen =
            corners.empty() ? chord_subset(points, closed, chord_tolerances[attempt], spans[attempt])
                            : piecewise_chord_subset(points, closed, corners, chord_tolerances[attempt], spans[attempt]);
        balance_corner_spans(points, closed, corners, corner_cluster_radius(tolerance), chord_tolerances[attempt], chosen);
        keep_enough_points(n, closed, corners, chosen);
        LaidOutCurve laid = interpolate_chosen(points, chosen, corners, closed);
        const CurveCheck check = check_curve(laid, points, limit);
        if (check.failing.empty())
            return discretise(std::move(laid), points, closed, std::sqrt(check.worst_squared), tolerance);
    }
    std::vector<std::size_t> every(n);
    for (std::size_t i = 0; i < n; ++i) every[i] = i;
    balance_corner_spans(points, closed, corners, corner_cluster_radius(tolerance), exact_chord_tolerance(tolerance), every);
    LaidOutCurve laid = interpolate_chosen(points, every, corners, closed);
    const CurveCheck check = check_curve(laid, points, limit);
    return discretise(std::move(laid), points, closed, std::sqrt(check.worst_squared), tolerance);
}

// The fit through `chosen` graded (at corners the uniform cubic does not
// break at), with the spans that stray split a few times over; if they still
// stray, short spans.
FittedContour fit_graded(const std::vector<Vec2>& points, bool closed, double tolerance,
                         std::vector<std::size_t> chosen, const std::vector<std::size_t>& corners) {
    const std::size_t n = points.size();
    const double limit = tolerance / 2;
    grade_subset(points, closed, 2 * tolerance, chosen, corners);
    keep_enough_points(n, closed, corners, chosen);
    for (int round = 0; round < 4; ++round) {
        LaidOutCurve laid = interpolate_chosen(points, chosen, corners, closed);
        const CurveCheck check = check_curve(laid, points, limit);
        if (check.failing.empty())
            return discretise(std::move(laid), points, closed, std::sqrt(check.worst_squared), tolerance);
        if (!split_spans(n, closed, check.failing, chosen)) break;
    }
    return fit_short_spans(points, closed, tolerance, corners);
}

}  // namespace

FittedContour fit_contour_from_subset(const std::vector<Vec2>& points, bool closed, double tolerance,
                                      std::vector<std::size_t> chosen) {
    const std::vector<std::size_t> corners = contour_corners(points, closed, tolerance);
    if (!corners.empty()) {
        chosen = piecewise_chord_subset(points, closed, corners, tolerance / 8, 0, closed ? &chosen : nullptr);
        balance_corner_spans(points, closed, corners, corner_cluster_radius(tolerance), tolerance / 8, chosen);
    } else if (closed) {
        balance_closing_span(points, tolerance / 8, chosen);
    }
    return fit_graded(points, closed, tolerance, std::move(chosen), corners);
}

FittedContour fit_contour_exact_where(const std::vector<Vec2>& points, double tolerance,
                                      const std::vector<std::size_t>& chosen,
                                      const std::vector<bool>& near_spans) {
    const std::size_t n = points.size(), m = chosen.size();
    const std::vector<std::size_t> corners = contour_corners(points, true, tolerance);
    // Far from the other boundaries, the chord subset (of each piece between corners).
    std::vector<std::size_t> mixed =
        corners.empty() ? chosen : piecewise_chord_subset(points, true, corners, tolerance / 8, 0, &chosen);
    // Near them, every point.
    std::vector<std::size_t> every;
    for (std::size_t k = 0; k < m; ++k) {
        const std::size_t from = chosen[k], to = k + 1 < m ? chosen[k + 1] : n;  // chosen[0] is 0
        if (near_spans[k] || near_spans[(k + 1) % m] || near_spans[(k + m - 1) % m])
            for (std::size_t i = from; i < to; ++i) every.push_back(i);
    }
    std::vector<std::size_t> all;
    all.reserve(mixed.size() + every.size());
    std::set_union(mixed.begin(), mixed.end(), every.begin(), every.end(), std::back_inserter(all));
    balance_corner_spans(points, true, corners, corner_cluster_radius(tolerance), exact_chord_tolerance(tolerance), all);
    return fit_graded(points, true, tolerance, std::move(all), corners);
}

FittedContour fit_contour(const std::vector<Vec2>& points, bool closed, double tolerance, SpanLength spans_by) {
    if (spans_by == SpanLength::short_spans)
        return fit_short_spans(points, closed, tolerance, contour_corners(points, closed, tolerance));
    return fit_contour_from_subset(points, closed, tolerance, chord_subset(points, closed, tolerance / 8, 0));
}

}  // namespace lamina
