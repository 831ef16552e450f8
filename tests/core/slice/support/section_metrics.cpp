// The comparison of a layer with its exact section (see section_metrics.hpp).
// Regions are paired with exact regions by distance; a region or hole thinner
// than τ may instead appear as the touch feature it degenerates to; touches
// are matched by type, side and position within τ.
#include "tests/core/slice/support/section_metrics.hpp"
#include "tests/core/slice/support/case_text.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <optional>

namespace lamina::testing {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Plain √ rather than std::hypot: these run millions of times per layer.
double fast_distance(Vec2 p, Vec2 q) {
    const Vec2 d = p - q;
    return std::sqrt(dot(d, d));
}

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 ab = b - a;
    const double len2 = dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return fast_distance(p, a + ab * t);
}

double ring_distance(Vec2 p, const Ring& ring) {
    double best = kInf;
    for (std::size_t k = 0; k < ring.size(); ++k)
        best = std::min(best, segment_distance(p, ring[k], ring[(k + 1) % ring.size()]));
    return best;
}

// Points along a polyline's edges at most `spacing` apart (vertices included).
std::vector<Vec2> densify(const std::vector<Vec2>& points, bool closed, double spacing) {
    std::vector<Vec2> out;
    const std::size_t edges = closed ? points.size() : (points.empty() ? 0 : points.size() - 1);
    for (std::size_t k = 0; k < edges; ++k) {
        const Vec2 a = points[k], b = points[(k + 1) % points.size()];
        const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(distance(a, b) / spacing)));
        for (std::size_t s = 0; s < n; ++s) out.push_back(a + (b - a) * (static_cast<double>(s) / static_cast<double>(n)));
    }
    if (!closed && !points.empty()) out.push_back(points.back());
    if (points.size() == 1) out = points;
    return out;
}

// Every k-th point, so that about `count` remain: the pairing below is coarse
// (the Hausdorff distance checks every point), and a sampled analytic curve
// has thousands of pieces.
std::vector<Vec2> thinned(std::vector<Vec2> points, std::size_t count) {
    if (points.size() <= 2 * count) return points;
    const std::size_t stride = points.size() / count;
    std::vector<Vec2> out;
    for (std::size_t k = 0; k < points.size(); k += stride) out.push_back(points[k]);
    return out;
}

// Farthest distance from the exact loop's points to the ring (coarse: for pairing).
double loop_to_ring(const ExactLoop& loop, const Ring& ring) {
    double worst = 0;
    for (Vec2 p : thinned(loop.sample(loop.length() / 96), 96)) worst = std::max(worst, ring_distance(p, ring));
    return worst;
}

// The distance to exact curves: their segments (a sampled analytic curve has
// thousands) in a bucket grid, their arcs measured one by one.
class ExactCurveDistance {
public:
    ExactCurveDistance(const std::vector<const ExactLoop*>& loops, double cell_size) : segments_(cell_size) {
        for (const ExactLoop* loop : loops)
            for (const CurvePiece& piece : loop->pieces) {
                if (piece.is_arc) arcs_.push_back(&piece);
                else segments_.add({piece.a, piece.b}, false);
            }
    }
    double operator()(Vec2 p) const {
        double best = segments_.distance(p);
        for (const CurvePiece* arc : arcs_) best = std::min(best, arc->distance(p));
        return best;
    }

private:
    PolylineDistance segments_;
    std::vector<const CurvePiece*> arcs_;
};

double ring_to_loop(const Ring& ring, const ExactLoop& loop) {
    double worst = 0;
    for (Vec2 p : thinned(ring, 96)) worst = std::max(worst, loop.distance(p));
    return worst;
}

bool is_optional(const std::optional<Thinness>& thin, double tolerance) {
    return thin && thin->thickness <= tolerance;
}

const char* name(TouchType t) { return t == TouchType::point ? "point" : t == TouchType::line ? "line" : "curve"; }
const char* name(MaterialSide s) { return s == MaterialSide::above ? "above" : "below"; }

std::string describe(const Touch& t) {
    std::string out = std::string(name(t.type)) + " touch (material " + name(t.side) + ")";
    if (t.points.empty()) return out + " without points";
    if (t.type == TouchType::point) return out + " at " + point_text(t.points[0]);
    if (t.type == TouchType::line) return out + " from " + point_text(t.points.front()) + " to " + point_text(t.points.back());
    return out + " through " + std::to_string(t.points.size()) + " points starting " + point_text(t.points[0]);
}

