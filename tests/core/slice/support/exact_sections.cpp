// The exact sections of the test solids (see exact_sections.hpp). Every value
// here comes from the solid's equation: a ball |p − c| ≤ r cut at z gives a
// disc of radius √(r² − (z − c_z)²); a torus (ρ − R)² + (z − c_z)² ≤ r² an
// annulus R ± √(r² − (z − c_z)²); a cone a disc shrinking linearly to its apex;
// a cylinder lying along x a rectangle of half-width √(r² − (z − c_z)²).
#include "tests/core/slice/support/exact_sections.hpp"
#include "tests/core/slice/support/case_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace lamina::testing {

namespace {

constexpr double kPi = std::numbers::pi;
// Heights closer than this to a special height are that height (the tests
// slice exactly there or at least 1e-3 mm away).
constexpr double kSame = 1e-9;

// √(r² − d²) without cancellation near |d| = r; 0 when |d| ≥ r.
double half_chord(double r, double d) {
    const double a = r - std::abs(d);
    return a <= 0 ? 0 : std::sqrt(a * (r + std::abs(d)));
}

ExactTouch point_touch(Vec2 p, MaterialSide side, double gap) {
    ExactTouch t;
    t.type = TouchType::point;
    t.side = side;
    t.points = {p};
    t.gap = gap;
    return t;
}

ExactTouch line_touch(Vec2 a, Vec2 b, MaterialSide side, double gap) {
    ExactTouch t;
    t.type = TouchType::line;
    t.side = side;
    t.points = {a, b};
    t.gap = gap;
    return t;
}

ExactTouch curve_touch(ExactLoop curve, MaterialSide side, double gap) {
    ExactTouch t;
    t.type = TouchType::curve;
    t.side = side;
    t.curve = std::move(curve);
    t.gap = gap;
    return t;
}

// The side the material is on when the plane is at signed distance d from a
// feature at the bottom (d < 0: the plane is below the solid → above).
MaterialSide side_of_bottom_or_top(double d) { return d < 0 ? MaterialSide::above : MaterialSide::below; }

ExactRegion disc_region(Vec2 c, double radius, bool planar) {
    ExactRegion r;
    r.outer = ExactLoop::circle(c, radius);
    r.planar = planar;
    r.description = std::string(planar ? "planar " : "") + "disc r=" + number_text(radius) + " centre " + point_text(c);
    return r;
}

ExactRegion rectangle_region(Vec2 min, Vec2 max, bool planar) {
    ExactRegion r;
    r.outer = ExactLoop::rectangle(min, max);
    r.planar = planar;
    r.description = std::string(planar ? "planar " : "") + "rectangle [" + number_text(min.x) + ", " + number_text(max.x) +
                    "] x [" + number_text(min.y) + ", " + number_text(max.y) + "]";
    return r;
}

// A ball of centre c and radius r cut at z: a disc, a pole touch, or nothing
// (with the pole tolerated when it is within τ of the plane).
void add_ball(ExactSection& s, Vec3 c, double r, double z) {
    const double d = z - c.z;
    const double a = std::abs(d);
    const MaterialSide side = side_of_bottom_or_top(d);
    if (a > r + kSame) {
        s.tolerated_touches.push_back(point_touch(c.xy(), side, a - r));
    } else if (a >= r - kSame) {
        s.touches.push_back(point_touch(c.xy(), side, 0));
    } else {
        const double rho = half_chord(r, d);
        ExactRegion region = disc_region(c.xy(), rho, false);
        region.thin = Thinness{point_touch(c.xy(), side, 0), rho};
        s.regions.push_back(std::move(region));
    }
}

ExactSection sphere_section(double z) {
    ExactSection s;
    add_ball(s, {0, 0, 20}, 20, z);
    return s;
}

ExactSection torus_section(double z) {
    const Vec3 c{0, 0, 5};
    const double major = 20, minor = 5;
    ExactSection s;
    const double d = z - c.z;
    const double a = std::abs(d);
    const MaterialSide side = side_of_bottom_or_top(d);
    if (a > minor + kSame) {
        s.tolerated_touches.push_back(curve_touch(ExactLoop::circle(c.xy(), major), side, a - minor));
    } else if (a >= minor - kSame) {
        s.touches.push_back(curve_touch(ExactLoop::circle(c.xy(), major), side, 0));
    } else {
        const double w = half_chord(minor, d);
        ExactRegion region;
        region.outer = ExactLoop::circle(c.xy(), major + w);
        region.holes.push_back({ExactLoop::circle(c.xy(), major - w, true), std::nullopt,
                                "circle r=" + number_text(major - w)});
        region.thin = Thinness{curve_touch(ExactLoop::circle(c.xy(), major), side, 0), w};
        region.description = "annulus r=" + number_text(major - w) + " .. " + number_text(major + w);
        s.regions.push_back(std::move(region));
    }
    return s;
}

ExactSection cone_section(double z) {
    const double radius = 20, height = 30;
    ExactSection s;
    if (z < -kSame) return s;  // the base disk is above the plane: no zero-area touch
    if (z <= kSame) {
        s.regions.push_back(disc_region({0, 0}, radius, true));
    } else if (z < height - kSame) {
        const double rho = radius * (height - z) / height;
        ExactRegion region = disc_region({0, 0}, rho, false);
        region.thin = Thinness{point_touch({0, 0}, MaterialSide::below, 0), rho};
        s.regions.push_back(std::move(region));
    } else if (z <= height + kSame) {
        s.touches.push_back(point_touch({0, 0}, MaterialSide::below, 0));
    } else {
        s.tolerated_touches.push_back(point_touch({0, 0}, MaterialSide::below, z - height));
    }
    return s;
}

ExactSection cylinder_section(double z) {
    const double x0 = -30, x1 = 30, axis_z = 10, radius = 10;
    ExactSection s;
    const double d = z - axis_z;
    const double a = std::abs(d);
    const MaterialSide side = side_of_bottom_or_top(d);
    if (a > radius + kSame) {
        s.tolerated_touches.push_back(line_touch({x0, 0}, {x1, 0}, side, a - radius));
    } else if (a >= radius - kSame) {
        s.touches.push_back(line_touch({x0, 0}, {x1, 0}, side, 0));
    } else {
        const double w = half_chord(radius, d);
        ExactRegion region = rectangle_region({x0, -w}, {x1, w}, false);
        region.thin = Thinness{line_touch({x0, 0}, {x1, 0}, side, 0), w};
        s.regions.push_back(std::move(region));
    }
    return s;
}

// A prism [min, max] cut at z: nothing outside, a planar rectangle on its
// bottom and top faces, a rectangle between.
void add_prism(ExactSection& s, Vec3 min, Vec3 max, double z) {
    if (z < min.z - kSame || z > max.z + kSame) return;
    const bool planar = std::abs(z - min.z) <= kSame || std::abs(z - max.z) <= kSame;
    s.regions.push_back(rectangle_region(min.xy(), max.xy(), planar));
}

ExactSection box_section(double z) {
    ExactSection s;
    add_prism(s, {-20, -15, 0}, {20, 15, 20}, z);
    return s;
}

// The stepped part, whether two bodies or one: at the step height z = 10 the
// closure of the section is the whole base top (step face + the upper
// block's footprint), and a face lies in the plane.
ExactSection stepped_section(double z) {
    ExactSection s;
    if (z < 10 - kSame) add_prism(s, {-20, -20, 0}, {20, 20, 10}, z);
    else if (z <= 10 + kSame) s.regions.push_back(rectangle_region({-20, -20}, {20, 20}, true));
    else add_prism(s, {-10, -10, 10}, {10, 10, 20}, z);
    return s;
}

// Two discs of equal radius rho centred (±10, 0) that overlap: one region
// bounded by the right circle's outer arc and the left circle's outer arc.
ExactRegion lens_union(double rho) {
    const double h = std::sqrt((rho - 10) * (rho + 10));
    const double alpha = std::atan2(h, 10.0);
    ExactRegion region;
    region.outer.pieces = {CurvePiece::arc({10, 0}, rho, -(kPi - alpha), kPi - alpha),
                           CurvePiece::arc({-10, 0}, rho, alpha, 2 * kPi - alpha)};
    region.description = "union of discs r=" + number_text(rho) + " centres (+-10, 0), neck half-width " + number_text(h);
    return region;
}

ExactSection two_spheres_section(double z) {
    ExactSection s;
    add_ball(s, {-10, 0, 15}, 15, z);
    add_ball(s, {10, 0, 15}, 15, z);
    if (s.regions.size() == 2) {
        const double rho = half_chord(15, z - 15);
        if (rho > 10 + kSame) {
            s.regions = {lens_union(rho)};
        } else if (rho >= 10 - kSame) {
            s.regions_may_merge = true;  // the circles are tangent at (0, 0)
        }
    }
    return s;
}

ExactSection hollow_sphere_section(double z) {
    const Vec3 c{0, 0, 20};
    const double inner = 15;
    ExactSection s;
    add_ball(s, c, 20, z);
    if (s.regions.empty()) return s;
    const double d = z - c.z;
    const double a = std::abs(d);
    // The void's bottom pole has the material below it, its top pole above.
    const MaterialSide side = d < 0 ? MaterialSide::below : MaterialSide::above;
    if (a > inner + kSame) {
        s.tolerated_touches.push_back(point_touch(c.xy(), side, a - inner));
    } else if (a >= inner - kSame) {
        s.touches.push_back(point_touch(c.xy(), side, 0));
    } else {
        const double rho = half_chord(inner, d);
        s.regions[0].holes.push_back({ExactLoop::circle(c.xy(), rho, true),
                                      Thinness{point_touch(c.xy(), side, 0), rho}, "circle r=" + number_text(rho)});
        s.regions[0].thin.reset();  // a disc with a hole is not within τ of a point
        s.regions[0].description += " with a hole r=" + number_text(rho);
    }
    return s;
}

CurvePiece placed(const CurvePiece& piece, const Placement& placement) {
    CurvePiece out = piece;
    if (piece.is_arc) {
        out.center = placement.apply(piece.center);
        out.angle0 += placement.angle_radians;
        out.angle1 += placement.angle_radians;
    } else {
        out.a = placement.apply(piece.a);
        out.b = placement.apply(piece.b);
    }
    return out;
}

ExactLoop placed(const ExactLoop& loop, const Placement& placement) {
    ExactLoop out;
    for (const CurvePiece& p : loop.pieces) out.pieces.push_back(placed(p, placement));
    return out;
}

ExactTouch placed(const ExactTouch& touch, const Placement& placement) {
    ExactTouch out = touch;
    for (Vec2& p : out.points) p = placement.apply(p);
    if (out.curve) out.curve = placed(*out.curve, placement);
    return out;
}

std::optional<Thinness> placed(const std::optional<Thinness>& thin, const Placement& placement) {
    if (!thin) return std::nullopt;
    return Thinness{placed(thin->feature, placement), thin->thickness};
}

}  // namespace

