// The exact section of a tilted solid of revolution (see revolved_section.hpp).
// The meridian is sampled densely; g = ρ² − x² is evaluated at each sample and
// its sign changes, zero runs, and near-zero extrema (touches, pinches) are
// refined on the exact meridian curve; the branches y = ±√g are then traced
// with adaptive steps until the chord error is below 1e-5 mm.
#include "tests/core/slice/support/revolved_section.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "tests/core/slice/support/sampled_section.hpp"
#include "tests/core/slice/support/section_metrics.hpp"

namespace lamina::testing {

namespace {

constexpr std::size_t kSamplesPerEdge = 2048;
constexpr double kZeroG = 1e-9;     // |g| below this (mm²) is 0: the point is within ~3e-5 mm of y = 0
constexpr double kChordError = 1e-5;
constexpr double kMaxStep = 0.25;

struct Plane {
    double sine = 0, cosine = 1, w = 0;  // tilt's sine and cosine, plane height above offset.z
    Vec3 offset;
};

Plane plane_of(const RevolvedSolid& solid, double z) {
    return {std::sin(solid.tilt), std::cos(solid.tilt), z - solid.offset.z, solid.offset};
}

// Where the plane meets the meridian's circle of latitude ζ: its local x and the world X.
struct OnPlane {
    double x = 0, world_x = 0;
};

OnPlane on_plane(const Plane& plane, double zeta) {
    const double shifted = (zeta - plane.cosine * plane.w) / plane.sine;  // X − offset.x
    return {plane.cosine * shifted - plane.sine * plane.w, plane.offset.x + shifted};
}

double g_of(const Plane& plane, Vec2 q) {
    const double x = std::abs(on_plane(plane, q.y).x);
    return (q.x - x) * (q.x + x);
}

Vec2 branch_point(const Plane& plane, Vec2 q, double sign) {
    const double g = g_of(plane, q);
    return {on_plane(plane, q.y).world_x, plane.offset.y + sign * std::sqrt(std::max(g, 0.0))};
}

enum class State { negative, zero, positive };

struct Node {
    std::size_t edge = 0;
    double s = 0;
    double g = 0;
    State state = State::negative;
};

State state_of(double g, bool axis) {
    if (axis) return State::negative;
    return g > kZeroG ? State::positive : g >= -kZeroG ? State::zero : State::negative;
}

// Golden-section search for the extremum of f on [a, b] (max when `maximum`).
double extremum(const std::function<double(double)>& f, double a, double b, bool maximum) {
    const double ratio = (std::sqrt(5.0) - 1) / 2;
    double c = b - ratio * (b - a), d = a + ratio * (b - a);
    auto better = [&](double u, double v) { return maximum ? f(u) > f(v) : f(u) < f(v); };
    for (int k = 0; k < 90 && b - a > 1e-15; ++k) {
        if (better(c, d)) b = d;
        else a = c;
        c = b - ratio * (b - a);
        d = a + ratio * (b - a);
    }
    return (a + b) / 2;
}

// The root of f between a and b (f(a) and f(b) of opposite signs, or one zero).
double root(const std::function<double(double)>& f, double a, double b) {
    double fa = f(a);
    for (int k = 0; k < 100; ++k) {
        const double m = (a + b) / 2;
        const double fm = f(m);
        if ((fm > 0) == (fa > 0)) a = m, fa = fm;
        else b = m;
    }
    return (a + b) / 2;
}

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 ab = b - a;
    const double len2 = dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return distance(p, a + ab * t);
}

// Points of one branch along the meridian piece from s0 towards s1 (s1 itself left out).
void trace(const Plane& plane, const CurvePiece& piece, double s0, double s1, double sign, std::vector<Vec2>& out) {
    auto at = [&](double s) { return branch_point(plane, piece.at(s), sign); };
    std::function<void(double, Vec2, double, Vec2, int)> split = [&](double a, Vec2 pa, double b, Vec2 pb, int depth) {
        const double m = (a + b) / 2;
        const Vec2 pm = at(m);
        const bool coarse = segment_distance(pm, pa, pb) > kChordError || distance(pa, pb) > kMaxStep;
        if (depth < 48 && coarse) {
            split(a, pa, m, pm, depth + 1);
            split(m, pm, b, pb, depth + 1);
        } else {
            out.push_back(pa);
        }
    };
    constexpr int kStart = 16;  // never fewer intervals, so no wiggle hides between two probes
    for (int k = 0; k < kStart; ++k) {
        const double a = s0 + (s1 - s0) * k / kStart, b = s0 + (s1 - s0) * (k + 1) / kStart;
        split(a, at(a), b, at(b), 0);
    }
}

struct Span {
    std::size_t edge;
    double s0, s1;
};

// The meridian path from (e0, s0) forwards to (e1, s1) as spans of single edges.
std::vector<Span> path(std::size_t edges, std::size_t e0, double s0, std::size_t e1, double s1) {
    std::vector<Span> out;
    if (e0 == e1 && s0 <= s1) return {{e0, s0, s1}};
    out.push_back({e0, s0, 1});
    for (std::size_t e = (e0 + 1) % edges; e != e1; e = (e + 1) % edges) out.push_back({e, 0, 1});
    out.push_back({e1, 0, s1});
    return out;
}

std::vector<Vec2> without_repeats(const std::vector<Vec2>& points) {
    std::vector<Vec2> out;
    for (Vec2 p : points)
        if (out.empty() || distance(out.back(), p) > 1e-12) out.push_back(p);
    while (out.size() > 1 && distance(out.front(), out.back()) <= 1e-12) out.pop_back();
    return out;
}

MaterialSide side_at(const RevolvedSolid& solid, Vec3 p) {
    constexpr int kDirections = 256;
    constexpr double kRadius = 0.02;
    int above = 0, below = 0;
    for (int k = 0; k < kDirections; ++k) {
        const double dz = 1 - (2.0 * k + 1) / kDirections;
        const double r = std::sqrt(1 - dz * dz), phi = k * std::numbers::pi * (3 - std::sqrt(5.0));
        const Vec3 q = p + Vec3{r * std::cos(phi), r * std::sin(phi), dz} * kRadius;
        if (!contains(solid, q)) continue;
        (dz > 0 ? above : below) += 1;
    }
    return above >= below ? MaterialSide::above : MaterialSide::below;
}

class Sectioner {
public:
    Sectioner(const RevolvedSolid& solid, double z) : solid_(solid), plane_(plane_of(solid, z)), z_(z) {}