// How far the output touch is from the exact one (∞ when of another type).
double touch_distance(const Touch& got, const ExactTouch& want, double tolerance) {
    if (got.type != want.type || got.points.empty()) return kInf;
    switch (want.type) {
        case TouchType::point: return distance(got.points[0], want.points[0]);
        case TouchType::line: {
            if (got.points.size() != 2) return kInf;
            const double same = std::max(distance(got.points[0], want.points[0]), distance(got.points[1], want.points[1]));
            const double swapped = std::max(distance(got.points[0], want.points[1]), distance(got.points[1], want.points[0]));
            return std::min(same, swapped);
        }
        case TouchType::curve: {
            if (!want.curve) return kInf;
            const std::vector<const ExactLoop*> exact{&*want.curve};
            Ring polyline = got.points;
            const Hausdorff h = hausdorff({&polyline}, exact, tolerance / 8);
            return h.value();
        }
    }
    return kInf;
}

void check_rings(const Layer& layer, std::vector<std::string>& out) {
    for (std::size_t i = 0; i < layer.regions.size(); ++i) {
        const Region& r = layer.regions[i];
        const std::string where = "region " + std::to_string(i);
        auto check_ring = [&](const Ring& ring, const std::string& what, bool outer) {
            if (ring.size() < 3) {
                out.push_back(where + " " + what + " has " + std::to_string(ring.size()) + " points (need >= 3)");
                return;
            }
            for (Vec2 p : ring)
                if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
                    out.push_back(where + " " + what + " has a non-finite point");
                    return;
                }
            if (ring.front() == ring.back()) out.push_back(where + " " + what + " repeats its first point at the end");
            const double a = signed_area(ring);
            if (outer && !(a > 0))
                out.push_back(where + " outer ring is not counter-clockwise (signed area " + number_text(a) + ")");
            if (!outer && !(a < 0)) out.push_back(where + " " + what + " is not clockwise (signed area " + number_text(a) + ")");
        };
        check_ring(r.outer, "outer ring", true);
        for (std::size_t k = 0; k < r.holes.size(); ++k) {
            const std::string what = "hole " + std::to_string(k);
            check_ring(r.holes[k], what, false);
            if (r.outer.size() < 3) continue;
            for (Vec2 p : r.holes[k])
                if (!point_in_ring(p, r.outer)) {
                    out.push_back(where + " " + what + " has the point " + point_text(p) + " outside its outer ring");
                    break;
                }
        }
    }
}

struct Pairing {
    std::vector<std::string> problems;
    std::vector<ExactTouch> required_touches;     // features of vanished regions and holes
    std::vector<const ExactLoop*> present_loops;  // exact loops the output must follow
    double expected_area = 0;
    double vanished_area = 0;
};

void pair_holes(const Region& got, const ExactRegion& want, double tolerance, Pairing& p) {
    std::size_t required = 0, optional = 0;
    for (const ExactHole& h : want.holes) (is_optional(h.thin, tolerance) ? optional : required) += 1;
    std::vector<bool> matched(want.holes.size(), false);
    for (const Ring& ring : got.holes) {
        double best = kInf;
        std::size_t best_k = 0;
        for (std::size_t k = 0; k < want.holes.size(); ++k) {
            const double d = ring_to_loop(ring, want.holes[k].loop);
            if (d < best) best = d, best_k = k;
        }
        if (best < kInf) matched[best_k] = true;
    }
    if (got.holes.size() < required || got.holes.size() > required + optional)
        p.problems.push_back("region " + want.description + ": expected " + std::to_string(required) +
                             (optional > 0 ? " to " + std::to_string(required + optional) : std::string()) +
                             " hole(s), got " + std::to_string(got.holes.size()));
    for (std::size_t k = 0; k < want.holes.size(); ++k) {
        const ExactHole& h = want.holes[k];
        const bool vanished = !matched[k] && is_optional(h.thin, tolerance) && got.holes.size() < want.holes.size();
        if (vanished) {
            p.required_touches.push_back(h.thin->feature);
            p.vanished_area += -h.loop.signed_area();
            p.expected_area -= h.loop.signed_area();  // the hole's area is material now
        } else {
            p.present_loops.push_back(&h.loop);
        }
    }
}

