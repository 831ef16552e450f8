// The round solids of builders.hpp: sphere, torus, cone, cylinder and hollow
// sphere, all as exact surfaces of revolution.
#include <cmath>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "core/nurbs/builders.hpp"

namespace lamina {
namespace {

constexpr double kCornerWeight = 0.70710678118654752440;

bool finite(Vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void require_positive(double value, const std::string& builder, const std::string& field) {
    if (!(std::isfinite(value) && value > 0)) {
        throw InputError(builder + ": " + field + " must be a positive number, got " +
                         std::to_string(value));
    }
}

void require_finite(Vec3 point, const std::string& builder, const std::string& field) {
    if (!finite(point)) throw InputError(builder + ": " + field + " must be finite");
}

// The half circle from the south pole to the north pole at positive radius.
RationalProfile half_circle(double radius) {
    return {2,
            {0, 0, 0, 0.5, 0.5, 1, 1, 1},
            {{{0, 0, -radius}, 1},
             {{radius, 0, -radius}, kCornerWeight},
             {{radius, 0, 0}, 1},
             {{radius, 0, radius}, kCornerWeight},
             {{0, 0, radius}, 1}}};
}

// The full circle of `radius` about (distance, 0), counter-clockwise in the
// (radius, height) plane starting at its outermost point: faces outwards.
RationalProfile full_circle(double distance, double radius) {
    const double r = radius;
    const double c = distance;
    return {2,
            {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1},
            {{{c + r, 0, 0}, 1},
             {{c + r, 0, r}, kCornerWeight},
             {{c, 0, r}, 1},
             {{c - r, 0, r}, kCornerWeight},
             {{c - r, 0, 0}, 1},
             {{c - r, 0, -r}, kCornerWeight},
             {{c, 0, -r}, 1},
             {{c + r, 0, -r}, kCornerWeight},
             {{c + r, 0, 0}, 1}}};
}

Face face_of(NurbsSurface surface, bool reversed = false) {
    Face face;
    face.surface = std::move(surface);
    face.reversed = reversed;
    return face;
}

NurbsSurface sphere_surface(Vec3 center, double radius) {
    return make_revolution(half_circle(radius), center, {0, 0, 1});
}

}  // namespace

Body make_sphere(Vec3 center, double radius, std::string name) {
    require_finite(center, "make_sphere", "center");
    require_positive(radius, "make_sphere", "radius");
    return {std::move(name), {face_of(sphere_surface(center, radius))}};
}

Body make_torus(Vec3 center, double major_radius, double minor_radius, std::string name) {
    require_finite(center, "make_torus", "center");
    require_positive(major_radius, "make_torus", "major_radius");
    require_positive(minor_radius, "make_torus", "minor_radius");
    if (!(minor_radius < major_radius)) {
        throw InputError("make_torus: minor_radius (" + std::to_string(minor_radius) +
                         ") must be less than major_radius (" + std::to_string(major_radius) +
                         ") for a ring torus");
    }
    return {std::move(name),
            {face_of(make_revolution(full_circle(major_radius, minor_radius), center, {0, 0, 1}))}};
}

Body make_cone(Vec3 base_center, double base_radius, double height, std::string name) {
    require_finite(base_center, "make_cone", "base_center");
    require_positive(base_radius, "make_cone", "base_radius");
    require_positive(height, "make_cone", "height");
    // From the base rim up to the apex: faces away from the axis.
    const RationalProfile lateral{1, {0, 0, 1, 1}, {{{base_radius, 0, 0}, 1}, {{0, 0, height}, 1}}};
    return {std::move(name),
            {face_of(make_revolution(lateral, base_center, {0, 0, 1})),
             face_of(make_disk(base_center, {0, 0, -1}, base_radius))}};
}

Body make_cylinder(Vec3 axis_start, Vec3 axis_end, double radius, std::string name) {
    require_finite(axis_start, "make_cylinder", "axis_start");
    require_finite(axis_end, "make_cylinder", "axis_end");
    require_positive(radius, "make_cylinder", "radius");
    const Vec3 axis = axis_end - axis_start;
    const double length = norm(axis);
    if (!(length > 0)) throw InputError("make_cylinder: axis_start and axis_end must differ");
    const RationalProfile wall{1, {0, 0, 1, 1}, {{{radius, 0, 0}, 1}, {{radius, 0, length}, 1}}};
    return {std::move(name),
            {face_of(make_revolution(wall, axis_start, axis)),
             face_of(make_disk(axis_start, -axis, radius)),
             face_of(make_disk(axis_end, axis, radius))}};
}

Body make_hollow_sphere(Vec3 center, double outer_radius, double inner_radius, std::string name) {
    require_finite(center, "make_hollow_sphere", "center");
    require_positive(outer_radius, "make_hollow_sphere", "outer_radius");
    require_positive(inner_radius, "make_hollow_sphere", "inner_radius");
    if (!(inner_radius < outer_radius)) {
        throw InputError("make_hollow_sphere: inner_radius (" + std::to_string(inner_radius) +
                         ") must be less than outer_radius (" + std::to_string(outer_radius) + ")");
    }
    return {std::move(name),
            {face_of(sphere_surface(center, outer_radius)),
             face_of(sphere_surface(center, inner_radius), true)}};
}

}  // namespace lamina
