// Specification of core/nurbs/surface_eval: points, first derivatives and
// unit normals of rational B-spline surfaces, including degenerate points.
#include "core/nurbs/surface_eval.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "tests/core/nurbs/support/analytic_solids.hpp"
#include "tests/core/nurbs/support/random.hpp"
#include "tests/core/nurbs/support/sample_surfaces.hpp"

namespace lamina {
namespace {

const double kHalfSqrt2 = std::sqrt(0.5);

// A quarter of the unit cylinder x² + y² = 1, 0 <= z <= 1, as one rational
// quadratic × linear span (weights 1, √2/2, 1).
NurbsSurface quarter_cylinder() {
    NurbsSurface s;
    s.degree_u = 2;
    s.degree_v = 1;
    s.rows = 3;
    s.cols = 2;
    s.knots_u = {0, 0, 0, 1, 1, 1};
    s.knots_v = {0, 0, 1, 1};
    for (Vec3 corner : {Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}}) {
        const double w = corner.x == 1 && corner.y == 1 ? kHalfSqrt2 : 1.0;
        s.control_points.push_back({corner, w});
        s.control_points.push_back({corner + Vec3{0, 0, 1}, w});
    }
    return s;
}

void expect_near(Vec3 actual, Vec3 expected, double tolerance) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

bool near_a_knot(const std::vector<double>& knots, double t, double distance) {
    for (double knot : knots) {
        if (std::abs(knot - t) < distance) return true;
    }
    return false;
}

bool finite(Vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

TEST(SurfaceEval, QuarterCylinderMidpointByHand) {
    const SurfacePoint p = evaluate(quarter_cylinder(), 0.5, 0.25);
    expect_near(p.point, {kHalfSqrt2, kHalfSqrt2, 0.25}, 1e-15);
    // A' = P2 - P0 = (-1, 1, 0), w' = 0, w = (1 + √2/2) / 2 at u = ½.
    const double w = 0.5 * (1 + kHalfSqrt2);
    expect_near(p.du, Vec3{-1, 1, 0} / w, 1e-14);
    expect_near(p.dv, {0, 0, 1}, 1e-15);
    expect_near(unit_normal(quarter_cylinder(), 0.5, 0.25), {kHalfSqrt2, kHalfSqrt2, 0}, 1e-15);
}

TEST(SurfaceEval, CornersInterpolateTheCornerControlPoints) {
    const NurbsSurface s = quarter_cylinder();
    expect_near(evaluate_point(s, 0, 0), {1, 0, 0}, 0);
    expect_near(evaluate_point(s, 1, 1), {0, 1, 1}, 0);
}

TEST(SurfaceEval, ParametersOutsideTheDomainAreClamped) {
    const NurbsSurface s = quarter_cylinder();
    expect_near(evaluate_point(s, -3, 2), evaluate_point(s, 0, 1), 0);
}

TEST(SurfaceEval, SphereFromTheSharedFileLiesOnTheUnitSphere) {
    const NurbsSurface& sphere = test::analytic_surface("sphere_r1");
    test::SeededRandom random(21);
    for (int k = 0; k < 5000; ++k) {
        const Vec3 p = evaluate_point(sphere, random.unit(), random.unit());
        EXPECT_NEAR(norm(p), 1.0, 1e-14);
    }
}

TEST(SurfaceEval, DerivativesMatchFiniteDifferencesOnGeneralSurfaces) {
    test::SeededRandom random(22);
    const double h = 1e-6;
    for (int trial = 0; trial < 20; ++trial) {
        const NurbsSurface s = test::random_surface(random, 1 + trial % 4, 1 + (trial / 4) % 3,
                                                    5 + trial % 3, 4 + trial % 4);
        for (int k = 0; k < 100; ++k) {
            const double u = random.uniform(0.01, 0.99);
            const double v = random.uniform(0.01, 0.99);
            if (near_a_knot(s.knots_u, u, 2 * h) || near_a_knot(s.knots_v, v, 2 * h)) continue;
            const SurfacePoint p = evaluate(s, u, v);
            const Vec3 fd_u = (evaluate_point(s, u + h, v) - evaluate_point(s, u - h, v)) / (2 * h);
            const Vec3 fd_v = (evaluate_point(s, u, v + h) - evaluate_point(s, u, v - h)) / (2 * h);
            const double scale = 1 + norm(p.du) + norm(p.dv);
            EXPECT_LT(norm(p.du - fd_u), 1e-6 * scale) << "trial " << trial << " u " << u;
            EXPECT_LT(norm(p.dv - fd_v), 1e-6 * scale) << "trial " << trial << " v " << v;
        }
    }
}

TEST(SurfaceEval, DerivativesMatchFiniteDifferencesOnTheTorus) {
    const NurbsSurface& torus = test::analytic_surface("torus_R3_r1");
    test::SeededRandom random(23);
    const double h = 1e-6;
    for (int k = 0; k < 2000; ++k) {
        const double u = random.uniform(0.001, 0.999);
        const double v = random.uniform(0.001, 0.999);
        const SurfacePoint p = evaluate(torus, u, v);
        const Vec3 fd_u =
            (evaluate_point(torus, u + h, v) - evaluate_point(torus, u - h, v)) / (2 * h);
        const Vec3 fd_v =
            (evaluate_point(torus, u, v + h) - evaluate_point(torus, u, v - h)) / (2 * h);
        // The 9-point circle is only C^1 in the parameter (G^2 in shape): a
        // difference across a knot picks up an O(h) second-derivative jump.
        EXPECT_LT(norm(p.du - fd_u), 1e-4 * norm(p.du));
        EXPECT_LT(norm(p.dv - fd_v), 1e-4 * norm(p.dv));
    }
}

TEST(SurfaceEval, SphereNormalIsTheRadialDirectionEverywhere) {
    const NurbsSurface& sphere = test::analytic_surface("sphere_r1");
    test::SeededRandom random(24);
    for (int k = 0; k < 5000; ++k) {
        const double u = random.unit();
        const double v = random.unit();
        const Vec3 n = unit_normal(sphere, u, v);
        expect_near(n, evaluate_point(sphere, u, v), 1e-9);
    }
}

TEST(SurfaceEval, NormalAtAndNearThePolesComesFromARegularNeighbour) {
    const NurbsSurface& sphere = test::analytic_surface("sphere_r1");
    for (double u : {0.0, 0.1, 0.25, 0.5, 0.77, 1.0}) {
        for (double v : {0.0, 1e-300, 1e-12, 1e-9}) {
            const Vec3 south = unit_normal(sphere, u, v);
            ASSERT_TRUE(finite(south));
            expect_near(south, {0, 0, -1}, 1e-5);
            const Vec3 north = unit_normal(sphere, u, 1 - v);
            ASSERT_TRUE(finite(north));
            expect_near(north, {0, 0, 1}, 1e-5);
        }
    }
}

TEST(SurfaceEval, ConeApexNormalIsTheLateralNormalOfItsMeridian) {
    // Base radius 2, height 3, apex up at (0,0,3): outward normal (3cosθ, 3sinθ, 2)/√13.
    const NurbsSurface& cone = test::analytic_surface("cone_lateral_r2_h3_apex_up");
    for (double u : {0.0, 0.125, 0.3, 0.5, 0.9}) {
        const Vec3 on_meridian = evaluate_point(cone, u, 0.0);
        const double theta = std::atan2(on_meridian.y, on_meridian.x);
        const Vec3 expected = Vec3{3 * std::cos(theta), 3 * std::sin(theta), 2} / std::sqrt(13.0);
        const Vec3 apex = unit_normal(cone, u, 1.0);
        ASSERT_TRUE(finite(apex));
        expect_near(apex, expected, 1e-5);
        expect_near(unit_normal(cone, u, 0.5), expected, 1e-12);
    }
}

TEST(SurfaceEval, DiskCentreNormalIsTheDiskNormal) {
    const NurbsSurface& disk = test::analytic_surface("cone_base_disk_r2_z0");
    for (double u : {0.0, 0.4, 1.0}) {
        const Vec3 n = unit_normal(disk, u, 0.0);
        ASSERT_TRUE(finite(n));
        expect_near(n, {0, 0, -1}, 1e-12);
    }
}

TEST(SurfaceEval, LongThinStripIsRegularNotDegenerate) {
    // 1e-5 wide and 1e3 long: its tangents differ in length by 1e-8, an extreme
    // but regular parametrisation (degenerate means below 1e-9).
    NurbsSurface strip = quarter_cylinder();
    strip.degree_u = 1;
    strip.rows = 2;
    strip.knots_u = {0, 0, 1, 1};
    strip.control_points = {
        {{0, 0, 0}, 1}, {{0, 1e-5, 0}, 1}, {{1e3, 0, 0}, 1}, {{1e3, 1e-5, 0}, 1}};
    // Su = (1e3, 0, 0), Sv = (0, 1e-5, 0): Su × Sv along +z.
    expect_near(unit_normal(strip, 0.5, 0.5), {0, 0, 1}, 1e-15);
}

TEST(SurfaceEval, InconsistentSizesAreRefusedInsteadOfReadOutOfBounds) {
    NurbsSurface s = quarter_cylinder();
    s.control_points.pop_back();
    EXPECT_THROW(evaluate(s, 0.5, 0.5), InputError);
    s = quarter_cylinder();
    s.knots_u.push_back(1);
    EXPECT_THROW(evaluate(s, 0.5, 0.5), InputError);
    s = quarter_cylinder();
    s.degree_v = 40;
    EXPECT_THROW(unit_normal(s, 0.5, 0.5), InputError);
}

TEST(SurfaceEval, SurfaceCollapsedToAPointHasAZeroNormalNotNaN) {
    NurbsSurface s = quarter_cylinder();
    for (auto& cp : s.control_points) cp.point = {1, 2, 3};
    const Vec3 n = unit_normal(s, 0.3, 0.6);
    EXPECT_EQ(n, (Vec3{0, 0, 0}));
}

}  // namespace
}  // namespace lamina
