// Tangent points of a piece with the plane (see tangent_points.hpp).
#include "core/slice/tangent_points.hpp"

#include <algorithm>
#include <cmath>

#include "core/nurbs/knot_vector.hpp"
#include "core/slice/layer_samples.hpp"
#include "core/slice/patch_grid.hpp"

namespace lamina {
namespace {

// Golden-section search of the smallest sign·(z − z_plane) on the segment
// from `a` to `b` in (s, t); returns the point.
Vec2 line_extremum(const BezierPatch& piece, double z_plane, double sign, Vec2 a, Vec2 b) {
    constexpr double golden = 0.6180339887498949;
    auto f = [&](double x) {
        const Vec2 p = a + (b - a) * x;
        return sign * (patch_z(piece, p.x, p.y) - z_plane);
    };
    double lo = 0, hi = 1;
    double x1 = hi - golden * (hi - lo), x2 = lo + golden * (hi - lo);
    double f1 = f(x1), f2 = f(x2);
    for (int k = 0; k < 64 && hi - lo > 1e-15; ++k) {
        if (f1 <= f2) {
            hi = x2, x2 = x1, f2 = f1;
            x1 = hi - golden * (hi - lo), f1 = f(x1);
        } else {
            lo = x1, x1 = x2, f1 = f2;
            x2 = lo + golden * (hi - lo), f2 = f(x2);
        }
    }
    return a + (b - a) * ((lo + hi) / 2);
}

Vec2 clamp01(Vec2 p) { return {std::clamp(p.x, 0.0, 1.0), std::clamp(p.y, 0.0, 1.0)}; }

// From the extremum along one grid line, alternate across and along (steps
// of one grid spacing each way) until the height reaches the plane — or
// passes through it: a dip smaller than the grid spacing (the plane 1e-7 mm
// inside a pole or an apex), which no grid point sees, is a touch at this
// resolution too (rejected, its cells were all WEAK and the touch was lost).
bool refine(const BezierPatch& piece, double z_plane, double sign, Vec2 a, Vec2 b, Vec2 across,
            Vec2& out) {
    auto reaches = [&](Vec2 q) { return sign * (patch_z(piece, q.x, q.y) - z_plane) <= on_plane_epsilon_mm; };
    Vec2 p = line_extremum(piece, z_plane, sign, a, b);
    const Vec2 along = (b - a) / 2;
    for (int round = 0; round < 4; ++round) {
        if (reaches(p)) {
            out = p;
            return true;
        }
        const bool cross = round % 2 == 0;
        const Vec2 step = cross ? across : along;
        p = line_extremum(piece, z_plane, sign, clamp01(p - step), clamp01(p + step));
    }
    if (!reaches(p)) return false;
    out = p;
    return true;
}

// Whether h[1] is an extremum of three same-signed heights that a parabola
// through them puts within `reach` of the plane.
inline bool worth_refining(double h0, double h1, double h2, double reach) {
    if (h1 == 0 || (h0 > 0) != (h1 > 0) || (h2 > 0) != (h1 > 0) || h0 == 0 || h2 == 0) return false;
    if (std::abs(h1) > std::abs(h0) || std::abs(h1) > std::abs(h2)) return false;
    const double curvature = h0 - 2 * h1 + h2;
    const double extremum = curvature != 0 ? h1 - (h2 - h0) * (h2 - h0) / (8 * curvature) : h1;
    return std::abs(extremum) <= reach || std::abs(h1) <= reach;
}

// Whether the control heights z[a * cols + b] rise (or fall) strictly from
// each line of the net to the next along b (along_t) or along a, every
// height of one line beyond every height of the previous one by more than
// `gap`.
bool lines_separated(const double* z, int rows, int cols, bool along_t, double gap) {
    const int lines = along_t ? cols : rows, length = along_t ? rows : cols;
    auto at = [&](int line, int k) { return along_t ? z[k * cols + line] : z[line * cols + k]; };
    int direction = 0;  // +1 rising, −1 falling
    double previous_low = 0, previous_high = 0;
    for (int line = 0; line < lines; ++line) {
        double low = at(line, 0), high = low;
        for (int k = 1; k < length; ++k) {
            low = std::min(low, at(line, k));
            high = std::max(high, at(line, k));
        }
        if (line > 0) {
            const int step = low > previous_high + gap ? 1 : high < previous_low - gap ? -1 : 0;
            if (step == 0 || (direction != 0 && step != direction)) return false;
            direction = step;
        }
        previous_low = low;
        previous_high = high;
    }
    return lines > 1;
}

}  // namespace

MonotoneDirection height_monotone_direction(const BezierPatch& piece) {
    const int rows = piece.rows(), cols = piece.cols();
    double z[(kMaxDegree + 1) * (kMaxDegree + 1)];
    for (int k = 0; k < rows * cols; ++k) {
        const Vec4& c = piece.control_points[static_cast<std::size_t>(k)];
        if (!(c.w > 0)) return MonotoneDirection::none;
        z[k] = c.z / c.w;
    }
    // 1e-9 mm: far above the rounding of z / w (~1e-14 mm at model sizes),
    // so the grid's computed heights are strictly monotone too.
    constexpr double gap = 1e-9;
    // The net's rows are indexed by s: lines separated along a (rows) is along s.
    if (lines_separated(z, rows, cols, false, gap)) return MonotoneDirection::along_s;
    if (lines_separated(z, rows, cols, true, gap)) return MonotoneDirection::along_t;
    return MonotoneDirection::none;
}

void tangent_points(const BezierPatch& piece, double z_plane, const std::vector<double>& heights,
                    int ns, int nt, double tolerance, const std::vector<int>& near,
                    MonotoneDirection monotone, std::vector<Vec2>& out) {
    if (near.empty() || monotone != MonotoneDirection::none) return;  // no touch can lie in it
    auto h = [&](int i, int j) { return heights[static_cast<std::size_t>(i * nt + j)]; };
    // A grid already on the plane shows the touch (a knot line, a border):
    // more samples along it, a rounding error either side of a cell edge,
    // would only widen its band.
    for (int k : near)
        if (heights[static_cast<std::size_t>(k)] == 0) return;
    const double reach = 1e-3 * tolerance;
    const double ds = 1.0 / (ns - 1), dt = 1.0 / (nt - 1);
    auto at = [&](int i, int j) { return Vec2{i * ds, j * dt}; };
    Vec2 found;
    // Most grid points fail at once: not the least |height| of their three
    // (the cheapest of worth_refining's checks first).
    auto worth = [reach](double h0, double h1, double h2) {
        const double a = std::abs(h1);
        return a <= std::abs(h0) && a <= std::abs(h2) && worth_refining(h0, h1, h2, reach);
    };
    // Rows (along t) in the order of the grid, then columns (along s) in
    // theirs: the few candidates across are kept and sorted.
    std::vector<int> across;
    for (int k : near) {
        const int i = k / nt, j = k - i * nt;
        const double* c = &heights[static_cast<std::size_t>(k)];
        if (j >= 1 && j + 1 < nt && worth(c[-1], c[0], c[1]) &&
            refine(piece, z_plane, c[0] > 0 ? 1.0 : -1.0, at(i, j - 1), at(i, j + 1), {ds, 0}, found))
            out.push_back(found);
        if (i >= 1 && i + 1 < ns && worth(c[-nt], c[0], c[nt])) across.push_back(j * ns + i);
    }
    std::sort(across.begin(), across.end());
    for (int k : across) {
        const int j = k / ns, i = k % ns;
        if (refine(piece, z_plane, h(i, j) > 0 ? 1.0 : -1.0, at(i - 1, j), at(i + 1, j), {0, dt}, found))
            out.push_back(found);
    }
}

std::vector<Vec2> tangent_points(const BezierPatch& piece, double z_plane,
                                 const std::vector<double>& heights, int ns, int nt,
                                 double tolerance) {
    std::vector<int> near;
    for (int k = 0; k < ns * nt; ++k)
        if (std::abs(heights[static_cast<std::size_t>(k)]) <= tolerance) near.push_back(k);
    std::vector<Vec2> points;
    tangent_points(piece, z_plane, heights, ns, nt, tolerance, near, height_monotone_direction(piece), points);
    return points;
}

}  // namespace lamina
