// Tangent points: where a piece touches the plane between its grid points.
#include "core/slice/tangent_points.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "core/slice/layer_samples.hpp"
#include "core/slice/patch_grid.hpp"

namespace lamina {
namespace {

// A biquadratic Bezier patch over [0, 10] × [0, 10] mm with z(s, t) =
// c · ((s − a)² + k · (t − b)²) exactly (the height is a quadratic in s and t,
// so its Bernstein coefficients are the polynomial's blossoms).
BezierPatch bowl(double a, double b, double c, double k) {
    BezierPatch p;
    p.degree_u = 2;
    p.degree_v = 2;
    p.control_points.resize(9);
    // Quadratic q(x) = (x − m)²: Bernstein coefficients m², −m(1 − m)... via blossom:
    auto coefficients = [](double m) {
        return std::array<double, 3>{m * m, -m * (1 - m), (1 - m) * (1 - m)};
    };
    const auto cs = coefficients(a), ct = coefficients(b);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            p.cp(i, j) = Vec4{5.0 * i, 5.0 * j, c * (cs[static_cast<std::size_t>(i)] + k * ct[static_cast<std::size_t>(j)]), 1};
    return p;
}

std::vector<double> grid_heights(const BezierPatch& p, int ns, int nt, double z) {
    std::vector<double> h;
    for (int i = 0; i < ns; ++i)
        for (int j = 0; j < nt; ++j) {
            double v = patch_point(p, static_cast<double>(i) / (ns - 1), static_cast<double>(j) / (nt - 1)).z - z;
            h.push_back(std::abs(v) <= on_plane_epsilon_mm ? 0.0 : v);
        }
    return h;
}

TEST(TangentPoints, ATroughTouchingThePlaneBetweenGridLinesIsFoundOnEveryLineAcrossIt) {
    // z = (s − 0.37)²: the line s = 0.37 lies on the plane z = 0, between the
    // grid lines s = 0.25 and 0.5 of a 5 × 5 grid.
    const BezierPatch p = bowl(0.37, 0.5, 1.0, 0.0);
    const auto points = tangent_points(p, 0.0, grid_heights(p, 5, 5, 0.0), 5, 5, 0.5);
    ASSERT_GE(points.size(), 5u) << "one per grid line across the trough";
    for (Vec2 st : points) {
        EXPECT_NEAR(st.x, 0.37, 1e-4);
        EXPECT_LE(std::abs(patch_point(p, st.x, st.y).z), on_plane_epsilon_mm);
    }
}

TEST(TangentPoints, ABowlTouchingThePlaneAtOnePointOffTheGridIsFound) {
    // Curvature radius 20 mm (z = d²/40 over the 10 mm patch), its lowest
    // point 0.1 mm from grid line s = 0.4 and 0.05 mm from t = 0.625.
    const BezierPatch p = bowl(0.41, 0.63, 2.5, 1.0);
    const auto points = tangent_points(p, 0.0, grid_heights(p, 41, 41, 0.0), 41, 41, 0.5);
    ASSERT_FALSE(points.empty());
    for (Vec2 st : points) {
        EXPECT_NEAR(st.x, 0.41, 1e-4);
        EXPECT_NEAR(st.y, 0.63, 1e-4);
    }
}

TEST(TangentPoints, ABowlAHairAboveThePlaneTouchesNothing) {
    const BezierPatch p = bowl(0.41, 0.63, 2.5, 1.0);
    EXPECT_TRUE(tangent_points(p, -1e-6, grid_heights(p, 41, 41, -1e-6), 41, 41, 0.5).empty());
}

TEST(TangentPoints, AGridAlreadyOnThePlaneGetsNoMore) {
    const BezierPatch p = bowl(0.5, 0.5, 1.0, 0.0);  // the trough on the grid line s = 0.5
    EXPECT_TRUE(tangent_points(p, 0.0, grid_heights(p, 5, 5, 0.0), 5, 5, 0.5).empty());
}

}  // namespace
}  // namespace lamina