Pairing pair_regions(const Layer& layer, const ExactSection& exact, double tolerance) {
    Pairing p;
    const std::size_t n_exact = exact.regions.size();
    std::vector<std::vector<std::size_t>> assigned(n_exact);
    for (std::size_t i = 0; i < layer.regions.size(); ++i) {
        const Region& got = layer.regions[i];
        double best = kInf;
        std::size_t best_j = 0;
        for (std::size_t j = 0; j < n_exact; ++j) {
            const double d = ring_to_loop(got.outer, exact.regions[j].outer);
            if (d < best) best = d, best_j = j;
        }
        if (best == kInf) {
            p.problems.push_back("spurious region " + std::to_string(i) + " (area " + number_text(region_area(got)) +
                                 ", first point " + (got.outer.empty() ? std::string("-") : point_text(got.outer[0])) +
                                 "): the exact section has no region");
            continue;
        }
        assigned[best_j].push_back(i);
    }
    for (std::size_t j = 0; j < n_exact; ++j) {
        const ExactRegion& want = exact.regions[j];
        const std::vector<std::size_t>& got = assigned[j];
        if (got.empty()) {
            bool merged = false;
            if (exact.regions_may_merge)
                for (const Region& r : layer.regions) merged = merged || loop_to_ring(want.outer, r.outer) <= tolerance;
            if (merged) {
                p.present_loops.push_back(&want.outer);
                p.expected_area += want.area();
            } else if (is_optional(want.thin, tolerance)) {
                p.required_touches.push_back(want.thin->feature);
                p.vanished_area += want.area();
            } else {
                p.problems.push_back("missing region: " + want.description + " (area " + number_text(want.area()) +
                                     "): no output region is near it");
            }
            continue;
        }
        p.present_loops.push_back(&want.outer);
        p.expected_area += want.area();
        if (got.size() > 1) {
            std::string areas;
            for (std::size_t i : got) areas += (areas.empty() ? "" : ", ") + number_text(region_area(layer.regions[i]));
            p.problems.push_back("region " + want.description + " came out as " + std::to_string(got.size()) +
                                 " regions (areas " + areas + ")");
            for (const ExactHole& h : want.holes) p.present_loops.push_back(&h.loop);
            continue;
        }
        const Region& region = layer.regions[got[0]];
        if (region.planar != want.planar)
            p.problems.push_back("region " + want.description + ": planar flag expected " +
                                 (want.planar ? "true" : "false") + ", got " + (region.planar ? "true" : "false"));
        pair_holes(region, want, tolerance, p);
    }
    return p;
}

void check_touches(const Layer& layer, const ExactSection& exact, double tolerance,
                   std::vector<ExactTouch> required, std::vector<std::string>& out) {
    for (const ExactTouch& t : exact.touches) required.push_back(t);
    std::vector<ExactTouch> tolerated;
    for (const ExactTouch& t : exact.tolerated_touches)
        if (t.gap <= tolerance) tolerated.push_back(t);
    std::vector<bool> required_found(required.size(), false), tolerated_used(tolerated.size(), false);
    for (const Touch& got : layer.touches) {
        const std::size_t needed = got.type == TouchType::point ? 1 : 2;
        if (got.points.size() < needed || (got.type == TouchType::line && got.points.size() != 2)) {
            out.push_back("malformed " + describe(got) + " (" + std::to_string(got.points.size()) + " points)");
            continue;
        }
        auto take = [&](std::vector<ExactTouch>& list, std::vector<bool>& used) {
            for (std::size_t k = 0; k < list.size(); ++k)
                if (!used[k] && list[k].side == got.side && touch_distance(got, list[k], tolerance) <= tolerance) {
                    used[k] = true;
                    return true;
                }
            return false;
        };
        if (take(required, required_found) || take(tolerated, tolerated_used)) continue;
        std::string nearest;
        double best = kInf;
        for (const ExactTouch& want : required) {
            const double d = touch_distance(got, want, tolerance);
            if (d < best) best = d, nearest = want.describe();
        }
        out.push_back("unexpected " + describe(got) +
                      (nearest.empty() ? std::string()
                                       : " (nearest expected: " + nearest + ", " + number_text(best) + " mm away, τ=" +
                                             number_text(tolerance) + ")"));
    }
    for (std::size_t k = 0; k < required.size(); ++k)
        if (!required_found[k]) out.push_back("missing " + required[k].describe());
}

}  // namespace

double region_area(const Region& region) {
    double area = std::abs(signed_area(region.outer));
    for (const Ring& h : region.holes) area -= std::abs(signed_area(h));
    return area;
}

bool point_in_ring(Vec2 p, const Ring& ring) {
    bool inside = false;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        const Vec2 a = ring[i], b = ring[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
    }
    return inside;
}

PolylineDistance::PolylineDistance(double cell_size) : cell_(cell_size) {}

