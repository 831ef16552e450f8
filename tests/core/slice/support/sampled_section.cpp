// Loops of sampled exact curves nested into regions (see sampled_section.hpp).
#include "tests/core/slice/support/sampled_section.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "tests/core/slice/support/section_metrics.hpp"

namespace lamina::testing {

namespace {

std::string fmt(double v) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

std::vector<Vec2> vertices(const ExactLoop& loop) {
    std::vector<Vec2> out;
    out.reserve(loop.pieces.size());
    for (const CurvePiece& p : loop.pieces) out.push_back(p.at(0));
    return out;
}

Vec2 centroid(const std::vector<Vec2>& points) {
    Vec2 sum;
    for (Vec2 p : points) sum = sum + p;
    return points.empty() ? sum : sum / static_cast<double>(points.size());
}

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 ab = b - a;
    const double len2 = dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return distance(p, a + ab * t);
}

ExactLoop reversed(const ExactLoop& loop) {
    ExactLoop out;
    for (auto it = loop.pieces.rbegin(); it != loop.pieces.rend(); ++it) {
        CurvePiece p = *it;
        if (p.is_arc) std::swap(p.angle0, p.angle1);
        else std::swap(p.a, p.b);
        out.pieces.push_back(p);
    }
    return out;
}

}  // namespace

ExactLoop polyline_loop(const std::vector<Vec2>& points) {
    ExactLoop loop;
    for (std::size_t k = 0; k < points.size(); ++k)
        loop.pieces.push_back(CurvePiece::segment(points[k], points[(k + 1) % points.size()]));
    return loop;
}

Vec2 loop_probe(const ExactLoop& loop) {
    const std::vector<Vec2> v = vertices(loop);
    const Vec2 c = centroid(v);
    Vec2 best = v.empty() ? c : v[0];
    for (Vec2 p : v)
        if (distance(p, c) > distance(best, c)) best = p;
    return best;
}

Thinness thinness_of(const ExactLoop& loop, MaterialSide side) {
    const std::vector<Vec2> v = vertices(loop);
    const Vec2 c = centroid(v);
    double from_centre = 0;
    for (Vec2 p : v) from_centre = std::max(from_centre, distance(p, c));
    Thinness thin;
    thin.feature.type = TouchType::point;
    thin.feature.side = side;
    thin.feature.points = {c};
    thin.thickness = from_centre;
    if (v.size() < 2) return thin;
    // An elongated sliver shrinks to the segment along its principal axis,
    // between its extreme vertices; a blob within 0.05 mm of its centre stays a
    // point (it is within every τ the tests use of its centre and of that segment).
    double sxx = 0, sxy = 0, syy = 0;
    for (Vec2 p : v) {
        const Vec2 d = p - c;
        sxx += d.x * d.x, sxy += d.x * d.y, syy += d.y * d.y;
    }
    const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
    const Vec2 axis{std::cos(angle), std::sin(angle)};
    Vec2 a = c, b = c;
    for (Vec2 p : v) {
        if (dot(p - c, axis) < dot(a - c, axis)) a = p;
        if (dot(p - c, axis) > dot(b - c, axis)) b = p;
    }
    double from_segment = 0;
    for (Vec2 p : v) from_segment = std::max(from_segment, segment_distance(p, a, b));
    if (from_centre > 0.05 && from_segment < 0.25 * from_centre) {
        thin.feature.type = TouchType::line;
        thin.feature.points = {a, b};
        thin.thickness = from_segment;
    }
    return thin;
}

void add_nested_regions(ExactSection& section, std::vector<ExactLoop> loops, MaterialSide thin_side,
                        const std::string& what) {
    const std::size_t n = loops.size();
    std::vector<Ring> rings(n);
    std::vector<double> area(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (loops[i].signed_area() < 0) loops[i] = reversed(loops[i]);
        rings[i] = vertices(loops[i]);
        area[i] = loops[i].signed_area();
    }
    // depth = number of loops containing this one; parent = the smallest of them.
    std::vector<int> depth(n, 0);
    std::vector<std::size_t> parent(n, n);
    // Loop i is inside loop j when most of seven of its vertices are: one
    // vertex may be a point where the two loops touch.
    auto inside = [&](std::size_t i, std::size_t j) {
        int votes = 0;
        for (std::size_t k = 0; k < 7; ++k) votes += point_in_ring(rings[i][k * rings[i].size() / 7], rings[j]) ? 1 : 0;
        return votes >= 4;
    };
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j) {
            if (j == i || area[j] <= area[i] || !inside(i, j)) continue;
            ++depth[i];
            if (parent[i] == n || area[j] < area[parent[i]]) parent[i] = j;
        }
    }
    std::vector<std::size_t> region_of(n, n);
    for (std::size_t i = 0; i < n; ++i) {
        if (depth[i] % 2 != 0) continue;
        ExactRegion region;
        region.outer = loops[i];
        region.thin = thinness_of(loops[i], thin_side);
        region.description = what + " region of area " + fmt(area[i]) + " through " + 
                             "(" + fmt(loop_probe(loops[i]).x) + ", " + fmt(loop_probe(loops[i]).y) + ")";
        region_of[i] = section.regions.size();
        section.regions.push_back(std::move(region));
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (depth[i] % 2 == 0 || parent[i] == n || region_of[parent[i]] == n) continue;
        ExactRegion& region = section.regions[region_of[parent[i]]];
        ExactHole hole;
        hole.loop = reversed(loops[i]);
        hole.description = what + " hole of area " + fmt(area[i]);
        region.holes.push_back(std::move(hole));
        region.thin.reset();  // a region with a hole is not within τ of a point or segment
        region.description += " with a hole";
    }
}

}  // namespace lamina::testing
