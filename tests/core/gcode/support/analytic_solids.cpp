// Exact sections of the example solids (see analytic_solids.hpp).
#include "tests/core/gcode/support/analytic_solids.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lamina::testing {

namespace {

constexpr int kCircleSegments = 720;
constexpr double kPi = std::numbers::pi;

Ring circle(Vec2 c, double r, bool clockwise) {
    Ring ring;
    for (int i = 0; i < kCircleSegments; ++i) {
        double a = 2 * kPi * i / kCircleSegments;
        if (clockwise) a = -a;
        ring.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
    }
    return ring;
}

Ring rectangle(double hx, double hy) { return {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}}; }

// Radius of a sphere section, or a negative value when the plane misses it.
double sphere_radius(double r, double centre_z, double z) {
    double d = z - centre_z;
    return d * d < r * r ? std::sqrt(r * r - d * d) : -1;
}

double disc_distance(Vec2 p, Vec2 c, double r) { return distance(p, c) - r; }

double box_distance(Vec2 p, double hx, double hy) {
    double dx = std::abs(p.x) - hx, dy = std::abs(p.y) - hy;
    double outside = std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
    return outside + std::min(std::max(dx, dy), 0.0);
}

// The outline of the union of two equal discs at (±c, 0) of radius r > c.
Ring two_disc_union(double c, double r) {
    const double yi = std::sqrt(r * r - c * c);
    // Angles seen from the right disc's centre (c, 0) of the crossing points (0, ±yi).
    const double a0 = std::atan2(yi, -c);  // upper crossing
    Ring ring;
    const int n = kCircleSegments;
    for (int i = 0; i <= n; ++i) {  // right disc: from the lower crossing round to the upper one
        double a = -a0 + (2 * a0) * i / n;
        ring.push_back({c + r * std::cos(a), r * std::sin(a)});
    }
    for (int i = 1; i < n; ++i) {  // left disc: mirror image
        double a = kPi - a0 + (2 * a0) * i / n;
        ring.push_back({-c + r * std::cos(a), r * std::sin(a)});
    }
    return ring;
}

}  // namespace

std::vector<Solid> all_solids() {
    return {Solid::sphere, Solid::cone, Solid::torus, Solid::cylinder,
            Solid::box, Solid::stepped, Solid::two_spheres, Solid::hollow_sphere};
}

std::string name_of(Solid solid) {
    switch (solid) {
        case Solid::sphere: return "sphere";
        case Solid::cone: return "cone";
        case Solid::torus: return "torus";
        case Solid::cylinder: return "cylinder";
        case Solid::box: return "box";
        case Solid::stepped: return "stepped";
        case Solid::two_spheres: return "two_spheres";
        case Solid::hollow_sphere: return "hollow_sphere";
    }
    return "?";
}

Box3 bounds_of(Solid solid) {
    switch (solid) {
        case Solid::sphere: return {{-20, -20, 0}, {20, 20, 40}};
        case Solid::cone: return {{-20, -20, 0}, {20, 20, 30}};
        case Solid::torus: return {{-25, -25, 0}, {25, 25, 10}};
        case Solid::cylinder: return {{-30, -10, 0}, {30, 10, 20}};
        case Solid::box: return {{-20, -15, 0}, {20, 15, 20}};
        case Solid::stepped: return {{-20, -20, 0}, {20, 20, 20}};
        case Solid::two_spheres: return {{-25, -15, 0}, {25, 15, 30}};
        case Solid::hollow_sphere: return {{-20, -20, 0}, {20, 20, 40}};
    }
    return {};
}

