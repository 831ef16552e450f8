// Fast evaluation of one rational Bezier patch on a regular (s, t) grid, the
// inner loop of sampling (ALGORITHM.md step 4): Bernstein values are tabled
// once per grid and the homogeneous net is contracted first along s, then
// along t, a row's points in one branch-free loop that the compiler
// vectorises (x and y are kept for the needed points, which include every
// one within reach of the plane, that may become a sample). The contractions are the grid's iso-curves (row i: the curve
// t ↦ S(s_i, t); column j: s ↦ S(s, t_j)), kept so that a crossing on a grid
// edge is root-found on one curve instead of the whole net. Only the heights
// of points that may lie near the slicing plane are computed: a row (column)
// whose iso-curve's control heights all lie beyond the reach of the plane is
// far from it everywhere (a rational Bezier curve with positive weights lies
// in the hull of its control points), and its points only need their side.
// Also evaluates single points with first derivatives. Scratch buffers
// live in the object; one per thread.
#pragma once

#include <vector>

#include "core/geometry/vec.hpp"
#include "core/nurbs/bezier_patch.hpp"

namespace lamina {

class PatchGrid {
public:
    // Evaluates `patch` at s_i = i/(ns-1), t_j = j/(nt-1); ns, nt >= 2.
    // Results are row-major [i * nt + j]. The height z − z_plane (0 within
    // on_plane_epsilon_mm) is computed at (i, j) when row i and column j are
    // both needed (see needed_row); elsewhere the point lies more than
    // `reach` from the plane, and height_at gives ±far_mm on its side.
    void evaluate(const BezierPatch& patch, int ns, int nt, double z_plane, double reach);
    // The point (i, j), for a point within `reach` of the plane (its x and y
    // are kept from evaluate only there).
    Vec3 at(int i, int j) const;
    double height_at(int i, int j) const { return heights_[static_cast<std::size_t>(i * nt_ + j)]; }
    const std::vector<double>& heights() const { return heights_; }
    int ns() const { return ns_; }
    int nt() const { return nt_; }
    // A row is needed when its iso-curve may come within reach of the plane,
    // or its neighbour's may, or its neighbour lies far on the other side;
    // likewise a column. The needed rows lie in [first_row, last_row] (empty
    // when first_row > last_row), the needed columns in [first_col, last_col].
    bool needed_row(int i) const { return row_side_[static_cast<std::size_t>(i)] == 0; }
    bool needed_col(int j) const { return col_side_[static_cast<std::size_t>(j)] == 0; }
    int first_row() const { return first_row_; }
    int last_row() const { return last_row_; }
    int first_col() const { return first_col_; }
    int last_col() const { return last_col_; }
    // The height offset of points not computed (mm; beyond any model).
    static constexpr double far_mm = 1e30;

    // The exact surface point where the grid edge from (i, j) to (i, j+1)
    // (along_t) or to (i+1, j) (along s) meets the plane z = z_plane. h0, h1:
    // the heights (z − z_plane) of the edge's ends, of opposite signs or one
    // of them 0. `s`, `t` receive the local parameters of the point.
    void edge_crossing(int i, int j, bool along_t, double z_plane, double h0, double h1,
                       double& s, double& t, Vec3& point);

private:
    const Vec4* row_curve(int i) const { return &partial_[static_cast<std::size_t>(i * cols_)]; }
    const Vec4* column_curve(int j);  // s ↦ S(s, t_j), rows_ coefficients
    void basis_t_at(int j, double* out) const;  // B_b(t_j) for every b, into out[0 … cols_)
    // evaluate()'s sums for a net of kRows × kCols (0: the patch's own).
    template <int kRows, int kCols>
    void evaluate_heights(double z_plane, double reach);

    const BezierPatch* patch_ = nullptr;
    int ns_ = 0, nt_ = 0, rows_ = 0, cols_ = 0;
    std::vector<double> basis_s_;  // [i * rows + a] = B_a(s_i)
    int basis_s_degree_ = -1, basis_s_count_ = 0;  // what basis_s_ holds
    // By function, so a row's loop over j reads it in order: [b * nt + j] = B_b(t_j).
    std::vector<double> basis_t_lanes_;
    int basis_t_degree_ = -1, basis_t_count_ = 0;  // what basis_t_lanes_ holds
    std::vector<Vec4> partial_;  // [i * cols + b]: contracted along s (row curves)
    std::vector<double> heights_;  // z − z_plane of every point, [i * nt + j]
    std::vector<Vec2> xy_;         // x, y of the points within reach (others unset)
    double z_plane_ = 0;
    std::vector<Vec4> column_;     // lazily built column curves, [j * rows + a]
    std::vector<char> has_column_;
    // Per row / column: 0 needed, +1 or −1 wholly far above or below.
    std::vector<signed char> row_side_, col_side_;
    std::vector<double> far_row_;  // ±far_mm on each column's side (0 for a needed one), [j]
    int first_row_ = 0, last_row_ = -1, first_col_ = 0, last_col_ = -1;
};

// Bernstein polynomials of degree n at x (n <= kMaxDegree), into out[0..n].
void bernstein(int degree, double x, double* out);

// Point at local (s, t): cheaper than the general evaluator for the root finder.
Vec3 patch_point(const BezierPatch& patch, double s, double t);

// Its z alone (the same value, half the work): for searches along the height.
double patch_z(const BezierPatch& patch, double s, double t);

// Point and the un-normalised normal Ss × St at local (s, t).
void patch_point_and_normal(const BezierPatch& patch, double s, double t, Vec3& point,
                            Vec3& normal);

inline Vec3 PatchGrid::at(int i, int j) const {
    const auto k = static_cast<std::size_t>(i * nt_ + j);
    return {xy_[k].x, xy_[k].y, z_plane_ + heights_[k]};
}

}  // namespace lamina