    ExactSection run() {
        ExactSection section;
        section.z = z_;
        sample();
        refine_extrema();
        std::vector<ExactLoop> loops;
        const auto first_negative = std::find_if(nodes_.begin(), nodes_.end(),
                                                 [](const Node& n) { return n.state == State::negative; });
        if (first_negative == nodes_.end()) {
            whole_meridian(loops, section);
        } else {
            std::rotate(nodes_.begin(), first_negative, nodes_.end());
            runs(loops, section);
        }
        const MaterialSide thin_side = z_ - solid_.z_min < solid_.z_max - z_ ? MaterialSide::above : MaterialSide::below;
        add_nested_regions(section, std::move(loops), thin_side, "revolved");
        return section;
    }

private:
    const CurvePiece& piece(std::size_t edge) const { return solid_.meridian[edge].curve; }
    double g_at(std::size_t edge, double s) const { return g_of(plane_, piece(edge).at(s)); }
    Vec2 touch_point(std::size_t edge, double s) const { return branch_point(plane_, piece(edge).at(s), 1); }

    void sample() {
        for (std::size_t e = 0; e < solid_.meridian.size(); ++e)
            for (std::size_t j = 0; j < kSamplesPerEdge; ++j) {
                const double s = static_cast<double>(j) / kSamplesPerEdge;
                const double g = g_at(e, s);
                nodes_.push_back({e, s, g, state_of(g, solid_.meridian[e].on_axis)});
            }
    }