Layer section(Solid solid, double z) {
    Layer layer;
    layer.z = z;
    auto disc = [&](Vec2 c, double r) { layer.regions.push_back({circle(c, r, false), {}, false}); };
    switch (solid) {
        case Solid::sphere: {
            double r = sphere_radius(20, 20, z);
            if (r > 0) disc({0, 0}, r);
            break;
        }
        case Solid::cone:
            if (z >= 0 && z < 30) disc({0, 0}, 20 * (1 - z / 30));
            break;
        case Solid::torus: {
            double t = sphere_radius(5, 5, z);
            if (t > 0) layer.regions.push_back({circle({0, 0}, 20 + t, false), {circle({0, 0}, 20 - t, true)}, false});
            break;
        }
        case Solid::cylinder: {
            double t = sphere_radius(10, 10, z);
            if (t > 0) layer.regions.push_back({rectangle(30, t), {}, false});
            break;
        }
        case Solid::box:
            if (z >= 0 && z <= 20) layer.regions.push_back({rectangle(20, 15), {}, false});
            break;
        case Solid::stepped:
            if (z >= 0 && z < 10) layer.regions.push_back({rectangle(20, 20), {}, false});
            else if (z >= 10 && z <= 20) layer.regions.push_back({rectangle(10, 10), {}, false});
            break;
        case Solid::two_spheres: {
            double r = sphere_radius(15, 15, z);
            if (r <= 0) break;
            if (r > 10) layer.regions.push_back({two_disc_union(10, r), {}, false});
            else {
                disc({-10, 0}, r);
                disc({10, 0}, r);
            }
            break;
        }
        case Solid::hollow_sphere: {
            double ro = sphere_radius(20, 20, z), ri = sphere_radius(15, 20, z);
            if (ro <= 0) break;
            Region region{circle({0, 0}, ro, false), {}, false};
            if (ri > 0) region.holes.push_back(circle({0, 0}, ri, true));
            layer.regions.push_back(std::move(region));
            break;
        }
    }
    return layer;
}

double signed_distance(Solid solid, double z, Vec2 p) {
    constexpr double far = 1e9;
    switch (solid) {
        case Solid::sphere: {
            double r = sphere_radius(20, 20, z);
            return r > 0 ? disc_distance(p, {0, 0}, r) : far;
        }
        case Solid::cone:
            return (z >= 0 && z < 30) ? disc_distance(p, {0, 0}, 20 * (1 - z / 30)) : far;
        case Solid::torus: {
            double t = sphere_radius(5, 5, z);
            return t > 0 ? std::abs(norm(p) - 20) - t : far;
        }
        case Solid::cylinder: {
            double t = sphere_radius(10, 10, z);
            return t > 0 ? box_distance(p, 30, t) : far;
        }
        case Solid::box:
            return (z >= 0 && z <= 20) ? box_distance(p, 20, 15) : far;
        case Solid::stepped:
            if (z >= 0 && z < 10) return box_distance(p, 20, 20);
            return (z >= 10 && z <= 20) ? box_distance(p, 10, 10) : far;
        case Solid::two_spheres: {
            double r = sphere_radius(15, 15, z);
            if (r <= 0) return far;
            return std::min(disc_distance(p, {-10, 0}, r), disc_distance(p, {10, 0}, r));
        }
        case Solid::hollow_sphere: {
            double ro = sphere_radius(20, 20, z), ri = sphere_radius(15, 20, z);
            if (ro <= 0) return far;
            double outer = disc_distance(p, {0, 0}, ro);
            return ri > 0 ? std::max(outer, ri - norm(p)) : outer;
        }
    }
    return far;
}

double inscribed_radius(Solid solid, double z) {
    switch (solid) {
        case Solid::sphere: return std::max(0.0, sphere_radius(20, 20, z));
        case Solid::cone: return (z >= 0 && z < 30) ? 20 * (1 - z / 30) : 0;
        case Solid::torus: return std::max(0.0, sphere_radius(5, 5, z));
        case Solid::cylinder: return std::max(0.0, sphere_radius(10, 10, z));
        case Solid::box: return 15;
        case Solid::stepped: return z < 10 ? 20 : 10;
        case Solid::two_spheres: return std::max(0.0, sphere_radius(15, 15, z));
        case Solid::hollow_sphere: {
            double ro = sphere_radius(20, 20, z), ri = sphere_radius(15, 20, z);
            if (ro <= 0) return 0;
            return ri > 0 ? (ro - ri) / 2 : ro;
        }
    }
    return 0;
}

}  // namespace lamina::testing
