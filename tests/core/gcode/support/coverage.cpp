// Raster coverage (see coverage.hpp).
#include "tests/core/gcode/support/coverage.hpp"

#include <algorithm>
#include <cmath>

namespace lamina::testing {

namespace {

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
    Vec2 ab = b - a;
    double len2 = dot(ab, ab);
    double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return distance(p, a + ab * t);
}

}  // namespace

Coverage measure_coverage(const std::vector<Segment>& segments, double radius, const Box2& box,
                          double pitch, const std::function<bool(Vec2)>& wanted) {
    Coverage result;
    if (box.empty()) return result;
    const auto nx = static_cast<long>(std::ceil((box.max.x - box.min.x) / pitch)) + 1;
    const auto ny = static_cast<long>(std::ceil((box.max.y - box.min.y) / pitch)) + 1;
    auto centre = [&](long ix, long iy) {
        return Vec2{box.min.x + (static_cast<double>(ix) + 0.5) * pitch,
                    box.min.y + (static_cast<double>(iy) + 0.5) * pitch};
    };
    std::vector<char> marked(static_cast<std::size_t>(nx * ny), 0);
    for (const Segment& s : segments) {
        auto lo_x = static_cast<long>(std::floor((std::min(s.a.x, s.b.x) - radius - box.min.x) / pitch));
        auto hi_x = static_cast<long>(std::ceil((std::max(s.a.x, s.b.x) + radius - box.min.x) / pitch));
        auto lo_y = static_cast<long>(std::floor((std::min(s.a.y, s.b.y) - radius - box.min.y) / pitch));
        auto hi_y = static_cast<long>(std::ceil((std::max(s.a.y, s.b.y) + radius - box.min.y) / pitch));
        for (long iy = std::max(0L, lo_y); iy <= std::min(ny - 1, hi_y); ++iy) {
            for (long ix = std::max(0L, lo_x); ix <= std::min(nx - 1, hi_x); ++ix) {
                if (distance_to_segment(centre(ix, iy), s.a, s.b) <= radius) {
                    marked[static_cast<std::size_t>(iy * nx + ix)] = 1;
                }
            }
        }
    }
    for (long iy = 0; iy < ny; ++iy) {
        for (long ix = 0; ix < nx; ++ix) {
            if (!wanted(centre(ix, iy))) continue;
            ++result.wanted;
            if (marked[static_cast<std::size_t>(iy * nx + ix)]) ++result.covered;
        }
    }
    return result;
}

}  // namespace lamina::testing