CurvePiece CurvePiece::arc(Vec2 c, double r, double a0, double a1) {
    CurvePiece p;
    p.is_arc = true;
    p.center = c;
    p.radius = r;
    p.angle0 = a0;
    p.angle1 = a1;
    return p;
}

CurvePiece CurvePiece::segment(Vec2 from, Vec2 to) {
    CurvePiece p;
    p.a = from;
    p.b = to;
    return p;
}

Vec2 CurvePiece::at(double s) const {
    if (!is_arc) return a + (b - a) * s;
    const double angle = angle0 + (angle1 - angle0) * s;
    return center + Vec2{std::cos(angle), std::sin(angle)} * radius;
}

double CurvePiece::length() const {
    return is_arc ? radius * std::abs(angle1 - angle0) : lamina::distance(a, b);
}

double CurvePiece::distance(Vec2 p) const {
    if (!is_arc) {
        const Vec2 ab = b - a;
        const double len2 = dot(ab, ab);
        const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
        return lamina::distance(p, a + ab * t);
    }
    const double lo = std::min(angle0, angle1), hi = std::max(angle0, angle1);
    const Vec2 r = p - center;
    const double from_center = std::sqrt(dot(r, r));
    if (hi - lo >= 2 * kPi - 1e-12 || from_center == 0) return std::abs(from_center - radius);
    double angle = std::atan2(r.y, r.x);
    angle = lo + std::fmod(std::fmod(angle - lo, 2 * kPi) + 2 * kPi, 2 * kPi);
    if (angle <= hi) return std::abs(from_center - radius);
    return std::min(lamina::distance(p, at(0)), lamina::distance(p, at(1)));
}

