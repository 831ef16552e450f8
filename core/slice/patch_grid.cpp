// Grid and point evaluation of rational Bezier patches for the sampler.
#include "core/slice/patch_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "core/nurbs/knot_vector.hpp"
#include "core/slice/layer_samples.hpp"

namespace lamina {

namespace {

// The Bernstein basis of a degree known at compile time (kDegree > 0) or not
// (0), by the de Casteljau-style triangle: stable for x in [0, 1].
template <int kDegree>
void bernstein_of(int count_degree, double x, double* out) {
    const int degree = kDegree > 0 ? kDegree : count_degree;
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

}  // namespace

void bernstein(int degree, double x, double* out) { bernstein_of<0>(degree, x, out); }

namespace {

// Derivatives of the Bernstein basis of degree n: n·(B_{i-1,n-1} − B_{i,n-1}).
void bernstein_derivative(int degree, double x, double* out) {
    if (degree == 0) {
        out[0] = 0;
        return;
    }
    double lower[kMaxDegree + 1];
    bernstein(degree - 1, x, lower);
    for (int i = 0; i <= degree; ++i) {
        double left = i > 0 ? lower[i - 1] : 0;
        double right = i < degree ? lower[i] : 0;
        out[i] = degree * (left - right);
    }
}

constexpr int max_root_iterations = 60;

// Value and derivative of the Bernstein polynomial g[0..degree] at x, and
// the value of w[0..degree] (de Casteljau, both in one pass).
template <int kDegree>
void bernstein_values(const double* g, const double* w, int count_degree, double x, double& value,
                      double& slope, double& weight) {
    const int degree = kDegree > 0 ? kDegree : count_degree;
    if (degree == 0) {
        value = g[0];
        slope = 0;
        weight = w[0];
        return;
    }
    double work_g[kMaxDegree + 1], work_w[kMaxDegree + 1];
    for (int k = 0; k <= degree; ++k) {
        work_g[k] = g[k];
        work_w[k] = w[k];
    }
    const double y = 1 - x;
    for (int level = degree; level > 1; --level)
        for (int k = 0; k < level; ++k) {
            work_g[k] = y * work_g[k] + x * work_g[k + 1];
            work_w[k] = y * work_w[k] + x * work_w[k + 1];
        }
    value = y * work_g[0] + x * work_g[1];
    slope = degree * (work_g[1] - work_g[0]);
    weight = y * work_w[0] + x * work_w[1];
}

// The root in [x0, x1] of g = Z − z_plane·W (Bernstein coefficients g, w on
// [0, 1]: the curve's homogeneous z and weight), whose sign at x0 is that of
// h0 and at x1 that of h1 (opposite, or one is 0): Newton's method from the
// secant guess, kept inside the shrinking bracket, until |z/w − z_plane| is
// below 1e-13 mm (or rounding's floor at that height).
template <int kDegree>
double bracketed_root(const double* g, const double* w, int degree, double z_plane, double x0,
                      double h0, double x1, double h1) {
    if (h0 == 0) return x0;
    if (h1 == 0) return x1;
    const double accuracy = std::max(1e-13, 8e-16 * std::abs(z_plane));
    double lo = x0, hi = x1;  // g(lo) has the sign of h0
    const bool lo_negative = h0 < 0;
    double x = x0 + (x1 - x0) * h0 / (h0 - h1);
    for (int k = 0; k < max_root_iterations; ++k) {
        double value = 0, slope = 0, weight = 0;
        bernstein_values<kDegree>(g, w, degree, x, value, slope, weight);
        if (std::abs(value) <= accuracy * std::abs(weight)) return x;
        if ((value < 0) == lo_negative) lo = x;
        else hi = x;
        double next = slope != 0 ? x - value / slope : (lo + hi) / 2;
        if (!(next > lo && next < hi)) next = (lo + hi) / 2;
        if (hi - lo <= 1e-15) return next;
        x = next;
    }
    return x;
}

// The crossing of the plane by the curve with coefficients curve[0 … degree]
// between x0 and x1: its parameter and point.
template <int kDegree>
double curve_crossing(const Vec4* curve, int count_degree, double z_plane, double x0, double h0,
                      double x1, double h1, Vec3& point) {
    const int degree = kDegree > 0 ? kDegree : count_degree;
    double g[kMaxDegree + 1], w[kMaxDegree + 1];
    for (int k = 0; k <= degree; ++k) {
        g[k] = curve[k].z - z_plane * curve[k].w;
        w[k] = curve[k].w;
    }
    const double x = bracketed_root<kDegree>(g, w, degree, z_plane, x0, h0, x1, h1);
    double basis[kMaxDegree + 1];
    bernstein_of<kDegree>(degree, x, basis);
    Vec4 h{0, 0, 0, 0};
    for (int k = 0; k <= degree; ++k) h = h + curve[k] * basis[k];
    point = h.project();
    return x;
}

}  // namespace

namespace {

// Rows (columns) from their far sides: a row is needed unless it and both
// neighbours are far, the neighbours on its own side. Needed ones get 0.
void mark_needed(std::vector<signed char>& side, int& first, int& last) {
    const int n = static_cast<int>(side.size());
    signed char previous = 0;
    first = n;
    last = -1;
    for (int k = 0; k < n; ++k) {
        const signed char own = side[static_cast<std::size_t>(k)];
        const signed char next = k + 1 < n ? side[static_cast<std::size_t>(k + 1)] : own;
        const bool needed = own == 0 || (k > 0 && previous != own) || next != own;
        previous = own;
        if (needed) {
            side[static_cast<std::size_t>(k)] = 0;
            first = std::min(first, k);
            last = k;
        }
    }
}

}  // namespace

void PatchGrid::evaluate(const BezierPatch& patch, int ns, int nt, double z_plane, double reach) {
    patch_ = &patch;
    z_plane_ = z_plane;
    ns_ = ns;
    nt_ = nt;
    const int rows = patch.rows(), cols = patch.cols();
    rows_ = rows;
    cols_ = cols;
    has_column_.assign(static_cast<std::size_t>(nt), 0);
    column_.resize(static_cast<std::size_t>(nt * rows));
    // Most pieces share their degrees and grid sizes: the tables are kept.
    if (patch.degree_u != basis_s_degree_ || ns != basis_s_count_) {
        basis_s_.resize(static_cast<std::size_t>(ns * rows));
        for (int i = 0; i < ns; ++i)
            bernstein(patch.degree_u, static_cast<double>(i) / (ns - 1),
                      &basis_s_[static_cast<std::size_t>(i * rows)]);
        basis_s_degree_ = patch.degree_u;
        basis_s_count_ = ns;
    }
    if (patch.degree_v != basis_t_degree_ || nt != basis_t_count_) {
        basis_t_lanes_.resize(static_cast<std::size_t>(nt * cols));
        for (int j = 0; j < nt; ++j) {
            double basis[kMaxDegree + 1];
            bernstein(patch.degree_v, static_cast<double>(j) / (nt - 1), basis);
            for (int b = 0; b < cols; ++b) basis_t_lanes_[static_cast<std::size_t>(b * nt + j)] = basis[b];
        }
        basis_t_degree_ = patch.degree_v;
        basis_t_count_ = nt;
    }
    partial_.resize(static_cast<std::size_t>(ns * cols));
    row_side_.resize(static_cast<std::size_t>(ns));
    col_side_.resize(static_cast<std::size_t>(nt));
    heights_.resize(static_cast<std::size_t>(ns * nt));
    xy_.resize(static_cast<std::size_t>(ns * nt));
    // The common degrees with loops of known length (the same sums).
    if (rows == 3 && cols == 3) evaluate_heights<3, 3>(z_plane, reach);
    else if (rows == 3 && cols == 2) evaluate_heights<3, 2>(z_plane, reach);
    else if (rows == 2 && cols == 3) evaluate_heights<2, 3>(z_plane, reach);
    else if (rows == 2 && cols == 2) evaluate_heights<2, 2>(z_plane, reach);
    else if (rows == 4 && cols == 4) evaluate_heights<4, 4>(z_plane, reach);
    else evaluate_heights<0, 0>(z_plane, reach);
}

namespace {

// Which side of the band |z − z_plane| <= margin the control points
// (z[k], w[k]) of a curve lie on: +1 when every z[k] / w[k] lies above it,
// −1 when every one lies below, else 0 (also for a weight that is not
// positive). Compared as z against the band's edge times w (w > 0), which
// needs no division: the two tests differ only within rounding of the
// edge, far inside the margin.
int far_side(const double* z, const double* w, int count, double low_edge, double high_edge) {
    bool above = true, below = true;
    for (int k = 0; k < count; ++k) {
        const bool positive = w[k] > 0;
        above = above & positive & (z[k] > high_edge * w[k]);
        below = below & positive & (z[k] < low_edge * w[k]);
    }
    return above ? 1 : below ? -1 : 0;
}

// The heights z − z_plane (0 within on_plane_epsilon_mm) and x, y of the
// points j0 … j1 of one row, from its curve's coefficients `row` and the
// t-basis by lanes (lanes[b * nt + j] = B_b(t_j)). The loop over j holds no
// branch and reads every array in order, so the compiler evaluates two
// points at once (SSE2 on x86-64, NEON on the Pi); the sums are the same,
// term for term, as one point's (Σ_b row[b] B_b(t_j), then z / w, and
// x / w, y / w). x and y are computed for every point of the span, though
// only those within reach are read: cheaper than a branch per point. The
// arrays never overlap (__restrict, which GCC, Clang and MSVC all take):
// without it the compiler tests for overlap on every row before its loop.
template <int kCols>
void row_points(const Vec4* row, int count_cols, const double* __restrict lanes, int nt, int j0,
                int j1, double z_plane, double* __restrict heights, Vec2* __restrict xy) {
    const int cols = kCols > 0 ? kCols : count_cols;
    double rx[kMaxDegree + 1], ry[kMaxDegree + 1], rz[kMaxDegree + 1], rw[kMaxDegree + 1];
    for (int b = 0; b < cols; ++b) {
        rx[b] = row[b].x;
        ry[b] = row[b].y;
        rz[b] = row[b].z;
        rw[b] = row[b].w;
    }
    for (int j = j0; j <= j1; ++j) {
        const double first = lanes[j];
        double x = rx[0] * first, y = ry[0] * first, z = rz[0] * first, w = rw[0] * first;
        for (int b = 1; b < cols; ++b) {
            const double basis = lanes[b * nt + j];
            x = x + rx[b] * basis;
            y = y + ry[b] * basis;
            z = z + rz[b] * basis;
            w = w + rw[b] * basis;
        }
        const double height = z / w - z_plane;
        heights[j] = std::abs(height) <= on_plane_epsilon_mm ? 0.0 : height;
        xy[j] = Vec2{x / w, y / w};
    }
}

}  // namespace

template <int kRows, int kCols>
void PatchGrid::evaluate_heights(double z_plane, double reach) {
    const int rows = kRows > 0 ? kRows : rows_, cols = kCols > 0 ? kCols : cols_;
    const int ns = ns_, nt = nt_;
    const Vec4* net = patch_->control_points.data();
    const double margin = reach + 1e-9;  // far above rounding: a conservative test
    const double low_edge = z_plane - margin, high_edge = z_plane + margin;
    double z[kMaxDegree + 1], w[kMaxDegree + 1];
    for (int i = 0; i < ns; ++i) {
        const double* bs = &basis_s_[static_cast<std::size_t>(i * rows)];
        Vec4* row = &partial_[static_cast<std::size_t>(i * cols)];
        for (int b = 0; b < cols; ++b) {
            Vec4 sum{0, 0, 0, 0};
            for (int a = 0; a < rows; ++a) sum = sum + net[a * cols + b] * bs[a];
            row[b] = sum;
            z[b] = sum.z;
            w[b] = sum.w;
        }
        row_side_[static_cast<std::size_t>(i)] =
            static_cast<signed char>(far_side(z, w, cols, low_edge, high_edge));
    }
    // The columns' control heights (z and w of s ↦ S(s, t_j)).
    for (int j = 0; j < nt; ++j) {
        double bt[kMaxDegree + 1];
        basis_t_at(j, bt);
        for (int a = 0; a < rows; ++a) {
            double za = 0, wa = 0;
            for (int b = 0; b < cols; ++b) {
                za = za + net[a * cols + b].z * bt[b];
                wa = wa + net[a * cols + b].w * bt[b];
            }
            z[a] = za;
            w[a] = wa;
        }
        col_side_[static_cast<std::size_t>(j)] =
            static_cast<signed char>(far_side(z, w, rows, low_edge, high_edge));
    }
    mark_needed(row_side_, first_row_, last_row_);
    mark_needed(col_side_, first_col_, last_col_);
    // A needed row's far columns hold ±far_mm on their side (far_row_), the
    // needed ones their heights (row_points, over first_col … last_col; a
    // far column between needed ones, rare, gets its far value after).
    far_row_.resize(static_cast<std::size_t>(nt));
    bool gaps = false;
    for (int j = 0; j < nt; ++j) {
        const int side = col_side_[static_cast<std::size_t>(j)];
        far_row_[static_cast<std::size_t>(j)] = side * far_mm;
        gaps = gaps || (side != 0 && j > first_col_ && j < last_col_);
    }
    const double* lanes = basis_t_lanes_.data();
    for (int i = 0; i < ns; ++i) {
        double* out = &heights_[static_cast<std::size_t>(i * nt)];
        const int row_side = row_side_[static_cast<std::size_t>(i)];
        if (row_side != 0) {
            std::fill(out, out + nt, row_side * far_mm);
            continue;
        }
        if (first_col_ > last_col_) {
            std::copy(far_row_.begin(), far_row_.end(), out);
            continue;
        }
        std::copy(far_row_.begin(), far_row_.begin() + first_col_, out);
        std::copy(far_row_.begin() + last_col_ + 1, far_row_.end(), out + last_col_ + 1);
        row_points<kCols>(&partial_[static_cast<std::size_t>(i * cols)], cols, lanes, nt,
                          first_col_, last_col_, z_plane, out, &xy_[static_cast<std::size_t>(i * nt)]);
        if (gaps)
            for (int j = first_col_ + 1; j < last_col_; ++j)
                if (col_side_[static_cast<std::size_t>(j)] != 0) out[j] = far_row_[static_cast<std::size_t>(j)];
    }
}

Vec3 patch_point(const BezierPatch& patch, double s, double t) {
    double bs[kMaxDegree + 1], bt[kMaxDegree + 1];
    bernstein(patch.degree_u, s, bs);
    if (t == 0 || t == 1) {
        // On a border t = 0 or 1 the t-basis is (1, 0 … 0) or (0 … 0, 1)
        // exactly: the point of that border curve, with the same sums.
        const int b = t == 0 ? 0 : patch.cols() - 1;
        Vec4 h{0, 0, 0, 0};
        for (int a = 0; a < patch.rows(); ++a) h = h + patch.cp(a, b) * bs[a];
        return h.project();
    }
    bernstein(patch.degree_v, t, bt);
    if (s == 0 || s == 1) {  // likewise on a border s = 0 or 1
        const int a = s == 0 ? 0 : patch.rows() - 1;
        Vec4 h{0, 0, 0, 0};
        for (int b = 0; b < patch.cols(); ++b) h = h + patch.cp(a, b) * bt[b];
        return h.project();
    }
    Vec4 h{0, 0, 0, 0};
    for (int a = 0; a < patch.rows(); ++a) {
        Vec4 row{0, 0, 0, 0};
        for (int b = 0; b < patch.cols(); ++b) row = row + patch.cp(a, b) * bt[b];
        h = h + row * bs[a];
    }
    return h.project();
}


double patch_z(const BezierPatch& patch, double s, double t) {
    double bs[kMaxDegree + 1], bt[kMaxDegree + 1];
    bernstein(patch.degree_u, s, bs);
    bernstein(patch.degree_v, t, bt);
    // patch_point's sums, z and w components only.
    double z = 0, w = 0;
    if (t == 0 || t == 1) {
        const int b = t == 0 ? 0 : patch.cols() - 1;
        for (int a = 0; a < patch.rows(); ++a) {
            z = z + patch.cp(a, b).z * bs[a];
            w = w + patch.cp(a, b).w * bs[a];
        }
        return z / w;
    }
    if (s == 0 || s == 1) {
        const int a = s == 0 ? 0 : patch.rows() - 1;
        for (int b = 0; b < patch.cols(); ++b) {
            z = z + patch.cp(a, b).z * bt[b];
            w = w + patch.cp(a, b).w * bt[b];
        }
        return z / w;
    }
    for (int a = 0; a < patch.rows(); ++a) {
        double row_z = 0, row_w = 0;
        for (int b = 0; b < patch.cols(); ++b) {
            row_z = row_z + patch.cp(a, b).z * bt[b];
            row_w = row_w + patch.cp(a, b).w * bt[b];
        }
        z = z + row_z * bs[a];
        w = w + row_w * bs[a];
    }
    return z / w;
}

void patch_point_and_normal(const BezierPatch& patch, double s, double t, Vec3& point,
                            Vec3& normal) {
    double bs[kMaxDegree + 1], bt[kMaxDegree + 1], ds[kMaxDegree + 1], dt[kMaxDegree + 1];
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


void PatchGrid::basis_t_at(int j, double* out) const {
    for (int b = 0; b < cols_; ++b) out[b] = basis_t_lanes_[static_cast<std::size_t>(b * nt_ + j)];
}

const Vec4* PatchGrid::column_curve(int j) {
    Vec4* out = &column_[static_cast<std::size_t>(j * rows_)];
    if (!has_column_[static_cast<std::size_t>(j)]) {
        double bt[kMaxDegree + 1];
        basis_t_at(j, bt);
        for (int a = 0; a < rows_; ++a) {
            Vec4 sum{0, 0, 0, 0};
            for (int b = 0; b < cols_; ++b) sum = sum + patch_->cp(a, b) * bt[b];
            out[a] = sum;
        }
        has_column_[static_cast<std::size_t>(j)] = 1;
    }
    return out;
}

void PatchGrid::edge_crossing(int i, int j, bool along_t, double z_plane, double h0, double h1,
                              double& s, double& t, Vec3& point) {
    const Vec4* curve = along_t ? row_curve(i) : column_curve(j);
    const int degree = along_t ? patch_->degree_v : patch_->degree_u;
    const int steps = along_t ? nt_ - 1 : ns_ - 1;
    const int k0 = along_t ? j : i;
    const double x0 = static_cast<double>(k0) / steps, x1 = static_cast<double>(k0 + 1) / steps;
    double x = 0;
    switch (degree) {  // the common degrees with loops of known length (the same sums)
        case 1: x = curve_crossing<1>(curve, 1, z_plane, x0, h0, x1, h1, point); break;
        case 2: x = curve_crossing<2>(curve, 2, z_plane, x0, h0, x1, h1, point); break;
        case 3: x = curve_crossing<3>(curve, 3, z_plane, x0, h0, x1, h1, point); break;
        default: x = curve_crossing<0>(curve, degree, z_plane, x0, h0, x1, h1, point); break;
    }
    s = along_t ? static_cast<double>(i) / (ns_ - 1) : x;
    t = along_t ? x : static_cast<double>(j) / (nt_ - 1);
}

}  // namespace lamina
