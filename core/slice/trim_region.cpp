// Point-in-polygon tests against a face's trim loops in (u, v).
#include "core/slice/trim_region.hpp"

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

bool inside_trim(const std::vector<TrimLoop>& trim, Vec2 p) {
    if (trim.empty()) return true;
    if (!point_in_loop(trim.front(), p)) return false;
    for (std::size_t k = 1; k < trim.size(); ++k)
        if (point_in_loop(trim[k], p)) return false;
    return true;
}

}  // namespace lamina