double CurvePiece::area_contribution() const {
    if (!is_arc) return 0.5 * cross(a, b);
    const double sweep = angle1 - angle0;
    return 0.5 * (radius * radius * sweep + center.x * radius * (std::sin(angle1) - std::sin(angle0)) -
                  center.y * radius * (std::cos(angle1) - std::cos(angle0)));
}

ExactLoop ExactLoop::circle(Vec2 c, double r, bool clockwise) {
    return {{clockwise ? CurvePiece::arc(c, r, 2 * kPi, 0) : CurvePiece::arc(c, r, 0, 2 * kPi)}};
}

ExactLoop ExactLoop::rectangle(Vec2 min, Vec2 max, bool clockwise) {
    std::vector<Vec2> corners{min, {max.x, min.y}, max, {min.x, max.y}};
    if (clockwise) std::reverse(corners.begin(), corners.end());
    ExactLoop loop;
    for (std::size_t i = 0; i < 4; ++i) loop.pieces.push_back(CurvePiece::segment(corners[i], corners[(i + 1) % 4]));
    return loop;
}

double ExactLoop::length() const {
    double sum = 0;
    for (const CurvePiece& p : pieces) sum += p.length();
    return sum;
}

double ExactLoop::signed_area() const {
    double sum = 0;
    for (const CurvePiece& p : pieces) sum += p.area_contribution();
    return sum;
}