    // A touch or a pinch between two samples: g's maximum just below 0 or its
    // minimum just above; the extremum is added as a node (g = 0 when within kZeroG).
    void refine_extrema() {
        const std::size_t n = nodes_.size();
        std::vector<Node> added;
        const double step = 1.0 / kSamplesPerEdge;
        for (std::size_t i = 0; i < n; ++i) {
            const Node& prev = nodes_[(i + n - 1) % n];
            const Node& node = nodes_[i];
            const Node& next = nodes_[(i + 1) % n];
            if (solid_.meridian[node.edge].on_axis || node.state == State::zero) continue;
            const bool maximum = node.state == State::negative && node.g >= prev.g && node.g >= next.g;
            const bool minimum = node.state == State::positive && node.g <= prev.g && node.g <= next.g;
            if (!(maximum || minimum) || std::abs(node.g) > 1e-2) continue;
            std::vector<Span> around{{node.edge, std::max(0.0, node.s - step), std::min(1.0, node.s + step)}};
            if (node.s == 0) {
                const std::size_t before = (node.edge + solid_.meridian.size() - 1) % solid_.meridian.size();
                if (!solid_.meridian[before].on_axis) around.push_back({before, 1 - step, 1});
            }
            for (const Span& span : around) {
                auto f = [&](double s) { return g_at(span.edge, s); };
                const double s = extremum(f, span.s0, span.s1, maximum);
                const double g = f(s);
                // A zero (touch or pinch), or a sign change the samples stepped over:
                // a region smaller than their spacing, or a gap narrower than it.
                if (std::abs(g) <= kZeroG) added.push_back({span.edge, s, 0, State::zero});
                else if ((g > 0) == maximum) added.push_back({span.edge, s, g, state_of(g, false)});
            }
        }
        for (const Node& a : added) {
            auto same = [&](const Node& b) { return b.edge == a.edge && std::abs(b.s - a.s) < 1e-12; };
            if (std::none_of(nodes_.begin(), nodes_.end(), same)) nodes_.push_back(a);
            else *std::find_if(nodes_.begin(), nodes_.end(), same) = a;
        }
        std::sort(nodes_.begin(), nodes_.end(),
                  [](const Node& a, const Node& b) { return a.edge != b.edge ? a.edge < b.edge : a.s < b.s; });
    }

    // The meridian never leaves g ≥ 0: the upper and the lower branch are two loops.
    void whole_meridian(std::vector<ExactLoop>& loops, ExactSection& section) {
        const std::size_t edges = solid_.meridian.size();
        for (double sign : {1.0, -1.0}) {
            std::vector<Vec2> points;
            for (std::size_t e = 0; e < edges; ++e) trace(plane_, piece(e), 0, 1, sign, points);
            loops.push_back(polyline_loop(without_repeats(points)));
        }
        section.regions_may_merge = std::any_of(nodes_.begin(), nodes_.end(),
                                                [](const Node& n) { return n.state == State::zero; });
    }

    // Where the run's ends are: the root between a negative node and the run's first
    // positive one (on the edge of the negative node's interval), or the zero node.
    std::pair<std::size_t, double> start_of(std::size_t i) const {
        const Node& node = nodes_[i];
        if (node.state == State::zero) return {node.edge, node.s};
        const Node& prev = nodes_[(i + nodes_.size() - 1) % nodes_.size()];
        const std::size_t edge = prev.edge;
        const double b = prev.edge == node.edge && node.s > prev.s ? node.s : 1;
        return {edge, root([&](double s) { return g_at(edge, s); }, prev.s, b)};
    }
    std::pair<std::size_t, double> end_of(std::size_t i) const {
        const Node& node = nodes_[i];
        if (node.state == State::zero) return {node.edge, node.s};
        const Node& next = nodes_[(i + 1) % nodes_.size()];
        const double b = next.edge == node.edge && next.s > node.s ? next.s : 1;
        return {node.edge, root([&](double s) { return g_at(node.edge, s); }, node.s, b)};
    }

