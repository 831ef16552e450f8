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
// on_plane_epsilon_mm are returned as local (s, t) of the piece. A piece
// whose height is strictly monotone along s or t (height_monotone_direction)
// is not searched: it has no horizontal tangent plane, so no touch. Only grid
// points within τ of the plane are looked at (a touch has one within a grid
// spacing, under τ/2). A piece whose grid already has a point on the plane
// gets none.
// Run by the slicing thread, per piece, inside PatchSampler.
#pragma once

#include <vector>

#include "core/geometry/vec.hpp"
#include "core/nurbs/bezier_patch.hpp"

namespace lamina {

// Whether z is strictly monotone along t (or along s) over the whole closed
// piece, judged from its control net: positive weights, and every control
// height of each column (row) beyond every height of the one before, all the
// same way, by more than 1e-9 mm. Then no point of the piece has a
// horizontal tangent plane, so the piece cannot touch any plane; the search
// below skips it. Proof, along t (along s likewise): fix s. The row curve
// t ↦ S(s, t) is a rational Bezier curve whose b-th control height is
// z_b(s) = Σ_a B_a(s) w_ab z_ab / Σ_a B_a(s) w_ab, a convex combination of
// column b's heights, so z_0(s) < z_1(s) < … < z_n(s). For any level c,
// z(s, t) − c has the sign of Σ_b W_b(s) (z_b(s) − c) B_b(t) (W_b(s) > 0 the
// blended weights), whose Bernstein coefficients change sign at most once:
// by Descartes' rule of signs for the Bernstein basis it has at most one
// root in (0, 1), counted with multiplicity, so none is double and z_t ≠ 0
// at every interior t (take c = z(s, t)); at the ends z_t = n (W_1/W_0)
// (z_1 − z_0) ≠ 0 and likewise at t = 1. So S_t has a non-zero z component
// everywhere: the tangent plane is never horizontal, every point of the
// piece on a plane is a transversal crossing of the row curve through it
// (root-found as an edge crossing), and the rows' grid heights are strictly
// monotone (the margin is far above the rounding of z / w).
// Which way that proof holds: along_s when z is strictly monotone along s
// (every iso-t column s ↦ S(s, t) meets any plane at most once, transversally),
// along_t likewise, none when neither holds (along_s is tried first).
enum class MonotoneDirection { none, along_s, along_t };
MonotoneDirection height_monotone_direction(const BezierPatch& piece);

// heights: z − z_plane on the ns × nt grid s_i = i/(ns−1), t_j = j/(nt−1),
// row-major [i * nt + j]; `near`: the indices i * nt + j, in increasing
// order, of every height within τ of 0 (the heights of their four
// neighbours must be true ones); `monotone`: height_monotone_direction of
// the piece, which the caller has at hand. The points are appended to `out`.
void tangent_points(const BezierPatch& piece, double z_plane, const std::vector<double>& heights,
                    int ns, int nt, double tolerance, const std::vector<int>& near,
                    MonotoneDirection monotone, std::vector<Vec2>& out);

// The same over the whole grid, returned.
std::vector<Vec2> tangent_points(const BezierPatch& piece, double z_plane,
                                 const std::vector<double>& heights, int ns, int nt,
                                 double tolerance);

}  // namespace lamina
