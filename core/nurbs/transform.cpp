// Affine maps of bodies and models applied to every face's control points.
#include "core/nurbs/transform.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "core/error.hpp"

namespace lamina {
namespace {

bool finite(Vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

template <typename Map>
Body mapped(Body body, Map&& map) {
    for (Face& face : body.faces) {
        for (WeightedPoint& cp : face.surface.control_points) cp.point = map(cp.point);
    }
    return body;
}

template <typename Map>
Model mapped(Model model, Map&& map) {
    for (Body& body : model.bodies) body = mapped(std::move(body), map);
    return model;
}

// Rodrigues' rotation of p about the line through `about` along unit `k`.
struct Rotation {
    Vec3 k, about;
    double cosine, sine;
    Vec3 operator()(Vec3 p) const {
        const Vec3 r = p - about;
        return about + r * cosine + cross(k, r) * sine + k * (dot(k, r) * (1 - cosine));
    }
};

Rotation make_rotation(Vec3 axis, double angle_radians, Vec3 about) {
    const double length = norm(axis);
    if (!(finite(axis) && length > 0 && std::isfinite(length))) {
        throw InputError("rotated: axis must be a finite non-zero vector");
    }
    if (!std::isfinite(angle_radians)) throw InputError("rotated: angle_radians must be finite");
    if (!finite(about)) throw InputError("rotated: about must be finite");
    return {axis / length, about, std::cos(angle_radians), std::sin(angle_radians)};
}

void check_offset(Vec3 offset) {
    if (!finite(offset)) throw InputError("translated: offset must be finite");
}

void check_scale(double factor, Vec3 about) {
    if (!(std::isfinite(factor) && factor > 0)) {
        throw InputError("scaled: factor must be a positive number, got " + std::to_string(factor));
    }
    if (!finite(about)) throw InputError("scaled: about must be finite");
}

}  // namespace

Body translated(Body body, Vec3 offset) {
    check_offset(offset);
    return mapped(std::move(body), [offset](Vec3 p) { return p + offset; });
}

Body rotated(Body body, Vec3 axis, double angle_radians, Vec3 about) {
    return mapped(std::move(body), make_rotation(axis, angle_radians, about));
}

Body scaled(Body body, double factor, Vec3 about) {
    check_scale(factor, about);
    return mapped(std::move(body),
                  [factor, about](Vec3 p) { return about + (p - about) * factor; });
}

Model translated(Model model, Vec3 offset) {
    check_offset(offset);
    return mapped(std::move(model), [offset](Vec3 p) { return p + offset; });
}

Model rotated(Model model, Vec3 axis, double angle_radians, Vec3 about) {
    return mapped(std::move(model), make_rotation(axis, angle_radians, about));
}

Model scaled(Model model, double factor, Vec3 about) {
    check_scale(factor, about);
    return mapped(std::move(model),
                  [factor, about](Vec3 p) { return about + (p - about) * factor; });
}

}  // namespace lamina
