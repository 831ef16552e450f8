// The tessellation baseline's layer slicer: the conventional way triangle
// slicers (PrusaSlicer, Cura) cut a mesh, done carefully so the comparison
// with the point-based slicer is fair. Vertices are welded into ids once;
// each triangle the plane crosses gives one directed segment between two
// crossed edges (a vertex exactly on the plane counts as above it, so no
// segment ever starts or ends at a vertex); segments are chained into loops
// by the ids of the edges they share (no float matching); the gaps that
// non-matching face borders leave are closed greedily, shortest first, up
// to `max_gap_mm`; the loops are filled with the non-zero rule (Clipper) into
// regions with holes. A region is flagged planar when a triangle lies in
// the plane inside it. It reports no touch features: a mesh cannot see them.
// Pure computation; one instance may serve many heights from one thread.
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry/triangle.hpp"
#include "core/slice/layer.hpp"

namespace lamina::compare {

struct TriangleSliceStats {
    std::size_t segments = 0;
    std::size_t gaps_closed = 0;     // open chain ends joined across a gap
    std::size_t chains_dropped = 0;  // open chains that could not be closed
};

class TriangleSlicer {
public:
    TriangleSlicer(const std::vector<Triangle>& triangles, double max_gap_mm);

    Layer slice(double z, TriangleSliceStats* stats = nullptr) const;

    std::size_t triangle_count() const { return faces_.size(); }
    std::size_t vertex_count() const { return vertices_.size(); }

private:
    struct Face {
        int v[3];
        double zmin, zmax;
    };
    std::vector<Vec3> vertices_;
    std::vector<Face> faces_;  // sorted by zmin; degenerate (repeated id) ones left out
    double max_gap_;
};

}  // namespace lamina::compare
