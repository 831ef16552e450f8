// Chord-limited subsets of a contour's points: every skipped point within the
// chord tolerance of its span's chord, spans following the curvature, and
// grading that keeps corners and short pieces next to them.
#include "core/slice/contour_subset.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace lamina {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Vec2> circle(double r, int n) {
    std::vector<Vec2> points;
    for (int k = 0; k < n; ++k) {
        const double a = 2 * kPi * k / n;
        points.push_back({r * std::cos(a), r * std::sin(a)});
    }
    return points;
}

// Points every `step` along the rectangle's sides, counter-clockwise from (x0, y0).
std::vector<Vec2> rectangle(double x0, double y0, double x1, double y1, double step) {
    std::vector<Vec2> points;
    const Vec2 corners[] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    for (int c = 0; c < 4; ++c) {
        const Vec2 a = corners[c], b = corners[(c + 1) % 4];
        const int count = static_cast<int>(std::round(distance(a, b) / step));
        for (int i = 0; i < count; ++i) points.push_back(a + (b - a) * (static_cast<double>(i) / count));
    }
    return points;
}

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 ab = b - a;
    const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
    return distance(p, a + ab * t);
}

// The largest distance of a skipped point from its span's chord.
double worst_chord_distance(const std::vector<Vec2>& points, const std::vector<std::size_t>& chosen) {
    double worst = 0;
    const std::size_t n = points.size();
    for (std::size_t k = 0; k < chosen.size(); ++k) {
        const std::size_t from = chosen[k], to = k + 1 < chosen.size() ? chosen[k + 1] : n;
        for (std::size_t i = from + 1; i < to; ++i)
            worst = std::max(worst, segment_distance(points[i], points[from], points[to % n]));
    }
    return worst;
}

TEST(ContourSubset, SpansOnACircleFollowItsCurvature) {
    const double r = 15, tolerance = 0.0025;
    const std::vector<Vec2> points = circle(r, 9000);
    const std::vector<std::size_t> chosen = chord_subset(points, true, tolerance, 0);
    EXPECT_LE(worst_chord_distance(points, chosen), tolerance);
    // A chord of length L lies L² / 8r inside the circle: spans of about √(8 r c).
    const double expected = 2 * kPi * r / std::sqrt(8 * r * tolerance);
    EXPECT_GT(static_cast<double>(chosen.size()), 0.9 * expected);
    EXPECT_LT(static_cast<double>(chosen.size()), 1.2 * expected);
}

TEST(ContourSubset, AMaximumSpanLimitsEverySpan) {
    const std::vector<Vec2> points = circle(15, 9000);
    const std::vector<std::size_t> chosen = chord_subset(points, true, 0.0025, 0.04);
    for (std::size_t k = 0; k < chosen.size(); ++k)
        EXPECT_LE(distance(points[chosen[k]], points[k + 1 < chosen.size() ? chosen[k + 1] : 0]), 0.04 + 1e-12);
    EXPECT_LE(worst_chord_distance(points, chosen), 0.0025);
}

TEST(ContourSubset, GradedSubsetKeepsCornersWithShortPiecesNextToThem) {
    const double corner_span = 0.04;
    const std::vector<Vec2> points = rectangle(-20, -15, 20, 15, 0.01);
    std::vector<std::size_t> chosen = chord_subset(points, true, 0.0025, 0);
    ASSERT_EQ(chosen.size(), 4u);  // the straight sides need only their corners
    grade_subset(points, true, corner_span, chosen);
    EXPECT_LE(worst_chord_distance(points, chosen), 1e-12);
    const std::size_t m = chosen.size();
    // A few dozen points, doubling away from each corner, not a point every 2τ.
    EXPECT_LT(m, 120u);
    EXPECT_GT(m, 40u);
    std::vector<double> length(m);
    for (std::size_t k = 0; k < m; ++k) length[k] = distance(points[chosen[k]], points[chosen[(k + 1) % m]]);
    for (std::size_t k = 0; k < m; ++k) {
        const Vec2 p = points[chosen[k]];
        const bool corner = std::abs(std::abs(p.x) - 20) < 1e-12 && std::abs(std::abs(p.y) - 15) < 1e-12;
        if (corner) {
            EXPECT_LE(length[k], corner_span + 0.01 + 1e-9) << k;  // within a point spacing
            EXPECT_LE(length[(k + m - 1) % m], corner_span + 0.01 + 1e-9) << k;  // within a point spacing
        }
        // Neighbouring pieces differ by at most about a factor of two.
        const double a = length[k], b = length[(k + 1) % m];
        EXPECT_LE(std::max(a, b), 2.5 * std::min(a, b) + 0.02) << k;
    }
}

