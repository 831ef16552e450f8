// The tilted test solids (see tilted_solids.hpp): their meridians or corners
// in the solid's own frame, the same rotation and translation applied to the
// NURBS model (core/nurbs/transform) and, independently, to the oracle.
#include "tests/core/slice/support/tilted_solids.hpp"

#include <cmath>
#include <numbers>

#include "core/nurbs/builders.hpp"
#include "core/nurbs/transform.hpp"
#include "tests/core/slice/support/polytope_section.hpp"
#include "tests/core/slice/support/revolved_section.hpp"

namespace lamina::testing {

namespace {

constexpr double kPi = std::numbers::pi;

// Cylinder.
constexpr double kCylinderRadius = 10, kCylinderLength = 30, kCylinderTilt = kPi / 6;
// Tori.
constexpr double kMajor = 20, kMinor = 5, kTorusTilt = kPi / 3;
// Cone on its side: β turns the ruling at local x = +ρ to the bottom, horizontal.
constexpr double kConeRadius = 10, kConeHeight = 30;
// Sphere.
constexpr double kSphereRadius = 12.5, kSphereTilt = 0.6, kSphereLift = 0.0731;
// Boxes.
const Vec3 kBoxMin{-15, -10, -8}, kBoxMax{15, 10, 8};
constexpr double kVertexTiltX = 0.5, kVertexTiltY = 0.7;

double cone_tilt() { return kPi - std::atan2(kConeHeight, kConeRadius); }
double cone_slant() { return std::hypot(kConeRadius, kConeHeight); }

MeridianEdge segment(Vec2 a, Vec2 b, bool axis = false) { return {CurvePiece::segment(a, b), axis}; }

RevolvedSolid revolved(TiltedKind kind) {
    RevolvedSolid s;
    switch (kind) {
        case TiltedKind::cylinder_tilted: {
            const double r = kCylinderRadius, l = kCylinderLength;
            s.meridian = {segment({0, 0}, {r, 0}), segment({r, 0}, {r, l}), segment({r, l}, {0, l}),
                          segment({0, l}, {0, 0}, true)};
            s.tilt = kCylinderTilt;
            const double lift = r * std::sin(kCylinderTilt);
            s.offset = {3.25, -1.5, lift};
            s.z_min = 0;
            s.z_max = l * std::cos(kCylinderTilt) + 2 * lift;
            break;
        }
        case TiltedKind::torus_upright:
        case TiltedKind::torus_tilted: {
            s.meridian = {{CurvePiece::arc({kMajor, 0}, kMinor, 0, 2 * kPi), false}};
            s.tilt = kind == TiltedKind::torus_upright ? kPi / 2 : kTorusTilt;
            const double half = kMajor * std::sin(s.tilt) + kMinor;  // the lowest point: −R sin β − r
            s.offset = kind == TiltedKind::torus_upright ? Vec3{-2.5, 4, half} : Vec3{1.5, 0.75, half};
            s.z_min = 0;
            s.z_max = 2 * half;
            break;
        }
        case TiltedKind::cone_on_side: {
            const double r = kConeRadius, h = kConeHeight;
            s.meridian = {segment({0, 0}, {r, 0}), segment({r, 0}, {0, h}), segment({0, h}, {0, 0}, true)};
            s.tilt = cone_tilt();
            const double lift = r * h / cone_slant();
            s.offset = {1, 2, lift};
            s.z_min = 0;
            s.z_max = 2 * lift;
            break;
        }
        case TiltedKind::sphere_tilted: {
            const double r = kSphereRadius;
            s.meridian = {{CurvePiece::arc({0, 0}, r, -kPi / 2, kPi / 2), false}, segment({0, r}, {0, -r}, true)};
            s.tilt = kSphereTilt;
            s.offset = {4.1, -3.3, r + kSphereLift};
            s.z_min = kSphereLift;
            s.z_max = 2 * r + kSphereLift;
            break;
        }
        default: break;
    }
    return s;
}

// Rodrigues' rotation about an axis through the origin (right-hand rule),
// written here again so the oracle does not lean on the code under test.
Vec3 rotate(Vec3 p, Vec3 axis, double angle) {
    const Vec3 k = axis / norm(axis);
    return p * std::cos(angle) + cross(k, p) * std::sin(angle) + k * (dot(k, p) * (1 - std::cos(angle)));
}

Vec3 box_offset(TiltedKind kind);

Vec3 turned_box_corner(TiltedKind kind, Vec3 p) {
    if (kind == TiltedKind::box_on_edge) return rotate(p, {0, 1, 0}, kPi / 4);
    return rotate(rotate(p, {1, 0, 0}, kVertexTiltX), {0, 1, 0}, kVertexTiltY);
}

Vec3 box_offset(TiltedKind kind) {
    double lowest = 1e300;
    for (Vec3 v : box_polytope(kBoxMin, kBoxMax).vertices) lowest = std::min(lowest, turned_box_corner(kind, v).z);
    return kind == TiltedKind::box_on_edge ? Vec3{-0.75, 1.25, -lowest} : Vec3{2.5, -1.75, -lowest};
}

ConvexPolytope placed_box(TiltedKind kind) {
    ConvexPolytope p = box_polytope(kBoxMin, kBoxMax);
    const Vec3 offset = box_offset(kind);
    for (Vec3& v : p.vertices) v = turned_box_corner(kind, v) + offset;
    return p;
}

bool is_box(TiltedKind kind) { return kind == TiltedKind::box_on_edge || kind == TiltedKind::box_on_vertex; }

}  // namespace

std::vector<TiltedKind> all_tilted_solids() {
    return {TiltedKind::cylinder_tilted, TiltedKind::torus_upright, TiltedKind::torus_tilted, TiltedKind::cone_on_side,
            TiltedKind::sphere_tilted,   TiltedKind::box_on_edge,   TiltedKind::box_on_vertex};
}

std::string tilted_name(TiltedKind kind) {
    switch (kind) {
        case TiltedKind::cylinder_tilted: return "cylinder_tilted";
        case TiltedKind::torus_upright: return "torus_upright";
        case TiltedKind::torus_tilted: return "torus_tilted";
        case TiltedKind::cone_on_side: return "cone_on_side";
        case TiltedKind::sphere_tilted: return "sphere_tilted";
        case TiltedKind::box_on_edge: return "box_on_edge";
        case TiltedKind::box_on_vertex: return "box_on_vertex";
    }
    return "unknown";
}

Model tilted_model(TiltedKind kind) {
    Model m;
    if (is_box(kind)) {
        m.bodies = {make_box(kBoxMin, kBoxMax)};
        if (kind == TiltedKind::box_on_edge) {
            m = rotated(std::move(m), {0, 1, 0}, kPi / 4);
        } else {
            m = rotated(std::move(m), {1, 0, 0}, kVertexTiltX);
            m = rotated(std::move(m), {0, 1, 0}, kVertexTiltY);
        }
        return translated(std::move(m), box_offset(kind));
    }
    switch (kind) {
        case TiltedKind::cylinder_tilted:
            m.bodies = {make_cylinder({0, 0, 0}, {0, 0, kCylinderLength}, kCylinderRadius)};
            break;
        case TiltedKind::torus_upright:
        case TiltedKind::torus_tilted: m.bodies = {make_torus({0, 0, 0}, kMajor, kMinor)}; break;
        case TiltedKind::cone_on_side: m.bodies = {make_cone({0, 0, 0}, kConeRadius, kConeHeight)}; break;
        case TiltedKind::sphere_tilted: m.bodies = {make_sphere({0, 0, 0}, kSphereRadius)}; break;
        default: break;
    }
    const RevolvedSolid s = revolved(kind);
    return translated(rotated(std::move(m), {0, 1, 0}, s.tilt), s.offset);
}

ExactSection tilted_section(TiltedKind kind, double z) {
    if (is_box(kind)) return polytope_section(placed_box(kind), z);
    return revolved_section(revolved(kind), z);
}

std::vector<SpecialHeight> tilted_special_heights(TiltedKind kind) {
    if (is_box(kind)) {
        std::vector<double> heights;
        for (Vec3 v : placed_box(kind).vertices) heights.push_back(v.z);
        std::sort(heights.begin(), heights.end());
        std::vector<SpecialHeight> out;
        for (double z : heights)
            if (out.empty() || z - out.back().z > 1e-9) out.push_back({z, "a corner in the plane", false});
        out.front().what = kind == TiltedKind::box_on_edge ? "lowest edge: line touch" : "lowest corner: point touch";
        out.back().what = kind == TiltedKind::box_on_edge ? "highest edge: line touch" : "highest corner: point touch";
        out.front().nearby = out.back().nearby = true;
        return out;
    }
    const RevolvedSolid s = revolved(kind);
    switch (kind) {
        case TiltedKind::cylinder_tilted: {
            const double lift = kCylinderRadius * std::sin(kCylinderTilt);
            const double top_rim = kCylinderLength * std::cos(kCylinderTilt);  // its lowest point: L cos β − lift + lift
            return {{0, "lowest rim point: point touch"},
                    {2 * lift, "bottom rim's highest point: the base chord vanishes"},
                    {top_rim, "top rim's lowest point: the top chord appears"},
                    {s.z_max, "highest rim point: point touch"}};
        }
        case TiltedKind::torus_upright:
        case TiltedKind::torus_tilted: {
            const double centre = s.offset.z, saddle = kMajor * std::sin(s.tilt) - kMinor;
            return {{0, "lowest point: point touch"},
                    {centre - saddle, "inner saddle below the hole: pinch"},
                    {centre + saddle, "inner saddle above the hole: pinch"},
                    {s.z_max, "highest point: point touch"}};
        }
        case TiltedKind::cone_on_side:
            return {{0, "lowest ruling: line touch"}, {s.z_max, "highest base rim point: point touch"}};
        case TiltedKind::sphere_tilted: {
            const double pole = kSphereRadius * std::cos(kSphereTilt);
            return {{s.z_min, "lowest point: point touch"},
                    {s.offset.z - pole, "south pole of the parametrisation in the plane", false},
                    {s.offset.z + pole, "north pole of the parametrisation in the plane", false},
                    {s.z_max, "highest point: point touch"}};
        }
        default: return {};
    }
}

std::vector<double> tilted_ordinary_heights(TiltedKind kind) {
    switch (kind) {
        case TiltedKind::cylinder_tilted: return {5.5, 17.3, 31.1};
        case TiltedKind::torus_upright: return {25.3, 4.1, 31.7, 47.3};
        case TiltedKind::torus_tilted: return {22.3, 5.1, 38.9};
        case TiltedKind::cone_on_side: return {4.7, 12.1, 0.31};
        case TiltedKind::sphere_tilted: return {12.5731, 3.3333, 21.98765};
        case TiltedKind::box_on_edge: return {5.3, 16.2};
        case TiltedKind::box_on_vertex: return {3.9, 15.5};
    }
    return {};
}

}  // namespace lamina::testing
