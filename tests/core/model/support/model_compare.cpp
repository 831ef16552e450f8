// Test support: bit-for-bit model comparison (see model_compare.hpp).
#include "tests/core/model/support/model_compare.hpp"

#include <bit>
#include <cstdint>
#include <sstream>

namespace lamina::test {
namespace {

bool same_bits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

std::string show(double a, double b) {
    std::ostringstream out;
    out.precision(17);
    out << a << " vs " << b;
    return out.str();
}

std::string compare_numbers(const std::vector<double>& a, const std::vector<double>& b,
                            const std::string& what) {
    if (a.size() != b.size())
        return what + ": " + std::to_string(a.size()) + " vs " + std::to_string(b.size()) +
               " values";
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!same_bits(a[i], b[i]))
            return what + "[" + std::to_string(i) + "]: " + show(a[i], b[i]);
    }
    return "";
}

std::string compare_faces(const Face& a, const Face& b, const std::string& where) {
    const NurbsSurface& s = a.surface;
    const NurbsSurface& t = b.surface;
    if (s.degree_u != t.degree_u || s.degree_v != t.degree_v) return where + ": degrees differ";
    if (s.rows != t.rows || s.cols != t.cols) return where + ": control net sizes differ";
    if (a.reversed != b.reversed) return where + ": reversed differs";
    if (auto d = compare_numbers(s.knots_u, t.knots_u, where + " knots_u"); !d.empty()) return d;
    if (auto d = compare_numbers(s.knots_v, t.knots_v, where + " knots_v"); !d.empty()) return d;
    if (s.control_points.size() != t.control_points.size())
        return where + ": control point counts differ";
    for (std::size_t k = 0; k < s.control_points.size(); ++k) {
        const WeightedPoint& p = s.control_points[k];
        const WeightedPoint& q = t.control_points[k];
        const std::vector<double> x{p.point.x, p.point.y, p.point.z, p.weight};
        const std::vector<double> y{q.point.x, q.point.y, q.point.z, q.weight};
        if (auto d = compare_numbers(
                x, y, where + " control point " + std::to_string(k) + " (x, y, z, w)");
            !d.empty())
            return d;
    }
    if (a.trim.size() != b.trim.size()) return where + ": trim loop counts differ";
    for (std::size_t k = 0; k < a.trim.size(); ++k) {
        std::vector<double> x, y;
        for (Vec2 p : a.trim[k]) x.insert(x.end(), {p.x, p.y});
        for (Vec2 p : b.trim[k]) y.insert(y.end(), {p.x, p.y});
        if (auto d =
                compare_numbers(x, y, where + " trim loop " + std::to_string(k) + " (u, v, …)");
            !d.empty())
            return d;
    }
    return "";
}

}  // namespace

std::string first_difference(const Model& a, const Model& b) {
    if (a.units != b.units) return "units: " + a.units + " vs " + b.units;
    if (a.bodies.size() != b.bodies.size()) return "body counts differ";
    for (std::size_t i = 0; i < a.bodies.size(); ++i) {
        const std::string where = "body " + std::to_string(i);
        if (a.bodies[i].name != b.bodies[i].name) return where + ": names differ";
        if (a.bodies[i].faces.size() != b.bodies[i].faces.size())
            return where + ": face counts differ";
        for (std::size_t f = 0; f < a.bodies[i].faces.size(); ++f) {
            const std::string d = compare_faces(a.bodies[i].faces[f], b.bodies[i].faces[f],
                                                where + " face " + std::to_string(f));
            if (!d.empty()) return d;
        }
    }
    return "";
}

}  // namespace lamina::test
