// Point-in-polygon tests against a face's trim loops in (u, v). A point on a
// loop's edge (within a hair of the loop's size) is kept: imported faces carry
// loops along their own domain edges, and a sample exactly on a seam (u = 2π) or a
// pole (v = v_max) belongs to the face, not to the outside.
#include "core/slice/trim_region.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace lamina {

bool point_in_loop(const TrimLoop& loop, Vec2 p) {
    bool inside = false;
    std::size_t n = loop.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        Vec2 a = loop[i], b = loop[j];
        if ((a.y > p.y) != (b.y > p.y)) {
            double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if (p.x < x) inside = !inside;
        }
    }
    return inside;
}

namespace {

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double length2 = dx * dx + dy * dy;
    double t = length2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

}  // namespace

bool point_on_loop(const TrimLoop& loop, Vec2 p) {
    if (loop.empty()) return false;
    double min_x = loop.front().x, max_x = min_x, min_y = loop.front().y, max_y = min_y;
    for (const Vec2& q : loop) {
        min_x = std::min(min_x, q.x), max_x = std::max(max_x, q.x);
        min_y = std::min(min_y, q.y), max_y = std::max(max_y, q.y);
    }
    const double hair = 1e-9 * std::max({1.0, max_x - min_x, max_y - min_y});
    if (p.x < min_x - hair || p.x > max_x + hair || p.y < min_y - hair || p.y > max_y + hair)
        return false;
    for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++)
        if (distance_to_segment(p, loop[j], loop[i]) <= hair) return true;
    return false;
}

bool inside_trim(const std::vector<TrimLoop>& trim, Vec2 p) {
    if (trim.empty()) return true;
    if (!point_in_loop(trim.front(), p) && !point_on_loop(trim.front(), p)) return false;
    for (std::size_t k = 1; k < trim.size(); ++k)
        if (point_in_loop(trim[k], p) && !point_on_loop(trim[k], p)) return false;
    return true;
}

}  // namespace lamina
