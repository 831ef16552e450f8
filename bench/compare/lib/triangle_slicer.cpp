// Triangle–plane slicing with id-based chaining (see triangle_slicer.hpp).
#include "bench/compare/lib/triangle_slicer.hpp"

#include "bench/compare/lib/clipper_rings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <unordered_map>

#include <polyclipping/clipper.hpp>

namespace lamina::compare {
namespace {

struct Segment {
    Vec2 from, to;
    std::uint64_t from_edge = 0, to_edge = 0;
};

std::uint64_t edge_key(int a, int b) {
    const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
    return (lo << 32) | hi;
}

// The point where the plane crosses edge (a, b), computed from the lower id
// so both triangles sharing the edge get the same bits.
Vec2 crossing(const std::vector<Vec3>& v, int a, int b, double z) {
    if (a > b) std::swap(a, b);
    const Vec3 p = v[a], q = v[b];
    const double s = (z - p.z) / (q.z - p.z);
    return {p.x + s * (q.x - p.x), p.y + s * (q.y - p.y)};
}

struct VertexKey {
    std::uint64_t x, y, z;
    bool operator==(const VertexKey&) const = default;
};
struct VertexKeyHash {
    std::size_t operator()(const VertexKey& k) const {
        return static_cast<std::size_t>(k.x * 0x9E3779B97F4A7C15ULL ^ (k.y + 0x632BE59BD9B4E019ULL) * 31 ^ k.z * 131);
    }
};
std::uint64_t bits(double d) {
    d += 0.0;  // −0 → +0
    std::uint64_t u;
    std::memcpy(&u, &d, sizeof u);
    return u;
}

// Chains the segments into closed loops by shared edge ids, then closes the
// remaining gaps greedily (shortest first, up to max_gap).
std::vector<Ring> chain(const std::vector<Segment>& segments, double max_gap, TriangleSliceStats& stats) {
    std::unordered_map<std::uint64_t, std::size_t> starting_at, ending_at;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        starting_at.emplace(segments[i].from_edge, i);
        ending_at.emplace(segments[i].to_edge, i);
    }
    std::vector<bool> used(segments.size(), false);
    std::vector<Ring> loops;
    std::vector<std::vector<Vec2>> open;
    auto follow = [&](std::size_t first) {
        std::vector<Vec2> pts;
        std::size_t s = first;
        for (;;) {
            used[s] = true;
            pts.push_back(segments[s].from);
            auto next = starting_at.find(segments[s].to_edge);
            if (next != starting_at.end() && next->second == first) return loops.push_back(std::move(pts));
            if (next == starting_at.end() || used[next->second]) {
                pts.push_back(segments[s].to);
                return open.push_back(std::move(pts));
            }
            s = next->second;
        }
    };
    for (std::size_t i = 0; i < segments.size(); ++i) {  // heads of open chains first
        auto prev = ending_at.find(segments[i].from_edge);
        if (!used[i] && (prev == ending_at.end() || starting_at.at(segments[i].from_edge) != i)) follow(i);
    }
    for (std::size_t i = 0; i < segments.size(); ++i)
        if (!used[i]) follow(i);

    struct Join {
        double gap;
        std::size_t from, to;
    };
    std::vector<Join> joins;
    for (std::size_t i = 0; i < open.size(); ++i)
        for (std::size_t j = 0; j < open.size(); ++j) {
            const double d = distance(open[i].back(), open[j].front());
            if (d <= max_gap) joins.push_back({d, i, j});
        }
    std::sort(joins.begin(), joins.end(), [](const Join& a, const Join& b) { return a.gap < b.gap; });
    const std::size_t none = open.size();
    std::vector<std::size_t> next(open.size(), none), prev(open.size(), none);
    for (const Join& j : joins)
        if (next[j.from] == none && prev[j.to] == none) next[j.from] = j.to, prev[j.to] = j.from, ++stats.gaps_closed;
    std::vector<bool> taken(open.size(), false);
    for (std::size_t i = 0; i < open.size(); ++i) {
        if (taken[i]) continue;
        std::size_t k = i;
        bool closed = false;
        Ring ring;
        while (k != none && !taken[k]) {
            taken[k] = true;
            ring.insert(ring.end(), open[k].begin(), open[k].end());
            k = next[k];
            closed = k == i;
        }
        if (closed) loops.push_back(std::move(ring));
        else ++stats.chains_dropped;
    }
    return loops;
}

bool inside(Vec2 p, const Ring& ring) {
    bool in = false;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
        if ((ring[i].y > p.y) != (ring[j].y > p.y) &&
            p.x < (ring[j].x - ring[i].x) * (p.y - ring[i].y) / (ring[j].y - ring[i].y) + ring[i].x)
            in = !in;
    return in;
}

// A region is planar when a triangle lying in the plane is inside its material.
void flag_planar(std::vector<Region>& regions, const std::vector<Vec2>& in_plane) {
    for (Region& region : regions)
        for (Vec2 c : in_plane) {
            bool in_hole = false;
            for (const Ring& h : region.holes) in_hole = in_hole || inside(c, h);
            region.planar = region.planar || (inside(c, region.outer) && !in_hole);
        }
}

}  // namespace

