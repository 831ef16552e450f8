// B-spline fits of contours: within τ/2 of every input point, discretised at
// chord error ≤ τ/4, periodic when closed.
#include "core/slice/contour_fit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace lamina {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Vec2> circle(double r, int n) {
    std::vector<Vec2> points;
    for (int k = 0; k < n; ++k) {
        double a = 2 * kPi * k / n;
        points.push_back({r * std::cos(a), r * std::sin(a)});
    }
    return points;
}

double max_radial_error(const std::vector<Vec2>& points, double r) {
    double worst = 0;
    for (const Vec2& p : points) worst = std::max(worst, std::abs(norm(p) - r));
    return worst;
}

TEST(ContourFit, ClosedCircleFitStaysWithinHalfTheTolerance) {
    const double tau = 0.02;
    std::vector<Vec2> points = circle(17.32, 12000);
    FittedContour fit = fit_contour(points, true, tau);
    EXPECT_TRUE(fit.curve.closed);
    EXPECT_EQ(fit.curve.degree, 3);
    EXPECT_LE(fit.max_deviation, tau / 2);
    // The curve itself, densely evaluated, stays on the circle.
    int segments = curve_segments(fit.curve);
    for (int k = 0; k < segments * 4; ++k)
        EXPECT_NEAR(norm(evaluate_curve(fit.curve, k / 4.0)), 17.32, tau / 2);
    // The ring: fewer points than the input, each on the circle, chords within τ/4.
    EXPECT_LT(fit.polyline.size(), points.size());
    EXPECT_LT(max_radial_error(fit.polyline, 17.32), tau / 4);
    for (std::size_t i = 0; i < fit.polyline.size(); ++i) {
        Vec2 mid = (fit.polyline[i] + fit.polyline[(i + 1) % fit.polyline.size()]) / 2;
        EXPECT_LT(17.32 - norm(mid), tau / 4);
    }
}

TEST(ContourFit, PeriodicCurveClosesOnItselfSmoothly) {
    FittedContour fit = fit_contour(circle(5, 600), true, 0.02);
    int segments = curve_segments(fit.curve);
    Vec2 start = evaluate_curve(fit.curve, 0), end = evaluate_curve(fit.curve, segments);
    EXPECT_LT(distance(start, end), 1e-9);
    Vec2 before = evaluate_curve(fit.curve, segments - 1e-6), after = evaluate_curve(fit.curve, 1e-6);
    EXPECT_LT(distance(before, after), 1e-4);
}

TEST(ContourFit, SharpCornersOfARectangleStayWithinHalfTheTolerance) {
    const double tau = 0.02;
    std::vector<Vec2> points;
    for (int i = 0; i < 400; ++i) points.push_back({-20 + 0.1 * i, -15});
    for (int i = 0; i < 300; ++i) points.push_back({20, -15 + 0.1 * i});
    for (int i = 0; i < 400; ++i) points.push_back({20 - 0.1 * i, 15});
    for (int i = 0; i < 300; ++i) points.push_back({-20, 15 - 0.1 * i});
    FittedContour fit = fit_contour(points, true, tau);
    EXPECT_LE(fit.max_deviation, tau / 2);
    for (const Vec2& p : fit.polyline) {
        double outside = std::max(std::abs(p.x) - 20, std::abs(p.y) - 15);
        EXPECT_LT(outside, tau / 2);
    }
}

TEST(ContourFit, OpenContourKeepsItsEnds) {
    std::vector<Vec2> points;
    for (int i = 0; i <= 100; ++i) points.push_back({i * 0.01, std::sin(i * 0.01)});
    FittedContour fit = fit_contour(points, false, 0.02);
    EXPECT_FALSE(fit.curve.closed);
    EXPECT_LE(fit.max_deviation, 0.01);
    EXPECT_LT(distance(fit.polyline.front(), points.front()), 1e-12);
    EXPECT_LT(distance(fit.polyline.back(), points.back()), 1e-12);
    EXPECT_LT(distance(evaluate_curve(fit.curve, curve_segments(fit.curve)), points.back()), 1e-9);
}

TEST(ContourFit, TinyLoopKeepsEnoughPointsToStayALoop) {
    FittedContour fit = fit_contour(circle(6.7e-4, 40), true, 0.02);
    EXPECT_GE(fit.polyline.size(), 12u);
    EXPECT_LT(max_radial_error(fit.polyline, 6.7e-4), 1e-9);
}

