// The fits of a layer's contours: rings far from every other boundary follow
// their curvature (few points); where a ring comes near another contour, a
// face in the plane or itself, its ring runs through every exact point
// there (short spans) and still follows its curvature elsewhere.
#include "core/slice/layer_fits.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lamina {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTau = 0.02;

Contour circle(Vec2 centre, double r, int body) {
    Contour contour;
    contour.body = body;
    const int n = static_cast<int>(2 * kPi * r / (kTau / 4));
    for (int k = 0; k < n; ++k) {
        const double a = 2 * kPi * k / n;
        contour.points.push_back({centre.x + r * std::cos(a), centre.y + r * std::sin(a)});
    }
    return contour;
}

// Fewer vertices than one every 2τ along the circle: the spans follow the curvature.
bool follows_curvature(const FittedContour& fit, double r) {
    return static_cast<double>(fit.polyline.size()) < 2 * kPi * r / (2 * kTau);
}

// The longest edge of the ring among those with an end where `inside` holds.
template <class Where>
double longest_edge_where(const Ring& ring, Where inside) {
    double longest = 0;
    for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
        const Vec2 a = ring[i], b = ring[(i + 1) % n];
        if (inside(a) || inside(b)) longest = std::max(longest, distance(a, b));
    }
    return longest;
}

TEST(LayerFits, ARingFarFromEverythingFollowsItsCurvature) {
    const std::vector<FittedContour> fits =
        fit_layer_contours({circle({0, 0}, 10, 0), circle({30, 0}, 10, 1)}, {}, kTau);
    ASSERT_EQ(fits.size(), 2u);
    EXPECT_TRUE(follows_curvature(fits[0], 10));
    EXPECT_TRUE(follows_curvature(fits[1], 10));
}

TEST(LayerFits, BodiesOverlappingByAThousandthGetShortSpansWhereTheyMeet) {
    // Discs r = 10.0011 with centres ±10 (two spheres 1e-3 above their
    // tangent plane): the overlap is 0.0022 wide, below a coarse ring's
    // chord error.
    const std::vector<FittedContour> fits =
        fit_layer_contours({circle({-10, 0}, 10.0011, 0), circle({10, 0}, 10.0011, 1)}, {}, kTau);
    ASSERT_EQ(fits.size(), 2u);
    for (int i = 0; i < 2; ++i) {
        const FittedContour& fit = fits[static_cast<std::size_t>(i)];
        // Short spans where the discs meet (where the ring lies within τ of
        // the other disc's circle), the curvature's long ones elsewhere.
        const Vec2 other{i == 0 ? 10.0 : -10.0, 0};
        EXPECT_LE(longest_edge_where(fit.polyline, [&](Vec2 p) { return distance(p, other) < 10.0011 + kTau; }),
                  2 * kTau + 1e-9);
        EXPECT_TRUE(follows_curvature(fit, 10.0011));
        // The ring still reaches past x = 0 towards the other disc by most
        // of the exact 0.0011.
        const double towards = i == 0 ? 1 : -1;
        double reach = -1;
        for (const Vec2& p : fit.polyline) reach = std::max(reach, towards * p.x);
        EXPECT_GT(reach, 0.001);
        EXPECT_LT(reach, 0.0011 + 1e-6);
    }
}

TEST(LayerFits, ARingBesideAFaceInThePlaneGetsShortSpansBesideIt) {
    const Ring face{{10.005, -5}, {20, -5}, {20, 5}, {10.005, 5}};
    const std::vector<FittedContour> fits = fit_layer_contours({circle({0, 0}, 10, 0)}, {&face}, kTau);
    ASSERT_EQ(fits.size(), 1u);
    // Beside the face (the ring's points within τ of it) the spans are
    // short; elsewhere they are long.
    EXPECT_LE(longest_edge_where(fits[0].polyline, [](Vec2 p) { return p.x > 10.005 - kTau; }), 2 * kTau + 1e-9);
    EXPECT_GT(longest_edge_where(fits[0].polyline, [](Vec2 p) { return p.x < 0; }), 4 * kTau);
    EXPECT_TRUE(follows_curvature(fits[0], 10));
}

TEST(LayerFits, AnOpenContourGetsShortSpans) {
    Contour arc;
    arc.closed = false;
    for (int k = 0; k <= 2000; ++k) {
        const double a = kPi * k / 2000;
        arc.points.push_back({10 * std::cos(a), 10 * std::sin(a)});
    }
    const std::vector<FittedContour> fits = fit_layer_contours({arc}, {}, kTau);
    ASSERT_EQ(fits.size(), 1u);
    EXPECT_GE(static_cast<double>(fits[0].polyline.size()), kPi * 10 / (2 * kTau));
}

TEST(LayerFits, ARectangleBesideAFaceInThePlaneKeepsItsCornersExact) {
    // [0, 10] × [0, 5], points 0.0375 apart, 0.0094 and 0.028 from each
    // corner (the sampler's coarse crossings); a face in the plane 0.005
    // beyond its right side.
    const Vec2 corners[] = {{0, 0}, {10, 0}, {10, 5}, {0, 5}};
    Contour rectangle;
    for (int c = 0; c < 4; ++c) {
        const Vec2 a = corners[c], b = corners[(c + 1) % 4];
        const double length = distance(a, b);
        rectangle.points.push_back(a);
        for (double s = 0.0094; s < length - 0.028 + 1e-12; s += 0.0375) rectangle.points.push_back(a + (b - a) * (s / length));
    }
    const Ring face{{10.005, -1}, {20, -1}, {20, 6}, {10.005, 6}};
    const std::vector<FittedContour> fits = fit_layer_contours({rectangle}, {&face}, kTau);
    ASSERT_EQ(fits.size(), 1u);
    const Ring& ring = fits[0].polyline;
    for (const Vec2& corner : corners) {
        double nearest = 1e300;
        for (const Vec2& p : ring) nearest = std::min(nearest, distance(p, corner));
        EXPECT_LT(nearest, 1e-12) << corner.x << ", " << corner.y;
    }
    for (const Vec2& p : ring)
        EXPECT_LT(std::min({std::abs(p.x), std::abs(p.x - 10), std::abs(p.y), std::abs(p.y - 5)}), 1e-12)
            << "off the rectangle: " << p.x << ", " << p.y;
    // The curve too, between the points: no overshoot at the corners.
    const int segments = curve_segments(fits[0].curve);
    for (int k = 0; k <= 8 * segments; ++k) {
        const Vec2 p = evaluate_curve(fits[0].curve, k / 8.0);
        ASSERT_LT(std::min({std::abs(p.x), std::abs(p.x - 10), std::abs(p.y), std::abs(p.y - 5)}), 1e-9)
            << "off the rectangle at u = " << k / 8.0 << ": " << p.x << ", " << p.y;
        ASSERT_TRUE(p.x > -1e-9 && p.x < 10 + 1e-9 && p.y > -1e-9 && p.y < 5 + 1e-9)
            << "beyond a corner at u = " << k / 8.0 << ": " << p.x << ", " << p.y;
    }
    // Beside the face, every exact point (but those within τ/4 of a corner).
    EXPECT_LE(longest_edge_where(ring, [](Vec2 p) { return p.x > 10 - 1e-9 && p.y > 0.1 && p.y < 4.9; }), 0.0375 + 1e-9);
}

}  // namespace
}  // namespace lamina
