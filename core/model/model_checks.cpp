// Bounds and warnings of a model (see model_checks.hpp).
#include "core/model/model_checks.hpp"
#include "core/geometry/ring_area.hpp"

#include <algorithm>
#include <cmath>

namespace lamina {
namespace {

// Lengths below this fraction of the body's size count as zero.
constexpr double relative_epsilon = 1e-9;

std::string face_name(const Model& model, std::size_t b, std::size_t f) {
    return "body " + std::to_string(b) + " '" + model.bodies[b].name + "' face " +
           std::to_string(f);
}

// True when all control points lie on one line (or coincide): the face is a
// curve or a point, with no area to bound a solid.
bool net_is_degenerate(const NurbsSurface& s, double epsilon) {
    if (s.control_points.empty()) return true;
    const Vec3 origin = s.control_points.front().point;
    Vec3 farthest = origin;
    for (const WeightedPoint& p : s.control_points) {
        if (distance(p.point, origin) > distance(farthest, origin)) farthest = p.point;
    }
    const double length = distance(farthest, origin);
    if (length <= epsilon) return true;
    const Vec3 direction = (farthest - origin) / length;
    for (const WeightedPoint& p : s.control_points) {
        if (norm(cross(p.point - origin, direction)) > epsilon) return false;
    }
    return true;
}

void check_trim(const Model& model, std::size_t b, std::size_t f, std::vector<ModelWarning>& out) {
    const Face& face = model.bodies[b].faces[f];
    const NurbsSurface& s = face.surface;
    const auto add = [&](const std::string& text) {
        out.push_back(
            {static_cast<int>(b), static_cast<int>(f), face_name(model, b, f) + ": " + text});
    };
    for (std::size_t k = 0; k < face.trim.size(); ++k) {
        const TrimLoop& loop = face.trim[k];
        const bool outside = std::any_of(loop.begin(), loop.end(), [&](Vec2 p) {
            return p.x < s.u_min() || p.x > s.u_max() || p.y < s.v_min() || p.y > s.v_max();
        });
        if (outside) add("trim loop " + std::to_string(k) + " leaves the face's (u, v) domain");
        const double area = signed_area(loop);
        if (k == 0 && area < 0)
            add("trim loop 0 (the outer loop) runs clockwise; it should run counter-clockwise");
        if (k > 0 && area > 0)
            add("trim loop " + std::to_string(k) +
                " (a hole) runs counter-clockwise; it should run clockwise");
    }
}

bool volumes_overlap(const Box3& a, const Box3& b) {
    return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y &&
           a.min.z < b.max.z && b.min.z < a.max.z;
}

}  // namespace

Box3 control_net_bounds(const NurbsSurface& surface) {
    Box3 box;
    for (const WeightedPoint& p : surface.control_points) box.add(p.point);
    return box;
}

Box3 body_bounds(const Body& body) {
    Box3 box;
    for (const Face& face : body.faces) box.add(control_net_bounds(face.surface));
    return box;
}

Box3 model_bounds(const Model& model) {
    Box3 box;
    for (const Body& body : model.bodies) box.add(body_bounds(body));
    return box;
}

std::vector<ModelWarning> model_warnings(const Model& model) {
    std::vector<ModelWarning> warnings;
    std::vector<Box3> bounds;
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
        const Body& body = model.bodies[b];
        bounds.push_back(body_bounds(body));
        const Vec3 size = bounds.back().size();
        const double epsilon = relative_epsilon * std::max({size.x, size.y, size.z, 1.0});
        for (std::size_t f = 0; f < body.faces.size(); ++f) {
            if (net_is_degenerate(body.faces[f].surface, epsilon)) {
                warnings.push_back({static_cast<int>(b), static_cast<int>(f),
                                    face_name(model, b, f) +
                                        ": the control net is degenerate (all points on one line): "
                                        "the face has no area"});
            }
            check_trim(model, b, f, warnings);
        }
    }
    for (std::size_t a = 0; a < bounds.size(); ++a) {
        for (std::size_t b = a + 1; b < bounds.size(); ++b) {
            if (!volumes_overlap(bounds[a], bounds[b])) continue;
            warnings.push_back({-1, -1,
                                "bodies " + std::to_string(a) + " '" + model.bodies[a].name +
                                    "' and " + std::to_string(b) + " '" + model.bodies[b].name +
                                    "' overlap (by bounds): they print as their union"});
        }
    }
    return warnings;
}

}  // namespace lamina
