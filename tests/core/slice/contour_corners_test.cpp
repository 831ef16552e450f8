// Corner points of contours: where two faces meet (a polygon's vertices,
// however unevenly the points next to them are spaced), and nowhere on a
// smooth curve, however coarse its points (a circle of radius τ with points
// 0.5τ or 2τ apart, unevenly spaced ones, a line meeting an arc tangentially).
#include "core/slice/contour_corners.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace lamina {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTau = 0.02;

// The closed polygon's sides sampled from each vertex: points `step` apart,
// except the first `near` after each vertex and the last `far` before the
// next one (as the sampler leaves them at a box's corners); returns the
// indices of the vertices in `vertices_at`.
std::vector<Vec2> polygon_points(const std::vector<Vec2>& vertices, double step, double near, double far,
                                 std::vector<std::size_t>& vertices_at) {
    std::vector<Vec2> points;
    vertices_at.clear();
    for (std::size_t v = 0; v < vertices.size(); ++v) {
        const Vec2 a = vertices[v], b = vertices[(v + 1) % vertices.size()];
        const double length = distance(a, b);
        const Vec2 along = (b - a) / length;
        vertices_at.push_back(points.size());
        points.push_back(a);
        for (double s = near; s < length - far + 1e-12; s += step) points.push_back(a + along * s);
    }
    return points;
}

std::vector<Vec2> rotated(std::vector<Vec2> points, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    for (Vec2& p : points) p = {c * p.x - s * p.y, s * p.x + c * p.y};
    return points;
}

std::vector<Vec2> circle(double r, const std::vector<double>& angles) {
    std::vector<Vec2> points;
    for (double a : angles) points.push_back({r * std::cos(a), r * std::sin(a)});
    return points;
}

std::vector<double> even_angles(int n) {
    std::vector<double> angles;
    for (int k = 0; k < n; ++k) angles.push_back(2 * kPi * k / n);
    return angles;
}

TEST(ContourCorners, ARectangleWithUnevenPointsNextToItsCornersHasExactlyItsFourCorners) {
    // The box at z = 5, τ = 0.02: neighbours 0.0094 and 0.028 mm from a corner, 0.0375 apart elsewhere.
    std::vector<std::size_t> expected;
    const std::vector<Vec2> box = {{-15, -11.25}, {15, -11.25}, {15, 11.25}, {-15, 11.25}};
    for (double angle : {0.0, 0.6, 2.2}) {
        const std::vector<Vec2> points = rotated(polygon_points(box, 0.0375, 0.0094, 0.028, expected), angle);
        EXPECT_EQ(contour_corners(points, true, kTau), expected) << "rotated by " << angle;
    }
}

TEST(ContourCorners, AnLShapeATriangleAndAShallowCornerAreFound) {
    std::vector<std::size_t> expected;
    const std::vector<Vec2> l_shape = {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}};  // one reflex corner
    EXPECT_EQ(contour_corners(polygon_points(l_shape, 0.02, 0.003, 0.017, expected), true, kTau), expected);
    const std::vector<Vec2> triangle = {{0, 0}, {3, 0.5}, {0.7, 2}};
    EXPECT_EQ(contour_corners(polygon_points(triangle, 0.03, 0.03, 0.001, expected), true, kTau), expected);
    // Two faces meeting at 168°: a turn of 12° at one point.
    const double turn = 12 * kPi / 180;
    const std::vector<Vec2> shallow = {{0, 0}, {5, 0}, {5 + 5 * std::cos(turn), 5 * std::sin(turn)}, {5, 4}};
    EXPECT_EQ(contour_corners(polygon_points(shallow, 0.04, 0.04, 0.01, expected), true, kTau), expected);
}

