// The distance from a point to the nearest of many segments, for the
// Hausdorff errors of the comparison: a static tree of axis-aligned boxes
// over the segments (split at the median of the longer side), searched
// branch and bound, nearest box first. A query costs about log n box tests
// wherever the point is — also far from every segment, where a uniform grid
// must search ring after ring of empty cells or fall back to all segments
// (the O(n²) that made a layer missing half its outline cost seconds).
// Pure computation; built once, then read-only (queries from any thread).
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/slice/layer.hpp"

namespace lamina::compare {

class SegmentDistance {
public:
    // Adds the edges of a polyline (closed: also last → first). A single
    // point counts as a segment of length zero.
    void add(const std::vector<Vec2>& points, bool closed);
    // Builds the tree; call after the last add and before the first query.
    void build();
    bool empty() const { return segments_.empty(); }
    // Distance to the nearest segment (+∞ when there are none).
    double distance(Vec2 p) const;

private:
    struct Segment {
        Vec2 a, b;
    };
    struct Node {
        Vec2 lo, hi;                  // box of its segments
        std::size_t first = 0, count = 0;  // leaf: segments_[first, first + count)
        std::size_t left = 0, right = 0;   // inner: children (count == 0)
    };
    std::size_t build_node(std::size_t first, std::size_t count);
    std::vector<Segment> segments_;
    std::vector<Node> nodes_;
};

// How far the rings' edges get from the segments of `to`: within `spacing`
// of the farthest point, as sampling every `spacing` would find it, but by
// branch and bound: vertices first, and an edge is halved only while it
// might hold a point farther than the farthest found so far.
double farthest_sample(const std::vector<const Ring*>& from, const SegmentDistance& to, double spacing);

// The symmetric Hausdorff distance between two sets of closed rings, within
// `spacing` (see farthest_sample) (0 when both are empty, −1 when
// exactly one is).
double ring_hausdorff(const std::vector<const Ring*>& a, const std::vector<const Ring*>& b, double spacing);

}  // namespace lamina::compare