    void loop_between(std::pair<std::size_t, double> a, std::pair<std::size_t, double> b,
                      std::vector<ExactLoop>& loops) const {
        const std::vector<Span> spans = path(solid_.meridian.size(), a.first, a.second, b.first, b.second);
        std::vector<Vec2> points;
        for (const Span& sp : spans) trace(plane_, piece(sp.edge), sp.s0, sp.s1, 1, points);
        points.push_back(branch_point(plane_, piece(b.first).at(b.second), 1));
        for (auto it = spans.rbegin(); it != spans.rend(); ++it) trace(plane_, piece(it->edge), it->s1, it->s0, -1, points);
        const std::vector<Vec2> loop = without_repeats(points);
        if (loop.size() >= 3) loops.push_back(polyline_loop(loop));
    }

    // The far end of a run of zero nodes along the last one's edge: where |g| leaves kZeroG.
    Vec2 zero_run_end(std::size_t i, bool forwards) const {
        const Node& node = nodes_[i];
        const double step = 1.0 / kSamplesPerEdge;
        const double far = forwards ? std::min(1.0, node.s + step) : std::max(0.0, node.s - step);
        auto inside = [&](double s) { return std::abs(g_at(node.edge, s)) <= kZeroG ? -1.0 : 1.0; };
        const double s = inside(far) < 0 ? far : root(inside, node.s, far);
        return touch_point(node.edge, s);
    }

    void runs(std::vector<ExactLoop>& loops, ExactSection& section) {
        const std::size_t n = nodes_.size();
        std::size_t i = 0;
        while (i < n) {
            if (nodes_[i].state == State::negative) {
                ++i;
                continue;
            }
            std::size_t j = i;
            while (j + 1 < n && nodes_[j + 1].state != State::negative) ++j;
            bool any_positive = false;
            for (std::size_t k = i; k <= j; ++k) any_positive = any_positive || nodes_[k].state == State::positive;
            if (!any_positive) {
                add_touch(i, j, section);
            } else {
                // Split at the zeros inside the run: each piece is a loop of its own.
                std::pair<std::size_t, double> from = start_of(i);
                for (std::size_t k = i + 1; k < j; ++k) {
                    if (nodes_[k].state != State::zero) continue;
                    loop_between(from, {nodes_[k].edge, nodes_[k].s}, loops);
                    from = {nodes_[k].edge, nodes_[k].s};
                    section.regions_may_merge = true;
                }
                loop_between(from, end_of(j), loops);
            }
            i = j + 1;
        }
    }

    void add_touch(std::size_t i, std::size_t j, ExactSection& section) const {
        ExactTouch touch;
        Vec2 a = touch_point(nodes_[i].edge, nodes_[i].s), b = a;
        if (j > i) {
            a = zero_run_end(i, false);
            b = zero_run_end(j, true);
        }
        const bool line = distance(a, b) > 1e-6;
        touch.type = line ? TouchType::line : TouchType::point;
        touch.points = line ? std::vector<Vec2>{a, b} : std::vector<Vec2>{a};
        const Vec2 middle = (a + b) * 0.5;
        touch.side = side_at(solid_, {middle.x, middle.y, z_});
        section.touches.push_back(touch);
    }

    const RevolvedSolid& solid_;
    Plane plane_;
    double z_;
    std::vector<Node> nodes_;
};

}  // namespace

bool contains(const RevolvedSolid& solid, Vec3 p) {
    const double sine = std::sin(solid.tilt), cosine = std::cos(solid.tilt);
    const double dx = p.x - solid.offset.x, dz = p.z - solid.offset.z;
    const double x = cosine * dx - sine * dz, zeta = sine * dx + cosine * dz, y = p.y - solid.offset.y;
    Ring meridian;
    for (const MeridianEdge& e : solid.meridian)
        for (int k = 0; k < 512; ++k) meridian.push_back(e.curve.at(k / 512.0));
    return point_in_ring({std::hypot(x, y), zeta}, meridian);
}

ExactSection revolved_section(const RevolvedSolid& solid, double z) {
    if (z < solid.z_min || z > solid.z_max) {
        ExactSection section;
        section.z = z;
        const double extreme = z < solid.z_min ? solid.z_min : solid.z_max;
        for (ExactTouch t : Sectioner(solid, extreme).run().touches) {
            t.gap = std::abs(z - extreme);
            section.tolerated_touches.push_back(t);
        }
        return section;
    }
    return Sectioner(solid, z).run();
}

}  // namespace lamina::testing
