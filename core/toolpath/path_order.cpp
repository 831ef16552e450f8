// Greedy nearest-neighbour ordering (see path_order.hpp). Quadratic in the
// number of paths, which stays in the hundreds per island and layer.
#include "core/toolpath/path_order.hpp"

#include <algorithm>
#include <limits>

namespace lamina::toolpath {

namespace {

struct Entry {
    double distance2;
    std::size_t vertex;  // loop: the start vertex; open line: 0 = as is, 1 = reversed
};

double distance2(Vec2 a, Vec2 b) { return dot(a - b, a - b); }

Entry nearest_entry(const ExtrusionPath& path, Vec2 from) {
    if (path.closed) {
        Entry best{std::numeric_limits<double>::infinity(), 0};
        for (std::size_t i = 0; i < path.points.size(); ++i) {
            double d = distance2(path.points[i], from);
            if (d < best.distance2) best = {d, i};
        }
        return best;
    }
    double start = distance2(path.points.front(), from);
    double end = distance2(path.points.back(), from);
    return end < start ? Entry{end, 1} : Entry{start, 0};
}

Vec2 exit_point(const ExtrusionPath& path) {
    return path.closed ? path.points.front() : path.points.back();
}

}  // namespace

std::vector<ExtrusionPath> order_nearest(std::vector<ExtrusionPath> paths, Vec2& position) {
    std::vector<ExtrusionPath> ordered;
    ordered.reserve(paths.size());
    std::vector<bool> used(paths.size(), false);
    for (std::size_t step = 0; step < paths.size(); ++step) {
        std::size_t best = paths.size();
        Entry best_entry{std::numeric_limits<double>::infinity(), 0};
        for (std::size_t i = 0; i < paths.size(); ++i) {
            if (used[i] || paths[i].points.empty()) continue;
            Entry e = nearest_entry(paths[i], position);
            if (best == paths.size() || e.distance2 < best_entry.distance2) {
                best = i;
                best_entry = e;
            }
        }
        if (best == paths.size()) break;
        used[best] = true;
        ExtrusionPath path = std::move(paths[best]);
        if (path.closed) {
            std::rotate(path.points.begin(),
                        path.points.begin() + static_cast<std::ptrdiff_t>(best_entry.vertex),
                        path.points.end());
        } else if (best_entry.vertex == 1) {
            std::reverse(path.points.begin(), path.points.end());
        }
        position = exit_point(path);
        ordered.push_back(std::move(path));
    }
    return ordered;
}

}  // namespace lamina::toolpath