TriangleSlicer::TriangleSlicer(const std::vector<Triangle>& triangles, double max_gap_mm) : max_gap_(max_gap_mm) {
    std::unordered_map<VertexKey, int, VertexKeyHash> ids;
    auto id_of = [&](Vec3 p) {
        auto [it, fresh] = ids.emplace(VertexKey{bits(p.x), bits(p.y), bits(p.z)}, static_cast<int>(vertices_.size()));
        if (fresh) vertices_.push_back(p);
        return it->second;
    };
    for (const Triangle& t : triangles) {
        Face f{{id_of(t.a), id_of(t.b), id_of(t.c)}, 0, 0};
        if (f.v[0] == f.v[1] || f.v[1] == f.v[2] || f.v[2] == f.v[0]) continue;
        f.zmin = std::min({t.a.z, t.b.z, t.c.z});
        f.zmax = std::max({t.a.z, t.b.z, t.c.z});
        faces_.push_back(f);
    }
    std::sort(faces_.begin(), faces_.end(), [](const Face& a, const Face& b) { return a.zmin < b.zmin; });
}

Layer TriangleSlicer::slice(double z, TriangleSliceStats* stats_out) const {
    TriangleSliceStats stats;
    std::vector<Segment> segments;
    std::vector<Vec2> in_plane;  // centroids of triangles lying in the plane
    const auto end = std::upper_bound(faces_.begin(), faces_.end(), z,
                                      [](double value, const Face& f) { return value < f.zmin; });
    for (auto it = faces_.begin(); it != end; ++it) {
        const Face& f = *it;
        if (f.zmax < z) continue;
        bool above[3];
        int count_above = 0;
        for (int k = 0; k < 3; ++k) count_above += (above[k] = vertices_[f.v[k]].z >= z) ? 1 : 0;
        if (f.zmin == z && f.zmax == z) {
            const Vec3 a = vertices_[f.v[0]], b = vertices_[f.v[1]], c = vertices_[f.v[2]];
            in_plane.push_back({(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3});
        }
        if (count_above == 0 || count_above == 3) continue;
        Segment s;
        for (int k = 0; k < 3; ++k) {
            const int a = f.v[k], b = f.v[(k + 1) % 3];
            if (above[k] == above[(k + 1) % 3]) continue;
            // Counter-clockwise seen from outside: the contour runs from the
            // edge crossed downwards to the edge crossed upwards.
            if (above[k]) s.from = crossing(vertices_, a, b, z), s.from_edge = edge_key(a, b);
            else s.to = crossing(vertices_, a, b, z), s.to_edge = edge_key(a, b);
        }
        segments.push_back(s);
    }
    stats.segments = segments.size();
    const std::vector<Ring> loops = chain(segments, max_gap_, stats);

    ClipperLib::Clipper clipper;
    for (const Ring& loop : loops)
        if (loop.size() >= 3) clipper.AddPath(to_clipper(loop), ClipperLib::ptSubject, true);
    ClipperLib::PolyTree tree;
    clipper.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    Layer layer;
    layer.z = z;
    layer.regions = regions_of(tree);
    flag_planar(layer.regions, in_plane);
    if (stats.chains_dropped > 0)
        layer.warnings.push_back(std::to_string(stats.chains_dropped) + " open contour(s) dropped at z=" +
                                 std::to_string(z));
    if (stats_out) *stats_out = stats;
    return layer;
}

}  // namespace lamina::compare
