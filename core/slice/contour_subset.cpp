// Chord-limited subsets of a contour's points (the cone of admissible chord
// directions), their grading at corners and between spans, and span splits.
#include "core/slice/contour_subset.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/geometry/segment_distance.hpp"

namespace lamina {
namespace {

// The directions from a span's start whose rays pass within the chord
// tolerance of every point seen so far, each on its near side (positive
// projection): an angular interval, kept as its clockwise and
// counter-clockwise bounding vectors.
class ChordCone {
public:
    // Whether the ray in direction v (any length) lies within the cone.
    bool admits(Vec2 v) const {
        if (!bounded_) return true;
        return cross(clockwise_, v) >= 0 && cross(v, counter_clockwise_) >= 0;
    }

    // Narrows the cone to the rays passing within the tolerance of the point
    // at offset v (squared length `length2`) from the start. The rays
    // tangent to the tolerance's circle round it run along v·w ± v⊥·τ with
    // w = √(|v|² − τ²) (bounds need no normalising: only the signs of cross
    // products are read). False when the cone became empty.
    bool narrow(Vec2 v, double length2, double tolerance) {
        const double tolerance2 = tolerance * tolerance;
        if (length2 <= tolerance2) return true;  // within the tolerance of the start itself
        const double w = std::sqrt(length2 - tolerance2);
        const Vec2 ccw{v.x * w - v.y * tolerance, v.x * tolerance + v.y * w};
        const Vec2 cw{v.x * w + v.y * tolerance, -v.x * tolerance + v.y * w};
        if (!bounded_) {
            clockwise_ = cw;
            counter_clockwise_ = ccw;
            bounded_ = true;
            return true;
        }
        // Every narrowing point was admitted, so all the bounds lie within a
        // quarter turn of each other and the cross products order them.
        if (cross(counter_clockwise_, ccw) < 0) counter_clockwise_ = ccw;
        if (cross(clockwise_, cw) > 0) clockwise_ = cw;
        return cross(clockwise_, counter_clockwise_) >= 0;
    }

private:
    bool bounded_ = false;
    Vec2 clockwise_{0, 0}, counter_clockwise_{0, 0};
};

}  // namespace

namespace {

// The greedy pass from index `first` to `last` (last may be ≥ n: wrapped),
// `last` itself not pushed; every chosen index below n + first.
void chord_pass(const std::vector<Vec2>& points, std::size_t first, std::size_t last, double chord_tolerance,
                double max_span, std::vector<std::size_t>& chosen) {
    const std::size_t n = points.size();
    auto at = [&](std::size_t i) { return points[i < n ? i : i - n]; };
    const double max_span2 = max_span > 0 ? max_span * max_span : std::numeric_limits<double>::infinity();
    std::size_t anchor = first;
    while (anchor < last) {
        const Vec2 start = at(anchor);
        ChordCone cone;
        // The candidate end must lie at least as far from the start as every
        // skipped point, so that each projects inside the chord.
        double farthest2 = 0;
        std::size_t next = anchor + 1;
        {
            const Vec2 v = at(next) - start;
            const double d2 = dot(v, v);
            farthest2 = d2;
            bool open = cone.narrow(v, d2, chord_tolerance);
            for (std::size_t candidate = anchor + 2; open && candidate <= last; ++candidate) {
                const Vec2 w = at(candidate) - start;
                const double e2 = dot(w, w);
                if (e2 > max_span2 || e2 < farthest2 || !cone.admits(w)) break;
                next = candidate;
                farthest2 = e2;
                open = cone.narrow(w, e2, chord_tolerance);
            }
        }
        if (next < last) chosen.push_back(next);
        anchor = next;
    }
}

}  // namespace

std::vector<std::size_t> chord_subset(const std::vector<Vec2>& points, bool closed,
                                      double chord_tolerance, double max_span) {
    const std::size_t n = points.size();
    std::vector<std::size_t> chosen{0};
    if (n < 2) return chosen;
    const std::size_t end = closed ? n : n - 1;  // closed: index n is point 0 again
    chord_pass(points, 0, end, chord_tolerance, max_span, chosen);
    if (!closed) chosen.push_back(end);
    return chosen;
}

void append_chord_subset(const std::vector<Vec2>& points, std::size_t from, std::size_t to,
                         double chord_tolerance, double max_span, std::vector<std::size_t>& chosen) {
    const std::size_t n = points.size();
    chosen.push_back(from < n ? from : from - n);
    const std::size_t before = chosen.size();
    chord_pass(points, from, to, chord_tolerance, max_span, chosen);
    for (std::size_t k = before; k < chosen.size(); ++k)
        if (chosen[k] >= n) chosen[k] -= n;
}

namespace {

// A closed subset whose last span was cut beyond point n − 1 (it starts
// past 0): those indices taken mod n and moved to the front.
void wrap_increasing(std::size_t n, std::vector<std::size_t>& chosen) {
    const auto wrapped = std::find_if(chosen.begin(), chosen.end(), [n](std::size_t i) { return i >= n; });
    if (wrapped == chosen.end()) return;
    for (auto it = wrapped; it != chosen.end(); ++it) *it -= n;
    std::rotate(chosen.begin(), wrapped, chosen.end());
}

// Distances from a span's start (length `length`) at which to cut it so that
// its pieces grow from at most `start_piece` at the start and `end_piece` at
// the end, doubling piece by piece, and the middle piece is no longer than
// either neighbour's double.
std::vector<double> graded_cuts(double length, double start_piece, double end_piece) {
    std::vector<double> from_start, from_end;
    double left = 0, right = length;
    for (;;) {
        const double remaining = right - left, smaller = std::min(start_piece, end_piece);
        if (remaining <= smaller) break;
        if (remaining <= 2 * smaller) {
            from_start.push_back(left + remaining / 2);
            break;
        }
        if (start_piece <= end_piece) {
            left += start_piece;
            from_start.push_back(left);
            start_piece *= 2;
        } else {
            right -= end_piece;
            from_end.push_back(right);
            end_piece *= 2;
        }
    }
    from_start.insert(from_start.end(), from_end.rbegin(), from_end.rend());
    return from_start;
}

}  // namespace

void grade_subset(const std::vector<Vec2>& points, bool closed, double corner_span,
                  std::vector<std::size_t>& chosen, const std::vector<std::size_t>& corners) {
    const std::size_t n = points.size(), m = chosen.size();
    const std::size_t spans = closed ? m : m - 1;
    if (m < 2 || spans < 2) return;
    auto end_of = [&](std::size_t k) { return k + 1 < m ? chosen[k + 1] : chosen[0] + n; };
    auto at = [&](std::size_t i) { return points[i < n ? i : i - n]; };
    std::vector<double> length(spans);
    for (std::size_t k = 0; k < spans; ++k) length[k] = norm(at(end_of(k)) - at(chosen[k]));
    // The longest piece allowed at each vertex: corner_span / θ at a turn of
    // θ (at least corner_span), and twice the shorter span meeting there
    // (counted as at least corner_span / 2). Open ends and corners: no limit.
    const double floor = corner_span / 2;
    std::vector<double> at_vertex(m, std::numeric_limits<double>::infinity());
    for (std::size_t v = closed ? 0 : 1; v < (closed ? m : m - 1); ++v) {
        if (std::binary_search(corners.begin(), corners.end(), chosen[v])) continue;
        const std::size_t in = v > 0 ? v - 1 : spans - 1, out = v;
        const Vec2 a = at(end_of(in)) - at(chosen[in]), b = at(end_of(out)) - at(chosen[out]);
        const double turn = std::atan2(std::abs(cross(a, b)), dot(a, b));
        const double corner = corner_span * std::max(1.0, 1 / std::max(turn, 1e-12));
        at_vertex[v] = std::min(corner, 2 * std::max(std::min(length[in], length[out]), floor));
    }
    std::vector<std::size_t> graded;
    graded.reserve(m);
    for (std::size_t k = 0; k < spans; ++k) {
        const std::size_t from = chosen[k], to = end_of(k);
        graded.push_back(from);
        const double start_piece = at_vertex[k], end_piece = at_vertex[k + 1 < m ? k + 1 : 0];
        if (to - from < 2 || length[k] <= std::min(start_piece, end_piece)) continue;
        // Each cut at the first point at least that far from the span's start.
        const Vec2 origin = at(from);
        std::size_t i = from + 1;
        for (double cut : graded_cuts(length[k], start_piece, end_piece)) {
            while (i < to && norm(at(i) - origin) < cut) ++i;
            if (i >= to) break;
            if (i != graded.back()) graded.push_back(i);
        }
    }
    if (!closed) graded.push_back(chosen.back());
    chosen = std::move(graded);
    wrap_increasing(n, chosen);
}

namespace {

// Whether every point strictly between `from` and `to` (to > from; either
// may be ≥ n: wrapped) lies within `chord_tolerance` of their chord.
bool chord_holds(const std::vector<Vec2>& points, std::size_t from, std::size_t to, double chord_tolerance) {
    const std::size_t n = points.size();
    auto at = [&](std::size_t i) { return points[i < n ? i : i - n]; };
    const Vec2 p = at(from), q = at(to);
    for (std::size_t k = from + 1; k < to; ++k)
        if (segment_distance_squared(at(k), p, q) > chord_tolerance * chord_tolerance) return false;
    return true;
}

// The point strictly between `from` and `to` (wrapped as above) whose
// distances to both are most nearly equal; `from` when none lies between.
std::size_t even_split(const std::vector<Vec2>& points, std::size_t from, std::size_t to) {
    const std::size_t n = points.size();
    auto at = [&](std::size_t i) { return points[i < n ? i : i - n]; };
    std::size_t best = from;
    double best_gap = std::numeric_limits<double>::infinity();
    for (std::size_t i = from + 1; i < to; ++i) {
        const double gap = std::abs(norm(at(i) - at(from)) - norm(at(to) - at(i)));
        if (gap < best_gap) {
            best_gap = gap;
            best = i;
        }
    }
    return best;
}

}  // namespace

void balance_closing_span(const std::vector<Vec2>& points, double chord_tolerance,
                          std::vector<std::size_t>& chosen) {
    const std::size_t n = points.size(), m = chosen.size();
    if (m < 3) return;
    const std::size_t first = chosen[m - 2], middle = chosen[m - 1];
    const Vec2 a = points[first], b = points[0];
    if (2 * norm(b - points[middle]) >= norm(points[middle] - a)) return;  // not short
    // The last two spans, from chosen[m − 2] round to point 0, split where
    // the distances to both ends are most nearly equal, if both halves
    // still hold their points within the chord tolerance.
    const std::size_t best = even_split(points, first, n);  // middle lies between: some point does
    if (chord_holds(points, first, best, chord_tolerance) && chord_holds(points, best, n, chord_tolerance))
        chosen[m - 1] = best;
}

void balance_corner_spans(const std::vector<Vec2>& points, bool closed, const std::vector<std::size_t>& corners,
                          double cluster_radius, double chord_tolerance, std::vector<std::size_t>& chosen) {
    const std::size_t n = points.size(), m = chosen.size();
    if (m < 3 || corners.empty()) return;
    std::vector<bool> alive(m, true), corner(m, false);
    for (std::size_t k = 0; k < m; ++k) corner[k] = std::binary_search(corners.begin(), corners.end(), chosen[k]);
    // The next live position from p in direction step (±1), if any.
    auto next_alive = [&](std::size_t p, int step) -> std::optional<std::size_t> {
        std::size_t q = p;
        for (std::size_t steps = 1; steps < m; ++steps) {
            if (step > 0) {
                if (q + 1 == m && !closed) return std::nullopt;
                q = q + 1 == m ? 0 : q + 1;
            } else {
                if (q == 0 && !closed) return std::nullopt;
                q = q == 0 ? m - 1 : q - 1;
            }
            if (alive[q]) return q;
        }
        return std::nullopt;
    };
    for (std::size_t p = 0; p < m; ++p) {
        if (!corner[p]) continue;
        for (int step : {+1, -1}) {
            // The corner's cluster.
            for (auto near = next_alive(p, step); near && !corner[*near];) {
                const Vec2 d = points[chosen[*near]] - points[chosen[p]];
                if (dot(d, d) > cluster_radius * cluster_radius) break;
                alive[*near] = false;
                near = next_alive(*near, step);
            }
            const auto near = next_alive(p, step);
            if (!near || corner[*near]) continue;
            const auto far = next_alive(*near, step);
            if (!far || *far == p) continue;
            const Vec2 c = points[chosen[p]], a = points[chosen[*near]], b = points[chosen[*far]];
            if (2 * norm(a - c) >= norm(b - a)) continue;
            // The stretch from the corner to the far point, in the contour's direction.
            const std::size_t lo = step > 0 ? chosen[p] : chosen[*far];
            std::size_t hi = step > 0 ? chosen[*far] : chosen[p];
            if (hi <= lo) hi += n;
            if (chord_holds(points, lo, hi, chord_tolerance)) {
                alive[*near] = false;
                continue;
            }
            const std::size_t best = even_split(points, lo, hi);
            if (best != lo && chord_holds(points, lo, best, chord_tolerance) &&
                chord_holds(points, best, hi, chord_tolerance))
                chosen[*near] = best < n ? best : best - n;
        }
    }
    std::size_t kept = 0;
    for (std::size_t k = 0; k < m; ++k)
        if (alive[k]) chosen[kept++] = chosen[k];
    chosen.resize(kept);
    // A point moved past n − 1 (taken mod n) is the smallest: increasing again.
    std::rotate(chosen.begin(), std::min_element(chosen.begin(), chosen.end()), chosen.end());
}

bool split_spans(std::size_t point_count, bool closed, const std::vector<int>& spans,
                 std::vector<std::size_t>& chosen) {
    const std::size_t m = chosen.size();
    std::vector<bool> split(m, false);
    bool any = false;
    for (int s : spans) {
        const auto k = static_cast<std::size_t>(s);
        const std::size_t to = k + 1 < m ? chosen[k + 1] : (closed ? chosen[0] + point_count : chosen[k]);
        if (to - chosen[k] >= 2) {
            split[k] = true;
            any = true;
        }
    }
    if (!any) return false;
    std::vector<std::size_t> result;
    result.reserve(m + spans.size());
    for (std::size_t k = 0; k < m; ++k) {
        result.push_back(chosen[k]);
        if (!split[k]) continue;
        const std::size_t to = k + 1 < m ? chosen[k + 1] : chosen[0] + point_count;
        result.push_back((chosen[k] + to) / 2);
    }
    chosen = std::move(result);
    wrap_increasing(point_count, chosen);
    return true;
}

}  // namespace lamina
