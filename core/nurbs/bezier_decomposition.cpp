// Bezier decomposition: every interior knot raised to full multiplicity on
// the homogeneous grid, then the grid cut into (degree_u + 1) × (degree_v + 1)
// blocks that share their boundary rows and columns.
#include "core/nurbs/bezier_decomposition.hpp"

#include <utility>

#include "core/nurbs/homogeneous_grid.hpp"
#include "core/nurbs/knot_vector.hpp"
#include "core/nurbs/surface_check.hpp"

namespace lamina {
namespace {

void raise_to_full_multiplicity(detail::HomogeneousGrid& grid, bool along_u,
                                const std::vector<double>& breakpoints) {
    const int degree = along_u ? grid.degree_u : grid.degree_v;
    for (std::size_t k = 1; k + 1 < breakpoints.size(); ++k) {
        const std::vector<double>& knots = along_u ? grid.knots_u : grid.knots_v;
        const int missing = degree - knot_multiplicity(knots, breakpoints[k]);
        detail::insert_knot(grid, along_u, breakpoints[k], missing);
    }
}

}  // namespace

std::vector<BezierPatch> decompose_to_bezier(const NurbsSurface& surface) {
    check_surface_shape(surface);
    const std::vector<double> us = distinct_knots(surface.knots_u, surface.degree_u, surface.rows);
    const std::vector<double> vs = distinct_knots(surface.knots_v, surface.degree_v, surface.cols);
    detail::HomogeneousGrid grid = detail::to_homogeneous(surface);
    raise_to_full_multiplicity(grid, true, us);
    raise_to_full_multiplicity(grid, false, vs);

    const int p = surface.degree_u;
    const int q = surface.degree_v;
    std::vector<BezierPatch> patches;
    patches.reserve((us.size() - 1) * (vs.size() - 1));
    for (std::size_t a = 0; a + 1 < us.size(); ++a) {
        for (std::size_t b = 0; b + 1 < vs.size(); ++b) {
            BezierPatch patch;
            patch.degree_u = p;
            patch.degree_v = q;
            patch.domain = {us[a], us[a + 1], vs[b], vs[b + 1]};
            patch.control_points.reserve(static_cast<std::size_t>((p + 1) * (q + 1)));
            const int row0 = static_cast<int>(a) * p;
            const int col0 = static_cast<int>(b) * q;
            for (int i = 0; i <= p; ++i) {
                for (int j = 0; j <= q; ++j)
                    patch.control_points.push_back(grid.at(row0 + i, col0 + j));
            }
            patches.push_back(std::move(patch));
        }
    }
    return patches;
}

}  // namespace lamina
