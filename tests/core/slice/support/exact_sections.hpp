// The analytic oracle of the slicer tests: for each test solid (sphere, torus
// lying flat, cone with base, cylinder on its side, box, stepped part as two
// bodies and as one, two overlapping spheres, hollow sphere) and any height z,
// the exact cross-section — closed curves made of circular arcs and segments,
// the regions with their holes, the planar flag, the touch features the plane
// makes (type, side, position) — derived from the solids' equations, never
// from a slicer's output. Placements (a rotation about z and a translation)
// move a section exactly like the solid, for the metamorphic tests.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/slice/layer.hpp"

namespace lamina::testing {

// One piece of an exact closed curve: a circular arc swept from angle0 to
// angle1 (counter-clockwise when angle1 > angle0), or a segment a→b.
struct CurvePiece {
    bool is_arc = false;
    Vec2 center;
    double radius = 0, angle0 = 0, angle1 = 0;
    Vec2 a, b;

    static CurvePiece arc(Vec2 center, double radius, double angle0, double angle1);
    static CurvePiece segment(Vec2 a, Vec2 b);
    Vec2 at(double s) const;  // s in [0, 1], along the piece's direction
    double length() const;
    double distance(Vec2 p) const;
    // ½∮(x dy − y dx) along the piece, exactly: the piece's share of the signed area.
    double area_contribution() const;
};

// A closed curve: pieces joined end to end.
struct ExactLoop {
    std::vector<CurvePiece> pieces;

    static ExactLoop circle(Vec2 center, double radius, bool clockwise = false);
    static ExactLoop rectangle(Vec2 min, Vec2 max, bool clockwise = false);
    double length() const;
    double signed_area() const;  // > 0 counter-clockwise
    double distance(Vec2 p) const;
    // Points along the loop no farther apart than `spacing` (the first not repeated).
    std::vector<Vec2> sample(double spacing) const;
};

// A zero-area contact of the plane with the surface.
struct ExactTouch {
    TouchType type = TouchType::point;
    MaterialSide side = MaterialSide::below;
    std::vector<Vec2> points;          // point: the point; line: its two ends
    std::optional<ExactLoop> curve;    // curve: the closed contact curve
    double gap = 0;                    // distance of the feature from the plane (0: in it)
    std::string describe() const;
};

// A region or hole so thin that all of it lies within `thickness` of a
// zero-area feature: at τ ≥ thickness the slicer may report that feature
// instead (it is below the manufacturing resolution); at τ < thickness it
// must report the region or hole itself.
struct Thinness {
    ExactTouch feature;
    double thickness = 0;
};

struct ExactHole {
    ExactLoop loop;  // clockwise
    std::optional<Thinness> thin;
    std::string description;
};

struct ExactRegion {
    ExactLoop outer;  // counter-clockwise
    std::vector<ExactHole> holes;
    bool planar = false;
    std::optional<Thinness> thin;
    std::string description;
    double area() const;
};

struct ExactSection {
    double z = 0;
    std::vector<ExactRegion> regions;
    std::vector<ExactTouch> touches;            // must be reported
    std::vector<ExactTouch> tolerated_touches;  // may be reported when gap ≤ τ
    // Some regions meet at single points (two spheres at their waist
    // tangency): a slicer may report them merged into one.
    bool regions_may_merge = false;
};

enum class SolidKind {
    sphere,             // r 20, centre (0, 0, 20)
    torus,              // R 20, r 5, axis z, centre (0, 0, 5): lying flat on z = 0
    cone,               // base r 20 on z = 0, apex (0, 0, 30), with its base disk
    cylinder,           // r 10, axis along x from (−30, 0, 10) to (30, 0, 10), caps
    box,                // [−20, 20] × [−15, 15] × [0, 20]
    stepped_two_bodies, // box [−20, 20]² × [0, 10] and box [−10, 10]² × [10, 20]
    stepped_one_body,   // the same shape as one closed body
    two_spheres,        // r 15, centres (±10, 0, 15): overlapping, one solid (union)
    hollow_sphere,      // outer r 20, inner r 15 (a void), centre (0, 0, 20)
};

std::vector<SolidKind> all_solids();
std::string solid_name(SolidKind kind);

// Heights (in the solid's own frame) where the section changes its nature:
// touches, planar faces, tangencies of two contours.
std::vector<double> special_heights(SolidKind kind);
// Whether a face of the solid lies in the plane z (its own frame).
bool is_planar_height(SolidKind kind, double z);
// Heights of ordinary layers that exercise the solid (equators, tangent walls).
std::vector<double> ordinary_heights(SolidKind kind);

// A rigid motion: rotate about the z axis through the origin, then translate.
struct Placement {
    double angle_radians = 0;
    Vec3 offset;
    bool identity() const { return angle_radians == 0 && offset == Vec3{}; }
    Vec2 apply(Vec2 p) const;
    std::string describe() const;
};

// The exact section of the solid at height z (in its own frame).
ExactSection exact_section(SolidKind kind, double z);
// The exact section of the placed solid at height z of the placed frame.
ExactSection exact_section(SolidKind kind, double z, const Placement& placement);

}  // namespace lamina::testing
