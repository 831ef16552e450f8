// Scan-line clipping for straight-line fill (see infill.hpp): rotate the area
// so the lines run along x, intersect each scan line y = (j + ½)·spacing with
// every edge, pair the sorted crossings (inside between odd and even ones),
// rotate the segments back.
#include "core/toolpath/infill.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lamina::toolpath {

namespace {

constexpr double kShortestSegmentMm = 0.05;  // shorter pieces are not worth extruding

Vec2 rotate(Vec2 p, double c, double s) { return {c * p.x - s * p.y, s * p.x + c * p.y}; }

std::vector<Ring> rotated_rings(const Regions& area, double c, double s) {
    std::vector<Ring> rings;
    for (const Region& region : area) {
        rings.push_back(region.outer);
        for (const Ring& hole : region.holes) rings.push_back(hole);
    }
    for (Ring& ring : rings) {
        for (Vec2& p : ring) p = rotate(p, c, s);
    }
    return rings;
}

void crossings_at(const std::vector<Ring>& rings, double y, std::vector<double>& xs) {
    xs.clear();
    for (const Ring& ring : rings) {
        for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
            Vec2 a = ring[i];
            Vec2 b = ring[(i + 1) % n];
            if ((a.y <= y && y < b.y) || (b.y <= y && y < a.y)) {
                xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
            }
        }
    }
    std::sort(xs.begin(), xs.end());
}

}  // namespace

std::vector<ExtrusionPath> fill_lines(const Regions& area, double spacing_mm, double angle_deg,
                                      PathRole role) {
    std::vector<ExtrusionPath> lines;
    if (area.empty() || spacing_mm <= 0) return lines;
    const double angle = angle_deg * std::numbers::pi / 180;
    // Rotate by −angle so the fill lines become horizontal.
    const std::vector<Ring> rings = rotated_rings(area, std::cos(angle), -std::sin(angle));
    double ymin = INFINITY, ymax = -INFINITY;
    for (const Ring& ring : rings) {
        for (Vec2 p : ring) {
            ymin = std::min(ymin, p.y);
            ymax = std::max(ymax, p.y);
        }
    }
    const double c = std::cos(angle), s = std::sin(angle);
    std::vector<double> xs;
    const auto first = static_cast<long long>(std::floor(ymin / spacing_mm - 0.5));
    const auto last = static_cast<long long>(std::ceil(ymax / spacing_mm - 0.5));
    for (long long j = first; j <= last; ++j) {
        const double y = (static_cast<double>(j) + 0.5) * spacing_mm;
        crossings_at(rings, y, xs);
        for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
            if (xs[k + 1] - xs[k] < kShortestSegmentMm) continue;
            lines.push_back({role, {rotate({xs[k], y}, c, s), rotate({xs[k + 1], y}, c, s)}, false});
        }
    }
    return lines;
}

}  // namespace lamina::toolpath
