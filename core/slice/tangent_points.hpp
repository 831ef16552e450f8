// Points where a piece of a surface touches the slicing plane between its
// grid points (ALGORITHM.md steps 4-5). A touch is seen only through samples
// exactly on the plane (they mark both voxels of a cell: STRONG). A grid
// hits such a point only by luck: at a knot line, at a piece's border. The
// imported torus has its bottom circle inside a Bezier span, so at z = 0 all
// its samples were a hair above the plane and the curve touch was lost.
// Here every grid line's interior extremum of the height that a parabola
// through three neighbours puts within 1e-3 τ of the plane is refined
// (golden-section search along the line, then alternately across, for a
// point touch between lines); those that reach the plane within
// on_plane_epsilon_mm are returned as local (s, t) of the piece. Only grid
// points within τ of the plane are looked at (a touch has one within a grid
// spacing, under τ/2). A piece whose grid already has a point on the plane
// gets none.
// Run by the slicing thread, per piece, inside PatchSampler.
#pragma once

#include <vector>

#include "core/geometry/vec.hpp"
#include "core/nurbs/bezier_patch.hpp"

namespace lamina {

// heights: z − z_plane on the ns × nt grid s_i = i/(ns−1), t_j = j/(nt−1),
// row-major [i * nt + j]; `near`: the indices i * nt + j, in increasing
// order, of every height within τ of 0 (the heights of their four
// neighbours must be true ones). The points are appended to `out`.
void tangent_points(const BezierPatch& piece, double z_plane, const std::vector<double>& heights,
                    int ns, int nt, double tolerance, const std::vector<int>& near,
                    std::vector<Vec2>& out);

// The same over the whole grid, returned.
std::vector<Vec2> tangent_points(const BezierPatch& piece, double z_plane,
                                 const std::vector<double>& heights, int ns, int nt,
                                 double tolerance);

}  // namespace lamina