double ExactLoop::distance(Vec2 p) const {
    double best = std::numeric_limits<double>::infinity();
    for (const CurvePiece& piece : pieces) best = std::min(best, piece.distance(p));
    return best;
}

std::vector<Vec2> ExactLoop::sample(double spacing) const {
    if (!(spacing > 0)) throw std::invalid_argument("ExactLoop::sample: spacing must be > 0");
    std::vector<Vec2> out;
    for (const CurvePiece& piece : pieces) {
        const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(piece.length() / spacing)));
        for (std::size_t k = 0; k < n; ++k) out.push_back(piece.at(static_cast<double>(k) / static_cast<double>(n)));
    }
    return out;
}

double ExactRegion::area() const {
    double sum = outer.signed_area();
    for (const ExactHole& h : holes) sum += h.loop.signed_area();  // clockwise: negative
    return sum;
}

std::string ExactTouch::describe() const {
    std::string out = std::string(type == TouchType::point ? "point" : type == TouchType::line ? "line" : "curve") +
                      " touch (material " + (side == MaterialSide::above ? "above" : "below") + ")";
    if (type == TouchType::point && !points.empty()) out += " at " + point_text(points[0]);
    if (type == TouchType::line && points.size() == 2) out += " from " + point_text(points[0]) + " to " + point_text(points[1]);
    if (type == TouchType::curve && curve && !curve->pieces.empty()) {
        const CurvePiece& p = curve->pieces[0];
        out += p.is_arc ? " along the circle r=" + number_text(p.radius) + " centre " + point_text(p.center)
                        : " along a closed curve of length " + number_text(curve->length());
    }
    if (gap > 0) out += ", " + number_text(gap) + " mm from the plane";
    return out;
}

Vec2 Placement::apply(Vec2 p) const {
    const double c = std::cos(angle_radians), s = std::sin(angle_radians);
    return Vec2{c * p.x - s * p.y + offset.x, s * p.x + c * p.y + offset.y};
}

std::string Placement::describe() const {
    if (identity()) return "in place";
    return "rotated " + number_text(angle_radians) + " rad about z, moved by (" + number_text(offset.x) + ", " + number_text(offset.y) +
           ", " + number_text(offset.z) + ")";
}