TEST(ContourSubset, ShortClosingSpanIsBalancedWithTheOneBefore) {
    const std::vector<Vec2> points = circle(15, 9000);
    std::vector<std::size_t> chosen = chord_subset(points, true, 0.0025, 0);
    balance_closing_span(points, 0.0025, chosen);
    const std::size_t m = chosen.size();
    const double last = distance(points[chosen[m - 1]], points[0]);
    const double before = distance(points[chosen[m - 2]], points[chosen[m - 1]]);
    EXPECT_LE(std::max(last, before), 2 * std::min(last, before));
    EXPECT_LE(worst_chord_distance(points, chosen), 0.0025);
}

TEST(ContourSubset, SplittingSpansPutsAPointHalfwayByIndex) {
    std::vector<std::size_t> chosen{0, 10, 11, 30};
    EXPECT_TRUE(split_spans(40, true, {0, 1, 3}, chosen));
    EXPECT_EQ(chosen, (std::vector<std::size_t>{0, 5, 10, 11, 30, 35}));
    std::vector<std::size_t> adjacent{0, 1};
    EXPECT_FALSE(split_spans(2, false, {0}, adjacent));
}

TEST(ContourSubset, APieceRoundPointZeroIsAnOpenSubsetOfItsOwn) {
    // The rectangle from its third corner round past point 0 to its second:
    // only those corners in between, below n, and not the piece's far end.
    const std::vector<Vec2> points = rectangle(-20, -15, 20, 15, 0.01);
    const std::size_t n = points.size(), second = 4000, third = 7000;  // (20, −15), (20, 15)
    ASSERT_LT(distance(points[second], {20, -15}), 1e-12);
    ASSERT_LT(distance(points[third], {20, 15}), 1e-12);
    std::vector<std::size_t> chosen{123};
    append_chord_subset(points, third, second + n, 0.0025, 0, chosen);
    EXPECT_EQ(chosen, (std::vector<std::size_t>{123, third, 11000, 0}));  // (−20, 15), (−20, −15)
}

TEST(ContourSubset, GradingLeavesSpansAtCornersLong) {
    const std::vector<Vec2> points = rectangle(-20, -15, 20, 15, 0.01);
    std::vector<std::size_t> chosen = chord_subset(points, true, 0.0025, 0);
    const std::vector<std::size_t> corners = chosen;
    grade_subset(points, true, 0.04, chosen, corners);
    EXPECT_EQ(chosen, corners);
}

TEST(ContourSubset, NextToACornerItsClusterAndATooShortSpanGo) {
    // Along y = 0 to the corner (1, 0), then up x = 1: a point 0.003 before
    // the corner (within the cluster radius 0.005), one 0.009 after it, then
    // every 0.04.
    std::vector<Vec2> points;
    for (double x = 0; x < 0.99; x += 0.04) points.push_back({x, 0});
    points.push_back({0.997, 0});
    const std::size_t corner = points.size();
    points.push_back({1, 0});
    points.push_back({1, 0.009});
    for (double y = 0.049; y < 1; y += 0.04) points.push_back({1, y});
    std::vector<std::size_t> every(points.size());
    for (std::size_t i = 0; i < every.size(); ++i) every[i] = i;
    balance_corner_spans(points, false, {corner}, 0.005, 1e-9, every);
    std::vector<std::size_t> expected;
    for (std::size_t i = 0; i < points.size(); ++i)
        if (i != corner - 1 && i != corner + 1) expected.push_back(i);
    EXPECT_EQ(every, expected);
}

}  // namespace
}  // namespace lamina
