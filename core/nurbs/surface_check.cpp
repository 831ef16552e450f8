// Whole-surface validation (see surface_check.hpp).
#include "core/nurbs/surface_check.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/nurbs/knot_vector.hpp"

namespace lamina {
namespace {

std::string number(double value) {
    std::ostringstream out;
    out.precision(17);
    out << value;
    return out.str();
}

}  // namespace

void check_surface_shape(const NurbsSurface& s) {
    const bool degrees_ok = s.degree_u >= 1 && s.degree_u <= kMaxDegree && s.degree_v >= 1 &&
                            s.degree_v <= kMaxDegree && s.rows > s.degree_u && s.cols > s.degree_v;
    const bool sizes_ok = degrees_ok &&
                          s.knots_u.size() == static_cast<std::size_t>(s.rows + s.degree_u + 1) &&
                          s.knots_v.size() == static_cast<std::size_t>(s.cols + s.degree_v + 1) &&
                          s.control_points.size() ==
                              static_cast<std::size_t>(s.rows) * static_cast<std::size_t>(s.cols);
    if (!sizes_ok) {
        throw InputError("NURBS surface of degree " + std::to_string(s.degree_u) + " x " +
                         std::to_string(s.degree_v) + " with " + std::to_string(s.rows) + " x " +
                         std::to_string(s.cols) + " control points has inconsistent sizes " +
                         "(knots or control points); validate_surface names the field");
    }
}

void validate_surface(const NurbsSurface& surface, const std::string& what) {
    validate_knot_vector(surface.knots_u, surface.degree_u, surface.rows, what + " knots_u");
    validate_knot_vector(surface.knots_v, surface.degree_v, surface.cols, what + " knots_v");
    const auto expected =
        static_cast<std::size_t>(surface.rows) * static_cast<std::size_t>(surface.cols);
    if (surface.control_points.size() != expected) {
        throw InputError(what + " control_points: has " +
                         std::to_string(surface.control_points.size()) + " points but " +
                         std::to_string(surface.rows) + " x " + std::to_string(surface.cols) +
                         " = " + std::to_string(expected) + " are needed");
    }
    for (int i = 0; i < surface.rows; ++i) {
        for (int j = 0; j < surface.cols; ++j) {
            const WeightedPoint& cp = surface.cp(i, j);
            const std::string field =
                what + " control_points[" + std::to_string(i) + "][" + std::to_string(j) + "]";
            if (!(std::isfinite(cp.point.x) && std::isfinite(cp.point.y) &&
                  std::isfinite(cp.point.z))) {
                throw InputError(field + ": coordinates must be finite numbers");
            }
            if (!(std::isfinite(cp.weight) && cp.weight > 0)) {
                throw InputError(field + ".weight: must be a positive number, got " +
                                 number(cp.weight));
            }
        }
    }
}

}  // namespace lamina
