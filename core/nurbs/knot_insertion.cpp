// Public knot insertion: checks the request, then inserts on the homogeneous grid.
#include "core/nurbs/knot_insertion.hpp"

#include <string>

#include "core/error.hpp"
#include "core/nurbs/homogeneous_grid.hpp"
#include "core/nurbs/knot_vector.hpp"
#include "core/nurbs/surface_check.hpp"

namespace lamina {
namespace {

NurbsSurface insert(const NurbsSurface& surface, bool along_u, double t, int times) {
    check_surface_shape(surface);
    if (times <= 0) return surface;
    const std::string name = along_u ? "insert_knot_u" : "insert_knot_v";
    const double lo = along_u ? surface.u_min() : surface.v_min();
    const double hi = along_u ? surface.u_max() : surface.v_max();
    if (!(t > lo && t < hi)) {
        throw InputError(name + ": " + std::to_string(t) + " is not inside the open domain (" +
                         std::to_string(lo) + ", " + std::to_string(hi) + ")");
    }
    const std::vector<double>& knots = along_u ? surface.knots_u : surface.knots_v;
    const int degree = along_u ? surface.degree_u : surface.degree_v;
    const int multiplicity = knot_multiplicity(knots, t);
    if (multiplicity + times > degree) {
        throw InputError(name + ": inserting " + std::to_string(t) + " " + std::to_string(times) +
                         " times would make its multiplicity " +
                         std::to_string(multiplicity + times) + ", above the degree " +
                         std::to_string(degree));
    }
    detail::HomogeneousGrid grid = detail::to_homogeneous(surface);
    detail::insert_knot(grid, along_u, t, times);
    return detail::to_surface(grid);
}

}  // namespace

NurbsSurface insert_knot_u(const NurbsSurface& surface, double u, int times) {
    return insert(surface, true, u, times);
}

NurbsSurface insert_knot_v(const NurbsSurface& surface, double v, int times) {
    return insert(surface, false, v, times);
}

}  // namespace lamina
