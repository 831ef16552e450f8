// Nearest-segment distances by a box tree (see segment_distance.hpp).
#include "bench/compare/lib/segment_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/segment_distance.hpp"

namespace lamina::compare {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kLeafSize = 8;

// Squared distance from p to the box [lo, hi] (0 inside).
double box_distance2(Vec2 p, Vec2 lo, Vec2 hi) {
    const double dx = std::max({lo.x - p.x, 0.0, p.x - hi.x});
    const double dy = std::max({lo.y - p.y, 0.0, p.y - hi.y});
    return dx * dx + dy * dy;
}

// The farthest point of the edge [a, b] from `to`, given the distances da,
// db of its ends, where it can beat `worst`: the distance is 1-Lipschitz, so
// no point of an edge of length L gets farther than (da + db + L) / 2; edges
// that cannot beat `worst` are skipped, the others halved until they are no
// longer than `spacing` (then both ends count: as with samples that far apart).
void farthest_on_edge(Vec2 a, Vec2 b, double da, double db, const SegmentDistance& to, double spacing,
                      double& worst) {
    worst = std::max({worst, da, db});
    const double length = distance(a, b);
    if (length <= spacing || (da + db + length) / 2 <= worst) return;
    const Vec2 m = (a + b) * 0.5;
    const double dm = to.distance(m);
    farthest_on_edge(a, m, da, dm, to, spacing, worst);
    farthest_on_edge(m, b, dm, db, to, spacing, worst);
}

}  // namespace

double farthest_sample(const std::vector<const Ring*>& from, const SegmentDistance& to, double spacing) {
    double worst = 0;
    for (const Ring* ring : from) {
        if (ring->empty()) continue;
        std::vector<double> d(ring->size());
        for (std::size_t k = 0; k < ring->size(); ++k) d[k] = to.distance((*ring)[k]);
        for (std::size_t k = 0; k < ring->size(); ++k) {
            const std::size_t next = (k + 1) % ring->size();
            farthest_on_edge((*ring)[k], (*ring)[next], d[k], d[next], to, spacing, worst);
        }
    }
    return worst;
}

void SegmentDistance::add(const std::vector<Vec2>& points, bool closed) {
    if (points.size() == 1) segments_.push_back({points[0], points[0]});
    const std::size_t edges = closed ? points.size() : (points.empty() ? 0 : points.size() - 1);
    if (points.size() < 2) return;
    for (std::size_t k = 0; k < edges; ++k) segments_.push_back({points[k], points[(k + 1) % points.size()]});
}

void SegmentDistance::build() {
    nodes_.clear();
    if (!segments_.empty()) build_node(0, segments_.size());
}

std::size_t SegmentDistance::build_node(std::size_t first, std::size_t count) {
    const std::size_t index = nodes_.size();
    nodes_.emplace_back();
    Vec2 lo{kInf, kInf}, hi{-kInf, -kInf};
    for (std::size_t k = first; k < first + count; ++k)
        for (Vec2 p : {segments_[k].a, segments_[k].b}) {
            lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
            hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
        }
    nodes_[index].lo = lo;
    nodes_[index].hi = hi;
    if (count <= kLeafSize) {
        nodes_[index].first = first;
        nodes_[index].count = count;
        return index;
    }
    const bool along_x = hi.x - lo.x >= hi.y - lo.y;
    auto key = [along_x](const Segment& s) { return along_x ? s.a.x + s.b.x : s.a.y + s.b.y; };
    const auto begin = segments_.begin() + static_cast<std::ptrdiff_t>(first);
    const std::size_t half = count / 2;
    std::nth_element(begin, begin + static_cast<std::ptrdiff_t>(half), begin + static_cast<std::ptrdiff_t>(count),
                     [&](const Segment& s, const Segment& t) { return key(s) < key(t); });
    const std::size_t left = build_node(first, half);
    const std::size_t right = build_node(first + half, count - half);
    nodes_[index].left = left;
    nodes_[index].right = right;
    return index;
}

double SegmentDistance::distance(Vec2 p) const {
    if (nodes_.empty()) return kInf;
    double best = kInf;
    std::size_t stack[128];
    std::size_t depth = 0;
    stack[depth++] = 0;
    while (depth > 0) {
        const Node& node = nodes_[stack[--depth]];
        if (box_distance2(p, node.lo, node.hi) >= best) continue;
        if (node.count > 0) {
            for (std::size_t k = node.first; k < node.first + node.count; ++k)
                best = std::min(best, segment_distance_squared(p, segments_[k].a, segments_[k].b));
            continue;
        }
        const Node& l = nodes_[node.left];
        const Node& r = nodes_[node.right];
        const bool left_first = box_distance2(p, l.lo, l.hi) <= box_distance2(p, r.lo, r.hi);
        stack[depth++] = left_first ? node.right : node.left;  // the nearer one is popped first
        stack[depth++] = left_first ? node.left : node.right;
    }
    return std::sqrt(best);
}

double ring_hausdorff(const std::vector<const Ring*>& a, const std::vector<const Ring*>& b, double spacing) {
    if (a.empty() && b.empty()) return 0;
    if (a.empty() || b.empty()) return -1;
    SegmentDistance to_a, to_b;
    for (const Ring* r : a) to_a.add(*r, true);
    for (const Ring* r : b) to_b.add(*r, true);
    to_a.build();
    to_b.build();
    return std::max(farthest_sample(a, to_b, spacing), farthest_sample(b, to_a, spacing));
}

}  // namespace lamina::compare
