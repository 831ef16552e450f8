// Closed Douglas–Peucker (see simplify.hpp): split the loop at its vertex
// farthest from the first, simplify both open halves recursively (with an
// explicit stack), keep the marked vertices.
#include "core/toolpath/simplify.hpp"

#include <cmath>
#include <utility>
#include <vector>

namespace lamina::toolpath {

namespace {

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 ab = b - a;
    const double len2 = dot(ab, ab);
    if (len2 == 0) return distance(p, a);
    double t = dot(p - a, ab) / len2;
    t = t < 0 ? 0 : (t > 1 ? 1 : t);
    return distance(p, a + ab * t);
}

// Marks the vertices to keep strictly between `first` and `last` (indices into
// the loop, `last` may equal loop.size() meaning vertex 0 again).
void mark_span(const Ring& loop, std::size_t first, std::size_t last, double tolerance,
               std::vector<bool>& keep) {
    std::vector<std::pair<std::size_t, std::size_t>> spans{{first, last}};
    const std::size_t n = loop.size();
    while (!spans.empty()) {
        auto [a, b] = spans.back();
        spans.pop_back();
        double worst = -1;
        std::size_t worst_index = a;
        for (std::size_t i = a + 1; i < b; ++i) {
            double d = distance_to_segment(loop[i], loop[a], loop[b % n]);
            if (d > worst) {
                worst = d;
                worst_index = i;
            }
        }
        if (worst > tolerance) {
            keep[worst_index] = true;
            spans.push_back({a, worst_index});
            spans.push_back({worst_index, b});
        }
    }
}

}  // namespace

Ring simplify_loop(const Ring& loop, double tolerance_mm) {
    const std::size_t n = loop.size();
    if (n <= 4 || tolerance_mm <= 0) return loop;
    std::size_t far_index = 0;
    double far_distance = -1;
    for (std::size_t i = 1; i < n; ++i) {
        double d = distance(loop[i], loop[0]);
        if (d > far_distance) {
            far_distance = d;
            far_index = i;
        }
    }
    std::vector<bool> keep(n, false);
    keep[0] = keep[far_index] = true;
    mark_span(loop, 0, far_index, tolerance_mm, keep);
    mark_span(loop, far_index, n, tolerance_mm, keep);
    Ring simplified;
    for (std::size_t i = 0; i < n; ++i) {
        if (keep[i]) simplified.push_back(loop[i]);
    }
    return simplified.size() >= 3 ? simplified : loop;
}

}  // namespace lamina::toolpath
