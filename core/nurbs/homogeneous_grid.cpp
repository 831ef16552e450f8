// Boehm knot insertion on a homogeneous control grid (see homogeneous_grid.hpp).
#include "core/nurbs/homogeneous_grid.hpp"

#include <utility>

#include "core/nurbs/knot_vector.hpp"

namespace lamina::detail {
namespace {

// A5.1 for one curve: `points` (n + 1 homogeneous points over `knots`) gains
// `times` copies of t, whose span is k and current multiplicity s.
std::vector<Vec4> insert_into_curve(const std::vector<double>& knots, int degree,
                                    const std::vector<Vec4>& points, double t, int k, int s,
                                    int times) {
    const int p = degree;
    const int n = static_cast<int>(points.size()) - 1;
    const int r = times;
    auto knot = [&knots](int index) { return knots[static_cast<std::size_t>(index)]; };
    std::vector<Vec4> result(static_cast<std::size_t>(n + 1 + r));
    auto q = [&result](int index) -> Vec4& { return result[static_cast<std::size_t>(index)]; };
    auto pw = [&points](int index) { return points[static_cast<std::size_t>(index)]; };
    for (int i = 0; i <= k - p; ++i) q(i) = pw(i);
    for (int i = k - s; i <= n; ++i) q(i + r) = pw(i);
    std::vector<Vec4> temp(static_cast<std::size_t>(p - s + 1));
    for (int i = 0; i <= p - s; ++i) temp[static_cast<std::size_t>(i)] = pw(k - p + i);
    int last = k - p;
    for (int j = 1; j <= r; ++j) {
        last = k - p + j;
        for (int i = 0; i <= p - j - s; ++i) {
            const double alpha = (t - knot(last + i)) / (knot(i + k + 1) - knot(last + i));
            const auto ui = static_cast<std::size_t>(i);
            temp[ui] = temp[ui + 1] * alpha + temp[ui] * (1.0 - alpha);
        }
        q(last) = temp[0];
        q(k + r - j - s) = temp[static_cast<std::size_t>(p - j - s)];
    }
    for (int i = last + 1; i < k - s; ++i) q(i) = temp[static_cast<std::size_t>(i - last)];
    return result;
}

}  // namespace

HomogeneousGrid to_homogeneous(const NurbsSurface& surface) {
    HomogeneousGrid grid{surface.degree_u,
                         surface.degree_v,
                         surface.knots_u,
                         surface.knots_v,
                         surface.rows,
                         surface.cols,
                         {}};
    grid.points.reserve(surface.control_points.size());
    for (const WeightedPoint& cp : surface.control_points) grid.points.push_back(cp.homogeneous());
    return grid;
}

NurbsSurface to_surface(const HomogeneousGrid& grid) {
    NurbsSurface surface;
    surface.degree_u = grid.degree_u;
    surface.degree_v = grid.degree_v;
    surface.knots_u = grid.knots_u;
    surface.knots_v = grid.knots_v;
    surface.rows = grid.rows;
    surface.cols = grid.cols;
    surface.control_points.reserve(grid.points.size());
    for (const Vec4& p : grid.points) surface.control_points.push_back({p.project(), p.w});
    return surface;
}

void insert_knot(HomogeneousGrid& grid, bool along_u, double t, int times) {
    if (times <= 0) return;
    std::vector<double>& knots = along_u ? grid.knots_u : grid.knots_v;
    const int degree = along_u ? grid.degree_u : grid.degree_v;
    const int count = along_u ? grid.rows : grid.cols;
    const int lines = along_u ? grid.cols : grid.rows;
    const int k = find_span(knots, degree, count, t);
    const int s = knot_multiplicity(knots, t);

    HomogeneousGrid refined = grid;
    if (along_u) {
        refined.rows = count + times;
    } else {
        refined.cols = count + times;
    }
    refined.points.assign(static_cast<std::size_t>(refined.rows * refined.cols), Vec4{});
    std::vector<Vec4> curve(static_cast<std::size_t>(count));
    for (int line = 0; line < lines; ++line) {
        for (int m = 0; m < count; ++m) {
            curve[static_cast<std::size_t>(m)] = along_u ? grid.at(m, line) : grid.at(line, m);
        }
        const std::vector<Vec4> inserted = insert_into_curve(knots, degree, curve, t, k, s, times);
        for (int m = 0; m < count + times; ++m) {
            (along_u ? refined.at(m, line) : refined.at(line, m)) =
                inserted[static_cast<std::size_t>(m)];
        }
    }
    std::vector<double>& new_knots = along_u ? refined.knots_u : refined.knots_v;
    new_knots.insert(new_knots.begin() + k + 1, static_cast<std::size_t>(times), t);
    grid = std::move(refined);
}

}  // namespace lamina::detail