std::vector<SolidKind> all_solids() {
    return {SolidKind::sphere,           SolidKind::torus,           SolidKind::cone,
            SolidKind::cylinder,         SolidKind::box,             SolidKind::stepped_two_bodies,
            SolidKind::stepped_one_body, SolidKind::two_spheres,     SolidKind::hollow_sphere};
}

std::string solid_name(SolidKind kind) {
    switch (kind) {
        case SolidKind::sphere: return "sphere";
        case SolidKind::torus: return "torus";
        case SolidKind::cone: return "cone";
        case SolidKind::cylinder: return "cylinder";
        case SolidKind::box: return "box";
        case SolidKind::stepped_two_bodies: return "stepped_two_bodies";
        case SolidKind::stepped_one_body: return "stepped_one_body";
        case SolidKind::two_spheres: return "two_spheres";
        case SolidKind::hollow_sphere: return "hollow_sphere";
    }
    return "unknown";
}

std::vector<double> special_heights(SolidKind kind) {
    switch (kind) {
        case SolidKind::sphere: return {0, 40};
        case SolidKind::torus: return {0, 10};
        case SolidKind::cone: return {0, 30};
        case SolidKind::cylinder: return {0, 20};
        case SolidKind::box: return {0, 20};
        case SolidKind::stepped_two_bodies:
        case SolidKind::stepped_one_body: return {0, 10, 20};
        case SolidKind::two_spheres: return {0, 15 - std::sqrt(125.0), 15 + std::sqrt(125.0), 30};
        case SolidKind::hollow_sphere: return {0, 5, 35, 40};
    }
    return {};
}

bool is_planar_height(SolidKind kind, double z) {
    auto at = [z](double h) { return std::abs(z - h) <= kSame; };
    switch (kind) {
        case SolidKind::cone: return at(0);
        case SolidKind::box: return at(0) || at(20);
        case SolidKind::stepped_two_bodies:
        case SolidKind::stepped_one_body: return at(0) || at(10) || at(20);
        default: return false;
    }
}

std::vector<double> ordinary_heights(SolidKind kind) {
    switch (kind) {
        case SolidKind::sphere: return {20, 33.1};
        case SolidKind::torus: return {5, 1.7};
        case SolidKind::cone: return {12.9};
        case SolidKind::cylinder: return {10, 4.3};
        case SolidKind::box: return {9.1};
        case SolidKind::stepped_two_bodies:
        case SolidKind::stepped_one_body: return {5.5, 14.5};
        case SolidKind::two_spheres: return {15, 2.0};
        case SolidKind::hollow_sphere: return {20, 12.3};
    }
    return {};
}

ExactSection exact_section(SolidKind kind, double z) {
    ExactSection s;
    switch (kind) {
        case SolidKind::sphere: s = sphere_section(z); break;
        case SolidKind::torus: s = torus_section(z); break;
        case SolidKind::cone: s = cone_section(z); break;
        case SolidKind::cylinder: s = cylinder_section(z); break;
        case SolidKind::box: s = box_section(z); break;
        case SolidKind::stepped_two_bodies:
        case SolidKind::stepped_one_body: s = stepped_section(z); break;
        case SolidKind::two_spheres: s = two_spheres_section(z); break;
        case SolidKind::hollow_sphere: s = hollow_sphere_section(z); break;
    }
    s.z = z;
    return s;
}

ExactSection exact_section(SolidKind kind, double z, const Placement& placement) {
    ExactSection local = exact_section(kind, z - placement.offset.z);
    ExactSection out;
    out.z = z;
    out.regions_may_merge = local.regions_may_merge;
    for (const ExactRegion& r : local.regions) {
        ExactRegion moved = r;
        moved.outer = placed(r.outer, placement);
        moved.thin = placed(r.thin, placement);
        for (ExactHole& h : moved.holes) {
            h.loop = placed(h.loop, placement);
            h.thin = placed(h.thin, placement);
        }
        out.regions.push_back(std::move(moved));
    }
    for (const ExactTouch& t : local.touches) out.touches.push_back(placed(t, placement));
    for (const ExactTouch& t : local.tolerated_touches) out.tolerated_touches.push_back(placed(t, placement));
    return out;
}

}  // namespace lamina::testing
