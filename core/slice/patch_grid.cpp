// Grid and point evaluation of rational Bezier patches for the sampler.
#include "core/slice/patch_grid.hpp"

#include <cstddef>

namespace lamina {

void bernstein(int degree, double x, double* out) {
    // de Casteljau-style triangle: stable for x in [0, 1].
    out[0] = 1;
    double y = 1 - x;
    for (int k = 1; k <= degree; ++k) {
        double saved = 0;
        for (int i = 0; i < k; ++i) {
            double value = out[i];
            out[i] = saved + y * value;
            saved = x * value;
        }
        out[k] = saved;
    }
}

void PatchGrid::evaluate(const BezierPatch& patch, int ns, int nt) {
    ns_ = ns;
    nt_ = nt;
    const int rows = patch.rows(), cols = patch.cols();
    basis_s_.resize(static_cast<std::size_t>(ns * rows));
    basis_t_.resize(static_cast<std::size_t>(nt * cols));
    for (int i = 0; i < ns; ++i)
        bernstein(patch.degree_u, static_cast<double>(i) / (ns - 1),
                  &basis_s_[static_cast<std::size_t>(i * rows)]);
    for (int j = 0; j < nt; ++j)
        bernstein(patch.degree_v, static_cast<double>(j) / (nt - 1),
                  &basis_t_[static_cast<std::size_t>(j * cols)]);
    partial_.assign(static_cast<std::size_t>(ns * cols), Vec4{0, 0, 0, 0});
    for (int i = 0; i < ns; ++i) {
        const double* bs = &basis_s_[static_cast<std::size_t>(i * rows)];
        Vec4* row = &partial_[static_cast<std::size_t>(i * cols)];
        for (int a = 0; a < rows; ++a)
            for (int b = 0; b < cols; ++b) row[b] = row[b] + patch.cp(a, b) * bs[a];
    }
    points_.resize(static_cast<std::size_t>(ns * nt));
    for (int i = 0; i < ns; ++i) {
        const Vec4* row = &partial_[static_cast<std::size_t>(i * cols)];
        for (int j = 0; j < nt; ++j) {
            const double* bt = &basis_t_[static_cast<std::size_t>(j * cols)];
            Vec4 h{0, 0, 0, 0};
            for (int b = 0; b < cols; ++b) h = h + row[b] * bt[b];
            points_[static_cast<std::size_t>(i * nt + j)] = h.project();
        }
    }
}

Vec3 patch_point(const BezierPatch& patch, double s, double t) {
    double bs[16], bt[16];
    bernstein(patch.degree_u, s, bs);
    bernstein(patch.degree_v, t, bt);
    Vec4 h{0, 0, 0, 0};
    for (int a = 0; a < patch.rows(); ++a) {
        Vec4 row{0, 0, 0, 0};
        for (int b = 0; b < patch.cols(); ++b) row = row + patch.cp(a, b) * bt[b];
        h = h + row * bs[a];
    }
    return h.project();
}

namespace {

// Derivatives of the Bernstein basis of degree n: n·(B_{i-1,n-1} − B_{i,n-1}).
void bernstein_derivative(int degree, double x, double* out) {
    if (degree == 0) {
        out[0] = 0;
        return;
    }
    double lower[16];
    bernstein(degree - 1, x, lower);
    for (int i = 0; i <= degree; ++i) {
        double left = i > 0 ? lower[i - 1] : 0;
        double right = i < degree ? lower[i] : 0;
        out[i] = degree * (left - right);
    }
}

}  // namespace

void patch_point_and_normal(const BezierPatch& patch, double s, double t, Vec3& point,
                            Vec3& normal) {
    double bs[16], bt[16], ds[16], dt[16];
    bernstein(patch.degree_u, s, bs);
    bernstein(patch.degree_v, t, bt);
    bernstein_derivative(patch.degree_u, s, ds);
    bernstein_derivative(patch.degree_v, t, dt);
    Vec4 h{0, 0, 0, 0}, hs{0, 0, 0, 0}, ht{0, 0, 0, 0};
    for (int a = 0; a < patch.rows(); ++a) {
        Vec4 row{0, 0, 0, 0}, row_t{0, 0, 0, 0};
        for (int b = 0; b < patch.cols(); ++b) {
            row = row + patch.cp(a, b) * bt[b];
            row_t = row_t + patch.cp(a, b) * dt[b];
        }
        h = h + row * bs[a];
        hs = hs + row * ds[a];
        ht = ht + row_t * bs[a];
    }
    point = h.project();
    Vec3 su = (Vec3{hs.x, hs.y, hs.z} - point * hs.w) / h.w;
    Vec3 st = (Vec3{ht.x, ht.y, ht.z} - point * ht.w) / h.w;
    normal = cross(su, st);
}

}  // namespace lamina
