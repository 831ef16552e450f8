// Surface of revolution (The NURBS Book A8.1, full turn) and flat disks.
#include "core/nurbs/revolution.hpp"

#include <array>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/nurbs/knot_vector.hpp"

namespace lamina {
namespace {

// The 9-point quadratic circle: directions of its control points relative to
// the axis (in multiples of the seam and the perpendicular direction) and
// their weights. Corner points sit at distance √2·r, weighted √2/2.
constexpr double kCornerWeight = 0.70710678118654752440;
struct CirclePoint {
    double along_seam, across_seam, weight;
};
constexpr std::array<CirclePoint, 9> kCircle{{{1, 0, 1},
                                              {1, 1, kCornerWeight},
                                              {0, 1, 1},
                                              {-1, 1, kCornerWeight},
                                              {-1, 0, 1},
                                              {-1, -1, kCornerWeight},
                                              {0, -1, 1},
                                              {1, -1, kCornerWeight},
                                              {1, 0, 1}}};

void require(bool condition, const std::string& message) {
    if (!condition) throw InputError(message);
}

bool finite(Vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

Vec3 unit_axis(Vec3 direction, const std::string& what) {
    const double length = norm(direction);
    require(finite(direction) && length > 0 && std::isfinite(length),
            what + ": the axis direction must be a finite non-zero vector");
    return direction / length;
}

void validate_profile(const RationalProfile& profile) {
    validate_knot_vector(profile.knots, profile.degree, static_cast<int>(profile.points.size()),
                         "revolution profile knots");
    for (std::size_t j = 0; j < profile.points.size(); ++j) {
        const WeightedPoint& p = profile.points[j];
        const std::string field = "revolution profile points[" + std::to_string(j) + "]";
        require(std::isfinite(p.point.x) && std::isfinite(p.point.z),
                field + ": coordinates must be finite numbers");
        require(p.point.x >= 0, field + ".x (distance from the axis) must not be negative, got " +
                                    std::to_string(p.point.x));
        require(std::isfinite(p.weight) && p.weight > 0,
                field + ".weight must be positive, got " + std::to_string(p.weight));
    }
}

}  // namespace

Vec3 revolution_seam_direction(Vec3 axis_direction) {
    const Vec3 d = unit_axis(axis_direction, "revolution");
    const std::array<Vec3, 3> world{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
    const std::array<double, 3> alignment{std::abs(d.x), std::abs(d.y), std::abs(d.z)};
    std::size_t least = 0;
    for (std::size_t k = 1; k < 3; ++k) {
        if (alignment[k] < alignment[least]) least = k;
    }
    const Vec3 seam = world[least] - d * dot(world[least], d);
    return seam / norm(seam);
}

NurbsSurface make_revolution(const RationalProfile& profile, Vec3 axis_origin,
                             Vec3 axis_direction) {
    validate_profile(profile);
    require(finite(axis_origin), "revolution: the axis origin must be finite");
    const Vec3 d = unit_axis(axis_direction, "revolution");
    const Vec3 seam = revolution_seam_direction(d);
    const Vec3 across = cross(d, seam);  // seam, across, d: right-handed, so u turns about d

    NurbsSurface surface;
    surface.degree_u = 2;
    surface.degree_v = profile.degree;
    surface.knots_u = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
    surface.knots_v = profile.knots;
    surface.rows = static_cast<int>(kCircle.size());
    surface.cols = static_cast<int>(profile.points.size());
    surface.control_points.reserve(kCircle.size() * profile.points.size());
    for (const CirclePoint& c : kCircle) {
        const Vec3 radial = seam * c.along_seam + across * c.across_seam;
        for (const WeightedPoint& p : profile.points) {
            const Vec3 on_axis = axis_origin + d * p.point.z;
            surface.control_points.push_back({on_axis + radial * p.point.x, p.weight * c.weight});
        }
    }
    return surface;
}

NurbsSurface make_disk(Vec3 center, Vec3 normal, double radius) {
    require(std::isfinite(radius) && radius > 0,
            "disk: radius must be positive, got " + std::to_string(radius));
    const Vec3 n = unit_axis(normal, "disk normal");
    // A profile running outwards from the axis faces down the axis, so revolve
    // about −normal to face along +normal.
    RationalProfile profile{1, {0, 0, 1, 1}, {{{0, 0, 0}, 1}, {{radius, 0, 0}, 1}}};
    return make_revolution(profile, center, -n);
}

}  // namespace lamina
