// A Bezier patch's control points divided through by their weights once,
// into plain doubles, for rules that read each point several times: the
// sampler's bounds, grid resolution and split direction, the patch index's
// split direction. Plain doubles because an array of Vec3 would be
// zero-filled, all (kMaxDegree + 1)² of it, every time. Plain values; any
// thread.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/geometry/vec.hpp"
#include "core/nurbs/bezier_patch.hpp"
#include "core/nurbs/knot_vector.hpp"

namespace lamina {

struct ProjectedNet {
    double xyz[3 * (kMaxDegree + 1) * (kMaxDegree + 1)];
    int rows = 0, cols = 0;

    Vec3 at(int i, int j) const {
        const double* p = &xyz[3 * (i * cols + j)];
        return {p[0], p[1], p[2]};
    }
    double z(int i, int j) const { return xyz[3 * (i * cols + j) + 2]; }
};

// Fills `net` with `patch`'s projected control points.
inline void project_points(const BezierPatch& patch, ProjectedNet& net) {
    net.rows = patch.rows();
    net.cols = patch.cols();
    for (int i = 0; i < net.rows; ++i)
        for (int j = 0; j < net.cols; ++j) {
            const Vec3 p = patch.cp(i, j).project();
            double* out = &net.xyz[3 * (i * net.cols + j)];
            out[0] = p.x;
            out[1] = p.y;
            out[2] = p.z;
        }
}

// The largest change of control height between neighbouring rows of the
// net (along_s) or between neighbouring columns: a patch rises through a
// horizontal plane mostly along the parameter with the larger, and halving
// across it reduces its z-extent fastest.
inline double largest_rise(const ProjectedNet& net, bool along_s) {
    const int di = along_s ? 1 : 0, dj = along_s ? 0 : 1;
    double rise = 0;
    for (int i = 0; i + di < net.rows; ++i)
        for (int j = 0; j + dj < net.cols; ++j) rise = std::max(rise, std::abs(net.z(i + di, j + dj) - net.z(i, j)));
    return rise;
}

}  // namespace lamina