TEST(ContourCorners, CirclesAreNotCorneredHoweverCoarseTheirPoints) {
    const double tau = 0.02;
    // Radius τ with points 0.5τ apart (turns of 29° each), and 2τ apart (turns of 115°).
    EXPECT_TRUE(contour_corners(circle(tau, even_angles(13)), true, tau).empty());
    EXPECT_TRUE(contour_corners(circle(tau, even_angles(3)), true, tau).empty());
    EXPECT_TRUE(contour_corners(circle(tau, even_angles(4)), true, tau).empty());
    // Unevenly spaced: arcs of 0.1τ to 1.9τ, in a fixed pseudo-random order.
    for (double r : {tau, 3 * tau, 40.0}) {
        std::vector<double> angles;
        double a = 0;
        for (unsigned k = 1; a < 2 * kPi; ++k) {
            angles.push_back(a);
            a += tau * (0.1 + 1.8 * ((k * 2654435761u) % 1000) / 1000.0) / r;
        }
        if (2 * kPi - angles.back() < 0.1 * tau / r) angles.pop_back();  // the closing arc 0.1τ to 1.9τ too
        EXPECT_TRUE(contour_corners(circle(r, angles), true, tau).empty()) << "radius " << r;
    }
}

TEST(ContourCorners, ALineMeetingAnArcTangentiallyIsNoCorner) {
    // A stadium: two half circles of radius τ joined by straight sides, points 0.5τ apart.
    const double tau = 0.02, r = tau, step = 0.5 * tau, side = 1;
    std::vector<Vec2> points;
    for (double x = 0; x < side; x += step) points.push_back({x, -r});
    for (double a = -kPi / 2; a < kPi / 2; a += step / r) points.push_back({side + r * std::cos(a), r * std::sin(a)});
    for (double x = side; x > 0; x -= step) points.push_back({x, r});
    for (double a = kPi / 2; a < 3 * kPi / 2; a += step / r) points.push_back({r * std::cos(a), r * std::sin(a)});
    EXPECT_TRUE(contour_corners(points, true, kTau).empty());
}

TEST(ContourCorners, AHalfDiscHasTheTwoEndsOfItsDiameter) {
    const double r = 5, step = 0.03;
    std::vector<Vec2> points;
    for (double x = -r; x < r; x += step) points.push_back({x, 0});
    const std::size_t right = points.size();
    for (double a = 0; a < kPi - 1e-9; a += step / r) points.push_back({r * std::cos(a), r * std::sin(a)});
    EXPECT_EQ(contour_corners(points, true, kTau), (std::vector<std::size_t>{0, right}));
}

TEST(ContourCorners, OfPointsWithinAQuarterTauOfACornerTheOneWhereTheSidesMeetIsTheCorner) {
    // As an imported face's trim point leaves them: along y = 2 to the corner
    // (0, 2), a point 1e-4 before it, one 0.0011 beyond it (x = −0.0011) and
    // one 6e-8 beyond, then the corner itself and down x = 0; also a refined
    // crossing 3e-10 from the next corner.
    std::vector<std::size_t> expected;
    const std::vector<Vec2> square = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    std::vector<Vec2> points = polygon_points(square, 0.03, 0.01, 0.02, expected);
    const std::vector<Vec2> beside = {{1e-4, 2}, {-0.0011, 2}, {-6e-8, 2}};
    points.insert(points.begin() + static_cast<std::ptrdiff_t>(expected[3]), beside.begin(), beside.end());
    expected[3] += beside.size();
    points.insert(points.begin() + static_cast<std::ptrdiff_t>(expected[2]) + 1, points[expected[2]] + Vec2{0, 3e-10});
    expected[3] += 1;
    EXPECT_EQ(contour_corners(points, true, kTau), expected);
}

TEST(ContourCorners, AnOpenContourHasItsInnerCornersNotItsEnds) {
    std::vector<Vec2> points;
    for (double x = 0; x < 1; x += 0.02) points.push_back({x, 0});
    const std::size_t corner = points.size();
    for (double y = 0; y <= 1 + 1e-12; y += 0.02) points.push_back({1, y});
    EXPECT_EQ(contour_corners(points, false, kTau), std::vector<std::size_t>{corner});
}

}  // namespace
}  // namespace lamina