TEST(ContourFit, ClosedCurvePassesThroughEveryPointOfASmallInput) {
    // Fewer points than a loop keeps: each is interpolated at an integer
    // parameter, in order round the loop (point 0, which turns 117° between
    // neighbours turning 19° and 23°, is a corner: two more segments).
    std::vector<Vec2> points = {{0, 0}, {1, 0.2}, {2.5, 0}, {3, 1}, {2.2, 2.4}, {1, 2}, {0.3, 1.1}};
    FittedContour fit = fit_contour(points, true, 0.5);
    ASSERT_EQ(curve_segments(fit.curve), static_cast<int>(points.size()) + 2);
    int u = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        while (u < curve_segments(fit.curve) && distance(evaluate_curve(fit.curve, u), points[i]) > 1e-12) ++u;
        EXPECT_LT(u, curve_segments(fit.curve)) << "point " << i << " is not on the curve at an integer parameter";
    }
}

TEST(ContourFit, OpenCurvePassesThroughEveryPointOfASmallInput) {
    std::vector<Vec2> points = {{0, 0}, {1, 0.5}, {2, -0.3}, {3, 0.8}, {4, 0}};
    FittedContour fit = fit_contour(points, false, 0.01);
    // Points 1 mm apart at τ = 0.01: every one is kept and interpolated.
    ASSERT_EQ(curve_segments(fit.curve), static_cast<int>(points.size()) - 1);
    for (std::size_t i = 0; i < points.size(); ++i)
        EXPECT_LT(distance(evaluate_curve(fit.curve, static_cast<double>(i)), points[i]), 1e-12) << i;
}


TEST(ContourFit, SpansFollowTheCurvatureOrStayShort) {
    const double tau = 0.02, r = 15;
    const std::vector<Vec2> points = circle(r, 9425);  // 0.01 apart
    // By curvature: chords of about √(rτ) = 0.55 mm (skipped points within τ/8).
    const FittedContour coarse = fit_contour(points, true, tau, SpanLength::by_curvature);
    const double expected = 2 * kPi * r / std::sqrt(r * tau);
    EXPECT_GT(static_cast<double>(coarse.polyline.size()), 0.8 * expected);
    EXPECT_LT(static_cast<double>(coarse.polyline.size()), 1.5 * expected);
    EXPECT_LE(coarse.max_deviation, tau / 2);
    // Short spans: the interpolated points at most 2τ apart.
    const FittedContour fine = fit_contour(points, true, tau, SpanLength::short_spans);
    EXPECT_GE(static_cast<double>(curve_segments(fine.curve)), 2 * kPi * r / (2 * tau));
    EXPECT_LE(fine.max_deviation, tau / 2);
    for (const FittedContour* fit : {&coarse, &fine}) {
        EXPECT_LT(max_radial_error(fit->polyline, r), tau / 4);
        for (std::size_t i = 0; i < fit->polyline.size(); ++i) {
            const Vec2 mid = (fit->polyline[i] + fit->polyline[(i + 1) % fit->polyline.size()]) / 2;
            EXPECT_LT(r - norm(mid), tau / 4);
        }
    }
    // The short-span curve follows the circle far more closely between its points.
    double coarse_error = 0, fine_error = 0;
    for (int k = 0; k < 20000; ++k) {
        coarse_error = std::max(coarse_error, std::abs(norm(evaluate_curve(coarse.curve, curve_segments(coarse.curve) * k / 20000.0)) - r));
        fine_error = std::max(fine_error, std::abs(norm(evaluate_curve(fine.curve, curve_segments(fine.curve) * k / 20000.0)) - r));
    }
    EXPECT_LT(coarse_error, tau / 2);
    EXPECT_LT(fine_error, tau / 1000);
}