void PolylineDistance::add(const std::vector<Vec2>& points, bool closed) {
    const std::size_t edges = closed ? points.size() : (points.empty() ? 0 : points.size() - 1);
    for (std::size_t k = 0; k < std::max<std::size_t>(edges, points.size() == 1 ? 1 : 0); ++k) {
        const Segment s{points[k], points[(k + 1) % points.size()]};
        const std::size_t index = segments_.size();
        segments_.push_back(s);
        // Bucket the segment into the 3 × 3 cells around points along it one
        // cell apart: every point of it is within half a cell of such a point,
        // so every cell it passes through is among them.
        std::vector<long long> keys;
        const auto n = static_cast<std::size_t>(std::ceil(fast_distance(s.a, s.b) / cell_)) + 1;
        for (std::size_t q = 0; q <= n; ++q) {
            const Vec2 at = s.a + (s.b - s.a) * (static_cast<double>(q) / static_cast<double>(n));
            const long long ix = cell_of(at.x), iy = cell_of(at.y);
            for (long long dx = -1; dx <= 1; ++dx)
                for (long long dy = -1; dy <= 1; ++dy) keys.push_back(key(ix + dx, iy + dy));
        }
        std::sort(keys.begin(), keys.end());
        keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
        for (long long cell_key : keys) buckets_[cell_key].push_back(index);
    }
}

double PolylineDistance::brute_force(Vec2 p) const {
    double best = kInf;
    for (const Segment& s : segments_) best = std::min(best, segment_distance(p, s.a, s.b));
    return best;
}

double PolylineDistance::distance(Vec2 p) const {
    if (segments_.empty()) return kInf;
    const long long cx = cell_of(p.x), cy = cell_of(p.y);
    double best = kInf;
    constexpr long long kMaxRing = 24;
    for (long long k = 0; k <= kMaxRing; ++k) {
        for (long long ix = cx - k; ix <= cx + k; ++ix)
            for (long long iy = cy - k; iy <= cy + k; ++iy) {
                if (std::max(std::abs(ix - cx), std::abs(iy - cy)) != k) continue;
                auto it = buckets_.find(key(ix, iy));
                if (it == buckets_.end()) continue;
                for (std::size_t s : it->second)
                    best = std::min(best, segment_distance(p, segments_[s].a, segments_[s].b));
            }
        // Cells beyond ring k are at least k·cell away.
        if (best <= static_cast<double>(k) * cell_) return best;
    }
    return std::min(best, brute_force(p));
}

Hausdorff hausdorff(const std::vector<const Ring*>& output_rings, const std::vector<const ExactLoop*>& exact,
                    double spacing) {
    Hausdorff h;
    PolylineDistance to_output(std::max(spacing * 8, 1e-4));
    const ExactCurveDistance exact_distance(exact, std::max(spacing * 8, 1e-4));
    for (const Ring* ring : output_rings) {
        to_output.add(*ring, true);
        for (Vec2 p : densify(*ring, true, spacing)) {
            const double d = exact_distance(p);
            if (d > h.output_to_exact) h.output_to_exact = d, h.worst_output_point = p;
        }
    }
    for (const ExactLoop* loop : exact)
        for (Vec2 p : loop->sample(spacing)) {
            const double d = to_output.distance(p);
            if (d > h.exact_to_output) h.exact_to_output = d, h.worst_exact_point = p;
        }
    return h;
}

double band_area(const std::vector<const ExactLoop*>& exact, double tolerance) {
    double sum = 0;
    for (const ExactLoop* loop : exact) sum += loop->length() * 2 * tolerance;
    return sum;
}

std::vector<std::string> compare_layer(const Layer& layer, const ExactSection& exact, double tolerance) {
    std::vector<std::string> out;
    check_rings(layer, out);
    Pairing pairing = pair_regions(layer, exact, tolerance);
    out.insert(out.end(), pairing.problems.begin(), pairing.problems.end());
    check_touches(layer, exact, tolerance, pairing.required_touches, out);

    std::vector<const Ring*> rings;
    for (const Region& r : layer.regions) {
        rings.push_back(&r.outer);
        for (const Ring& h : r.holes) rings.push_back(&h);
    }
    if (!rings.empty() && !pairing.present_loops.empty()) {
        const Hausdorff h = hausdorff(rings, pairing.present_loops, tolerance / 10);
        if (h.output_to_exact > tolerance)
            out.push_back("Hausdorff distance " + number_text(h.output_to_exact) + " > τ=" + number_text(tolerance) +
                          ": output point " + point_text(h.worst_output_point) + " is that far from every exact curve");
        if (h.exact_to_output > tolerance)
            out.push_back("Hausdorff distance " + number_text(h.exact_to_output) + " > τ=" + number_text(tolerance) +
                          ": exact curve point " + point_text(h.worst_exact_point) + " is that far from every output ring");
    }
    double got_area = 0;
    for (const Region& r : layer.regions) got_area += region_area(r);
    const double band = band_area(pairing.present_loops, tolerance) + pairing.vanished_area;
    if (std::abs(got_area - pairing.expected_area) > band)
        out.push_back("area " + number_text(got_area) + " differs from the exact " + number_text(pairing.expected_area) + " by " +
                      number_text(std::abs(got_area - pairing.expected_area)) + " > the τ-band's area " + number_text(band));
    return out;
}

}  // namespace lamina::testing
