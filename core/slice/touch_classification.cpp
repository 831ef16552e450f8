// Contact classification and the point-touch rule.
#include "core/slice/touch_classification.hpp"

#include <algorithm>
#include <cmath>

namespace lamina {

ContactKind classify_contact(bool weak_above_nearby, bool weak_below_nearby) {
    if (weak_above_nearby && weak_below_nearby) return ContactKind::crossing;
    if (weak_above_nearby) return ContactKind::touch_above;
    if (weak_below_nearby) return ContactKind::touch_below;
    return ContactKind::perpendicular;
}

const char* to_string(ContactKind kind) {
    switch (kind) {
        case ContactKind::crossing: return "crossing";
        case ContactKind::touch_above: return "touch_above";
        case ContactKind::touch_below: return "touch_below";
        case ContactKind::perpendicular: return "perpendicular";
    }
    return "unknown";
}

Vec2 point_touch_position(const std::vector<Vec2>& boundary_points) {
    if (boundary_points.size() == 1) return boundary_points.front();
    return (boundary_points[0] + boundary_points[1]) / 2;
}

bool is_straight(const std::vector<Vec2>& polyline, double tolerance) {
    if (polyline.size() < 3) return true;
    Vec2 a = polyline.front(), b = polyline.back();
    Vec2 ab = b - a;
    double length = norm(ab);
    for (const Vec2& p : polyline) {
        double d = length > 0 ? std::abs(cross(ab, p - a)) / length : distance(p, a);
        if (d > tolerance) return false;
    }
    return true;
}

}  // namespace lamina
