// Fast evaluation of one rational Bezier patch on a regular (s, t) grid, the
// inner loop of sampling (ALGORITHM.md step 4): Bernstein values are tabled
// once per grid and the homogeneous net is contracted first along s, then
// along t. Also evaluates single points with first derivatives, for root
// finding and normals. Scratch buffers live in the object; one per thread.
#pragma once

#include <vector>

#include "core/geometry/vec.hpp"
#include "core/nurbs/bezier_patch.hpp"

namespace lamina {

class PatchGrid {
public:
    // Evaluates `patch` at s_i = i/(ns-1), t_j = j/(nt-1); ns, nt >= 2.
    // Results are row-major [i * nt + j].
    void evaluate(const BezierPatch& patch, int ns, int nt);
    const Vec3& at(int i, int j) const { return points_[static_cast<std::size_t>(i * nt_ + j)]; }
    int ns() const { return ns_; }
    int nt() const { return nt_; }

private:
    int ns_ = 0, nt_ = 0;
    std::vector<double> basis_s_, basis_t_;
    std::vector<Vec4> partial_;  // [i * cols + b]: contracted along s
    std::vector<Vec3> points_;
};

// Bernstein polynomials of degree n at x (n <= 15), into out[0..n].
void bernstein(int degree, double x, double* out);

// Point at local (s, t): cheaper than the general evaluator for the root finder.
Vec3 patch_point(const BezierPatch& patch, double s, double t);

// Point and the un-normalised normal Ss × St at local (s, t).
void patch_point_and_normal(const BezierPatch& patch, double s, double t, Vec3& point,
                            Vec3& normal);

}  // namespace lamina