TEST(ContourFit, ALongStraightSideKeepsItsCornersAndFewPoints) {
    // A 40 × 30 rectangle sampled every 0.02 at τ = 0.1: pieces doubling
    // away from each corner, not one every 2τ; every ring vertex on or
    // within τ/4 of the rectangle.
    const double tau = 0.1;
    std::vector<Vec2> points;
    for (int i = 0; i < 2000; ++i) points.push_back({-20 + 0.02 * i, -15});
    for (int i = 0; i < 1500; ++i) points.push_back({20, -15 + 0.02 * i});
    for (int i = 0; i < 2000; ++i) points.push_back({20 - 0.02 * i, 15});
    for (int i = 0; i < 1500; ++i) points.push_back({-20, 15 - 0.02 * i});
    const FittedContour fit = fit_contour(points, true, tau);
    EXPECT_LE(fit.max_deviation, tau / 2);
    EXPECT_LT(fit.polyline.size(), 70u);  // spans of at most 2τ: 700
    for (const Vec2& corner : std::vector<Vec2>{{-20, -15}, {20, -15}, {20, 15}, {-20, 15}}) {
        double nearest = 1e300;
        for (const Vec2& p : fit.polyline) nearest = std::min(nearest, distance(p, corner));
        EXPECT_LT(nearest, 1e-12);
    }
    for (const Vec2& p : fit.polyline) EXPECT_LT(std::max(std::abs(p.x) - 20, std::abs(p.y) - 15), tau / 4);
}

// The closed polygon's sides sampled from each vertex: the vertex, a point
// `near` after it, then points `step` apart up to `far` before the next
// vertex (the sampler's coarse crossings leave a box's corners so: 0.0094
// and 0.028 mm at τ = 0.02).
std::vector<Vec2> polygon_points(const std::vector<Vec2>& vertices, double step, double near, double far) {
    std::vector<Vec2> points;
    for (std::size_t v = 0; v < vertices.size(); ++v) {
        const Vec2 a = vertices[v], b = vertices[(v + 1) % vertices.size()];
        const double length = distance(a, b);
        points.push_back(a);
        for (double s = near; s < length - far + 1e-12; s += step) points.push_back(a + (b - a) * (s / length));
    }
    return points;
}

std::vector<Vec2> rotated(std::vector<Vec2> points, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    for (Vec2& p : points) p = {c * p.x - s * p.y, s * p.x + c * p.y};
    return points;
}

TEST(ContourFit, PolygonsWithUnevenPointsAtTheirCornersFitToTheExactPolygon) {
    const std::vector<std::vector<Vec2>> polygons = {
        {{-15, -11.25}, {15, -11.25}, {15, 11.25}, {-15, 11.25}},     // the box at z = 5
        {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}},             // an L, one corner reflex
        {{0, 0}, {3, 0.5}, {0.7, 2}}};                                // a triangle
    for (const std::vector<Vec2>& polygon : polygons)
        for (double tau : {0.005, 0.02, 0.1})
            for (double angle : {0.0, 0.6}) {
                const std::vector<Vec2> corners = rotated(polygon, angle);
                const std::vector<Vec2> points = rotated(polygon_points(polygon, 1.875 * tau, 0.47 * tau, 1.4 * tau), angle);
                const FittedContour fit = fit_contour(points, true, tau);
                const std::string where = "τ " + std::to_string(tau) + ", rotated " + std::to_string(angle) + ", " +
                                          std::to_string(polygon.size()) + " corners";
                EXPECT_LT(fit.max_deviation, 1e-9) << where;
                ASSERT_EQ(fit.polyline.size(), corners.size()) << where;
                for (const Vec2& corner : corners) {
                    double nearest = 1e300;
                    for (const Vec2& p : fit.polyline) nearest = std::min(nearest, distance(p, corner));
                    EXPECT_LT(nearest, 1e-12) << where;
                }
                // The curve itself is the polygon: densely evaluated, on its sides.
                const int segments = curve_segments(fit.curve);
                for (int k = 0; k <= 16 * segments; ++k) {
                    const Vec2 p = evaluate_curve(fit.curve, k / 16.0);
                    double off = 1e300;
                    for (std::size_t v = 0; v < corners.size(); ++v) {
                        const Vec2 a = corners[v], b = corners[(v + 1) % corners.size()];
                        const double t = std::clamp(dot(p - a, b - a) / dot(b - a, b - a), 0.0, 1.0);
                        off = std::min(off, distance(p, a + (b - a) * t));
                    }
                    ASSERT_LT(off, 1e-9) << where << ", u = " << k / 16.0;
                }
            }
}

