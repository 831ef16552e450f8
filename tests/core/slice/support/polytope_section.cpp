// The exact section of a convex polytope (see polytope_section.hpp).
#include "tests/core/slice/support/polytope_section.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tests/core/slice/support/sampled_section.hpp"

namespace lamina::testing {

namespace {

constexpr double kSame = 1e-9;

// Andrew's monotone chain: the hull counter-clockwise, collinear points dropped.
std::vector<Vec2> convex_hull(std::vector<Vec2> points) {
    std::sort(points.begin(), points.end(), [](Vec2 a, Vec2 b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
    if (points.size() < 3) return points;
    std::vector<Vec2> hull(2 * points.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        while (k >= 2 && cross(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0) --k;
        hull[k++] = points[i];
    }
    for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
        while (k >= lower && cross(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0) --k;
        hull[k++] = points[i];
    }
    hull.resize(k - 1);
    return hull;
}

ExactTouch touch_of(const std::vector<Vec2>& hull, MaterialSide side, double gap) {
    ExactTouch t;
    t.side = side;
    t.gap = gap;
    t.type = hull.size() == 1 ? TouchType::point : TouchType::line;
    t.points = hull;
    return t;
}

}  // namespace

ConvexPolytope box_polytope(Vec3 min, Vec3 max) {
    ConvexPolytope p;
    for (int k = 0; k < 8; ++k)
        p.vertices.push_back({(k & 1) ? max.x : min.x, (k & 2) ? max.y : min.y, (k & 4) ? max.z : min.z});
    for (std::size_t a = 0; a < 8; ++a)
        for (std::size_t bit : {1u, 2u, 4u})
            if ((a & bit) == 0) p.edges.push_back({a, a | bit});
    return p;
}

ExactSection polytope_section(const ConvexPolytope& polytope, double z) {
    double z_min = polytope.vertices[0].z, z_max = z_min;
    for (Vec3 v : polytope.vertices) z_min = std::min(z_min, v.z), z_max = std::max(z_max, v.z);
    ExactSection section;
    section.z = z;
    const double at = std::clamp(z, z_min, z_max);
    std::vector<Vec2> points;
    for (const auto& [ia, ib] : polytope.edges) {
        const Vec3 a = polytope.vertices[ia], b = polytope.vertices[ib];
        if (std::abs(a.z - at) <= kSame) points.push_back(a.xy());
        if (std::abs(b.z - at) <= kSame) points.push_back(b.xy());
        if ((a.z - at) * (b.z - at) < 0) {
            const double t = (at - a.z) / (b.z - a.z);
            points.push_back((a + (b - a) * t).xy());
        }
    }
    std::vector<Vec2> hull = convex_hull(points);
    hull.erase(std::unique(hull.begin(), hull.end(), [](Vec2 a, Vec2 b) { return distance(a, b) <= kSame; }), hull.end());
    const MaterialSide side = z - z_min < z_max - z ? MaterialSide::above : MaterialSide::below;
    double area = 0;
    for (std::size_t k = 0; hull.size() >= 3 && k < hull.size(); ++k) area += cross(hull[k], hull[(k + 1) % hull.size()]);
    const bool extreme = std::abs(at - z_min) <= kSame || std::abs(at - z_max) <= kSame;
    if (hull.size() >= 3 && area > 0) {
        if (extreme) throw std::invalid_argument("polytope_section: a face lies in the plane");
        add_nested_regions(section, {polyline_loop(hull)}, side, "polytope");
        return section;
    }
    if (hull.size() >= 3) hull = {hull.front(), hull.back()};
    const ExactTouch touch = touch_of(hull, side, std::abs(z - at));
    (z == at ? section.touches : section.tolerated_touches).push_back(touch);
    return section;
}

}  // namespace lamina::testing
