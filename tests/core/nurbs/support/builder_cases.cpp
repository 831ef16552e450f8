// Analytic descriptions of the builders' solids (see builder_cases.hpp).
#include "tests/core/nurbs/support/builder_cases.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/nurbs/builders.hpp"

namespace lamina::test {
namespace {

constexpr double kPi = std::numbers::pi;

double excess(double value, double lo, double hi) {
    return std::max({0.0, lo - value, value - hi});
}

Vec3 unit(Vec3 v) {
    return v / norm(v);
}

SolidCase torus_case(Vec3 c, double major, double minor) {
    SolidCase k;
    k.label = "torus";
    k.body = make_torus(c, major, minor);
    k.size = major + minor;
    k.volume = 2 * kPi * kPi * major * minor * minor;
    auto tube_offset = [c, major](Vec3 p) {
        const Vec3 d = p - c;
        const double rho = std::hypot(d.x, d.y);
        return Vec3{(rho - major) * d.x / rho, (rho - major) * d.y / rho, d.z};
    };
    k.off_shape = [tube_offset, minor](int, Vec3 p) {
        return std::abs(norm(tube_offset(p)) - minor);
    };
    k.outward = [tube_offset](int, Vec3 p) { return unit(tube_offset(p)); };
    k.inside = [tube_offset, minor](Vec3 p) { return norm(tube_offset(p)) < minor; };
    return k;
}

SolidCase cone_case(Vec3 b, double r, double h) {
    SolidCase k;
    k.label = "cone";
    k.body = make_cone(b, r, h);
    k.size = std::max(r, h);
    k.volume = kPi * r * r * h / 3;
    k.off_shape = [b, r, h](int face, Vec3 p) {
        const double z = p.z - b.z;
        const double rho = std::hypot(p.x - b.x, p.y - b.y);
        if (face == 0) return std::max(std::abs(rho - r * (1 - z / h)), excess(z, 0, h));
        return std::max(std::abs(z), excess(rho, 0, r));
    };
    k.outward = [b, r, h](int face, Vec3 p) {
        if (face == 1) return Vec3{0, 0, -1};
        const double theta = std::atan2(p.y - b.y, p.x - b.x);
        return unit({h * std::cos(theta), h * std::sin(theta), r});
    };
    k.inside = [b, r, h](Vec3 p) {
        const double z = p.z - b.z;
        return z > 0 && z < h && std::hypot(p.x - b.x, p.y - b.y) < r * (1 - z / h);
    };
    return k;
}

// Signed L∞-style distance to the boundary of an axis-aligned box: zero on
// it, negative inside, positive outside; `axis` receives the closest side.
double box_distance(Vec3 min, Vec3 max, Vec3 p, int* axis = nullptr) {
    const Vec3 c = (min + max) * 0.5;
    const Vec3 half = (max - min) * 0.5;
    const std::array<double, 3> d{std::abs(p.x - c.x) - half.x, std::abs(p.y - c.y) - half.y,
                                  std::abs(p.z - c.z) - half.z};
    const auto largest = std::max_element(d.begin(), d.end());
    if (axis != nullptr) *axis = static_cast<int>(largest - d.begin());
    return *largest;
}

Vec3 box_side_normal(Vec3 min, Vec3 max, Vec3 p) {
    int axis = 0;
    box_distance(min, max, p, &axis);
    const Vec3 c = (min + max) * 0.5;
    const std::array<double, 3> offset{p.x - c.x, p.y - c.y, p.z - c.z};
    Vec3 n;
    const double sign = offset[static_cast<std::size_t>(axis)] > 0 ? 1 : -1;
    (axis == 0 ? n.x : axis == 1 ? n.y : n.z) = sign;
    return n;
}

SolidCase box_case(Vec3 min, Vec3 max) {
    SolidCase k;
    k.label = "box";
    k.body = make_box(min, max);
    const Vec3 s = max - min;
    k.size = std::max({s.x, s.y, s.z});
    k.volume = s.x * s.y * s.z;
    k.off_shape = [min, max](int, Vec3 p) { return std::abs(box_distance(min, max, p)); };
    k.outward = [min, max](int, Vec3 p) { return box_side_normal(min, max, p); };
    k.inside = [min, max](Vec3 p) { return box_distance(min, max, p) < 0; };
    return k;
}

SolidCase stepped_case(Vec3 base_min, Vec3 base_size, Vec3 top_size) {
    SolidCase k;
    k.label = "stepped block";
    k.body = make_stepped_block(base_min, base_size, top_size);
    const Vec3 base_max = base_min + base_size;
    const Vec3 top_min{base_min.x + (base_size.x - top_size.x) / 2,
                       base_min.y + (base_size.y - top_size.y) / 2, base_max.z};
    const Vec3 top_max = top_min + top_size;
    k.size = std::max({base_size.x, base_size.y, base_size.z + top_size.z});
    k.volume = base_size.x * base_size.y * base_size.z + top_size.x * top_size.y * top_size.z;
    auto distance = [=](Vec3 p) {
        return std::min(box_distance(base_min, base_max, p), box_distance(top_min, top_max, p));
    };
    k.off_shape = [distance](int, Vec3 p) { return std::abs(distance(p)); };
    k.outward = [=](int, Vec3 p) {
        const double tolerance = 1e-9 * (base_size.x + base_size.y);
        if (std::abs(box_distance(base_min, base_max, p)) < tolerance) {
            return box_side_normal(base_min, base_max, p);
        }
        return box_side_normal(top_min, top_max, p);
    };
    k.inside = [distance](Vec3 p) { return distance(p) < 0; };
    return k;
}

SolidCase hollow_sphere_case(Vec3 c, double outer, double inner) {
    SolidCase k;
    k.label = "hollow sphere";
    k.body = make_hollow_sphere(c, outer, inner);
    k.size = outer;
    k.volume = 4.0 / 3 * kPi * (outer * outer * outer - inner * inner * inner);
    k.off_shape = [c, outer, inner](int face, Vec3 p) {
        return std::abs(distance(p, c) - (face == 0 ? outer : inner));
    };
    k.outward = [c](int face, Vec3 p) { return face == 0 ? unit(p - c) : unit(c - p); };
    k.inside = [c, outer, inner](Vec3 p) {
        const double d = distance(p, c);
        return d > inner && d < outer;
    };
    return k;
}

}  // namespace

SolidCase sphere_case(Vec3 c, double radius) {
    SolidCase k;
    k.label = "sphere";
    k.body = make_sphere(c, radius);
    k.size = radius;
    k.volume = 4.0 / 3 * kPi * radius * radius * radius;
    k.off_shape = [c, radius](int, Vec3 p) { return std::abs(distance(p, c) - radius); };
    k.outward = [c](int, Vec3 p) { return unit(p - c); };
    k.inside = [c, radius](Vec3 p) { return distance(p, c) < radius; };
    return k;
}

SolidCase cylinder_case(Vec3 a, Vec3 b, double r) {
    SolidCase k;
    k.label = "cylinder";
    k.body = make_cylinder(a, b, r);
    const double length = distance(a, b);
    const Vec3 d = (b - a) / length;
    k.size = std::max(r, length);
    k.volume = kPi * r * r * length;
    auto axial = [a, d](Vec3 p) { return dot(p - a, d); };
    auto radial = [a, d](Vec3 p) { return (p - a) - d * dot(p - a, d); };
    k.off_shape = [=](int face, Vec3 p) {
        const double t = axial(p);
        const double rho = norm(radial(p));
        if (face == 0) return std::max(std::abs(rho - r), excess(t, 0, length));
        return std::max(std::abs(face == 1 ? t : t - length), excess(rho, 0, r));
    };
    k.outward = [=](int face, Vec3 p) { return face == 0 ? unit(radial(p)) : face == 1 ? -d : d; };
    k.inside = [=](Vec3 p) {
        const double t = axial(p);
        return t > 0 && t < length && norm(radial(p)) < r;
    };
    return k;
}

std::vector<SolidCase> builder_cases() {
    std::vector<SolidCase> cases;
    cases.push_back(sphere_case({3, -2, 20}, 20));
    cases.push_back(torus_case({1, 2, 5}, 20, 5));
    cases.push_back(cone_case({1, 2, 0}, 20, 30));
    cases.push_back(cylinder_case({-30, 0, 10}, {30, 0, 10}, 10));
    cases.back().label += " along x";
    cases.push_back(cylinder_case({1, 1, 1}, {11, 21, -29}, 3));
    cases.back().label += " along a skew axis";
    cases.push_back(cylinder_case({0, 5, 40}, {0, 5, 0}, 7));
    cases.back().label += " along -z";
    cases.push_back(box_case({-20, -15, 0}, {20, 15, 20}));
    cases.push_back(stepped_case({-20, -20, 0}, {40, 40, 10}, {20, 20, 10}));
    cases.push_back(hollow_sphere_case({0, 0, 20}, 20, 15));
    return cases;
}

}  // namespace lamina::test
