// Corner points: a cheap turn test on every point (no square root), the
// curvature comparison with the neighbours on the few that turn sharply, then
// one corner per cluster.
#include "core/slice/contour_corners.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace lamina {
namespace {

constexpr double min_turn = 10 * std::numbers::pi / 180;
constexpr double concentration = 4;

class Walk {
public:
    Walk(const std::vector<Vec2>& points, bool closed, double radius)
        : points_(points), closed_(closed), radius2_(radius * radius) {}

    // The nearest point before (step −1) or after (+1) point i farther than
    // the cluster radius from it; none past an open contour's end.
    std::optional<std::size_t> beyond(std::size_t i, int step) const {
        const std::size_t n = points_.size();
        std::size_t k = i;
        for (std::size_t steps = 1; steps < n; ++steps) {
            if (step < 0) {
                if (k == 0 && !closed_) return std::nullopt;
                k = k == 0 ? n - 1 : k - 1;
            } else {
                if (k + 1 == n && !closed_) return std::nullopt;
                k = k + 1 == n ? 0 : k + 1;
            }
            const Vec2 d = points_[k] - points_[i];
            if (dot(d, d) > radius2_) return k;
        }
        return std::nullopt;
    }

    struct Turn {
        double angle, in_length, out_length;
        std::size_t before, after;
    };
    // The turn at i between its arms, if it has both.
    std::optional<Turn> turn(std::size_t i) const {
        const auto before = beyond(i, -1), after = beyond(i, +1);
        if (!before || !after) return std::nullopt;
        return turn_between(*before, i, *after);
    }
    // The turn at i between the arms from `before` and to `after`.
    Turn turn_between(std::size_t before, std::size_t i, std::size_t after) const {
        const Vec2 a = points_[i] - points_[before], b = points_[after] - points_[i];
        return Turn{std::atan2(std::abs(cross(a, b)), dot(a, b)), norm(a), norm(b), before, after};
    }

    const Vec2& operator[](std::size_t i) const { return points_[i]; }

private:
    const std::vector<Vec2>& points_;
    bool closed_;
    double radius2_;
};

// Whether point i turns sharply and alone.
bool is_corner_point(const Walk& walk, std::size_t i) {
    const auto before = walk.beyond(i, -1), after = walk.beyond(i, +1);
    if (!before || !after) return false;
    // A turn under min_turn: dot(a, b) ≥ cos(min_turn) |a| |b| > 0.
    const Vec2 a = walk[i] - walk[*before], b = walk[*after] - walk[i];
    const double d = dot(a, b), cos_min = std::cos(min_turn);
    if (d > 0 && d * d >= cos_min * cos_min * dot(a, a) * dot(b, b)) return false;
    const auto here = walk.turn_between(*before, i, *after);
    if (here.angle < min_turn) return false;
    // The turns the curvature on either side predicts here.
    const double arms = here.in_length + here.out_length;
    double predicted = 0;
    if (const auto side = walk.turn(here.before))
        predicted = std::max(predicted, side->angle * arms / (side->in_length + side->out_length));
    if (const auto side = walk.turn(here.after))
        predicted = std::max(predicted, side->angle * arms / (side->in_length + side->out_length));
    return here.angle >= concentration * predicted;
}

// Of a cluster's corner points (in order along the contour), the one nearest
// to where the lines of the sides beyond it meet (each through the arm's far
// point and the next point beyond that); if they hardly meet, the one that
// turns most.
std::size_t cluster_corner(const Walk& walk, const std::vector<std::size_t>& members) {
    if (members.size() == 1) return members.front();
    std::size_t best = members.front();
    double best_turn = -1;
    for (std::size_t m : members)
        if (const auto t = walk.turn(m); t && t->angle > best_turn) {
            best_turn = t->angle;
            best = m;
        }
    const auto in_near = walk.beyond(members.front(), -1), out_near = walk.beyond(members.back(), +1);
    if (!in_near || !out_near) return best;
    const auto in_far = walk.beyond(*in_near, -1), out_far = walk.beyond(*out_near, +1);
    if (!in_far || !out_far) return best;
    const Vec2 p = walk[*in_near], u = walk[*in_near] - walk[*in_far];
    const Vec2 q = walk[*out_near], v = walk[*out_far] - walk[*out_near];
    const double denominator = cross(u, v);
    if (std::abs(denominator) < std::sin(min_turn) / 2 * std::sqrt(dot(u, u) * dot(v, v))) return best;
    const Vec2 meet = p + u * (cross(q - p, v) / denominator);
    double nearest = -1;
    for (std::size_t m : members) {
        const Vec2 d = walk[m] - meet;
        if (nearest < 0 || dot(d, d) < nearest) {
            nearest = dot(d, d);
            best = m;
        }
    }
    return best;
}

}  // namespace

std::vector<std::size_t> contour_corners(const std::vector<Vec2>& points, bool closed, double tolerance) {
    std::vector<std::size_t> corners;
    const std::size_t n = points.size();
    if (n < 3) return corners;
    const double radius = corner_cluster_radius(tolerance);
    const Walk walk(points, closed, radius);
    std::vector<std::vector<std::size_t>> clusters;
    const double cos_min2 = std::cos(min_turn) * std::cos(min_turn), radius2 = radius * radius;
    // Most points have both neighbours beyond the radius and turn less than
    // min_turn (dot(a, b) ≥ cos(min_turn) |a| |b| > 0): one tight pass
    // keeps the others for the full test.
    std::vector<std::size_t> sharp(n);  // written without a call in the loop
    std::size_t sharp_count = 0;
    const Vec2* p = points.data();
    const std::size_t first = closed ? 0 : 1, end = closed ? n : n - 1;
    Vec2 a = p[first] - p[first == 0 ? n - 1 : first - 1];  // the edge into point i
    double aa = dot(a, a);
    for (std::size_t i = first; i < end; ++i) {
        const Vec2 b = p[i + 1 == n ? 0 : i + 1] - p[i];
        const double bb = dot(b, b), ab = dot(a, b);
        sharp[sharp_count] = i;
        sharp_count += !(aa > radius2 && bb > radius2 && ab > 0 && ab * ab >= cos_min2 * aa * bb);
        a = b;
        aa = bb;
    }
    sharp.resize(sharp_count);
    for (std::size_t i : sharp) {
        if (!is_corner_point(walk, i)) continue;
        // Next to the previous corner point (within twice the radius: both
        // within the radius of one corner): the same cluster.
        const bool joins = !clusters.empty() && [&] {
            const Vec2 d = points[i] - points[clusters.back().back()];
            return dot(d, d) <= 4 * radius2;
        }();
        if (joins)
            clusters.back().push_back(i);
        else
            clusters.push_back({i});
    }
    if (closed && clusters.size() > 1) {  // a cluster across point 0
        const Vec2 d = points[clusters.front().front()] - points[clusters.back().back()];
        if (dot(d, d) <= 4 * radius2) {
            clusters.back().insert(clusters.back().end(), clusters.front().begin(), clusters.front().end());
            clusters.erase(clusters.begin());
        }
    }
    for (const std::vector<std::size_t>& cluster : clusters) corners.push_back(cluster_corner(walk, cluster));
    std::sort(corners.begin(), corners.end());
    return corners;
}

}  // namespace lamina