TEST(ContourFit, AHalfDiscKeepsItsCornersAndNeitherPieceOvershootsThem) {
    // The diameter from (−5, 0) to (5, 0) and the arc back over y > 0, points
    // 0.0375 apart, the arc's first 0.0094 from the corner.
    for (double tau : {0.005, 0.02, 0.1}) {
        const double r = 5, step = 1.875 * tau;
        std::vector<Vec2> points;
        for (double x = -r; x < r - 1.4 * tau; x += step) points.push_back({x, 0});
        points.push_back({r, 0});
        for (double s = 0.47 * tau; s < kPi * r - 1.4 * tau; s += step) points.push_back({r * std::cos(s / r), r * std::sin(s / r)});
        const FittedContour fit = fit_contour(points, true, tau);
        EXPECT_LE(fit.max_deviation, tau / 2);
        for (const Vec2 corner : {Vec2{r, 0}, Vec2{-r, 0}}) {
            double nearest = 1e300;
            for (const Vec2& p : fit.polyline) nearest = std::min(nearest, distance(p, corner));
            EXPECT_LT(nearest, 1e-12) << "τ " << tau;
        }
        // Never below the diameter; beyond the circle by no more than the
        // fit by curvature strays between its points anyway (a few hundredths
        // of τ: a whole circle's fit from the same points, 0.042τ at τ = 0.02);
        // the ring within τ/4 of the half disc's boundary.
        const int segments = curve_segments(fit.curve);
        double below = 0, beyond = 0;
        for (int k = 0; k <= 64 * segments; ++k) {
            const Vec2 p = evaluate_curve(fit.curve, k / 64.0);
            below = std::max(below, -p.y);
            beyond = std::max(beyond, norm(p) - r);
        }
        EXPECT_LT(below, 1e-12) << "τ " << tau;
        EXPECT_LT(beyond, tau / 20) << "τ " << tau;
        for (const Vec2& p : fit.polyline) EXPECT_LT(std::min(std::abs(p.y), std::abs(norm(p) - r)), tau / 4) << "τ " << tau;
    }
}

TEST(ContourFit, ASmallCircleCoarselySampledIsNotCornered) {
    // Radius τ, points 0.5τ apart (a turn of 29° at each): one smooth periodic curve.
    const double tau = 0.02;
    const FittedContour fit = fit_contour(circle(tau, 13), true, tau);
    const int segments = curve_segments(fit.curve);
    for (int u = 0; u < segments; ++u) {
        const double h = 1e-6;
        const Vec2 p = evaluate_curve(fit.curve, u), before = p - evaluate_curve(fit.curve, u > 0 ? u - h : segments - h);
        const Vec2 after = evaluate_curve(fit.curve, u + h) - p;
        EXPECT_LT(std::abs(cross(before, after)) / (norm(before) * norm(after)), 1e-4) << "a kink at u = " << u;
    }
    EXPECT_LT(max_radial_error(fit.polyline, tau), tau / 4);
}

TEST(ContourFit, AnOpenContourKeepsItsCornerExact) {
    // An L from (0, 1) down to the corner (0, 0) and on to (1, 0), unevenly spaced at the corner.
    const double tau = 0.02;
    std::vector<Vec2> points;
    for (double y = 1; y > 0.028; y -= 0.0375) points.push_back({0, y});
    points.push_back({0, 0});
    for (double x = 0.0094; x < 1; x += 0.0375) points.push_back({x, 0});
    points.push_back({1, 0});
    const FittedContour fit = fit_contour(points, false, tau, SpanLength::short_spans);
    EXPECT_FALSE(fit.curve.closed);
    EXPECT_LT(fit.max_deviation, 1e-9);
    bool corner = false;
    for (const Vec2& p : fit.polyline) {
        EXPECT_LT(std::min(std::abs(p.x), std::abs(p.y)), 1e-12) << "off the L: " << p.x << ", " << p.y;
        EXPECT_GT(std::min(p.x, p.y), -1e-12) << "beyond the corner: " << p.x << ", " << p.y;
        corner = corner || norm(p) < 1e-12;
    }
    EXPECT_TRUE(corner);
    EXPECT_LT(distance(fit.polyline.front(), points.front()), 1e-12);
    EXPECT_LT(distance(fit.polyline.back(), points.back()), 1e-12);
}

}  // namespace
}  // namespace lamina
