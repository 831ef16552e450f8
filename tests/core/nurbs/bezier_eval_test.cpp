// Specification of core/nurbs/bezier_eval: rational Bezier patches evaluated
// at local (s, t), derivatives with respect to s and t, degenerate normals.
#include "core/nurbs/bezier_eval.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/nurbs/surface_eval.hpp"
#include "tests/core/nurbs/support/analytic_solids.hpp"
#include "tests/core/nurbs/support/random.hpp"

namespace lamina {
namespace {

void expect_near(Vec3 actual, Vec3 expected, double tolerance) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// The span (k, l) of a surface whose interior knots all have full multiplicity
// (as in the shared analytic file) is directly a Bezier patch.
BezierPatch span_patch(const NurbsSurface& s, int k, int l) {
    BezierPatch patch;
    patch.degree_u = s.degree_u;
    patch.degree_v = s.degree_v;
    for (int i = 0; i <= s.degree_u; ++i) {
        for (int j = 0; j <= s.degree_v; ++j) {
            patch.control_points.push_back(
                s.cp(k * s.degree_u + i, l * s.degree_v + j).homogeneous());
        }
    }
    return patch;
}

TEST(BezierEval, BilinearPatchIsTheBilinearInterpolation) {
    BezierPatch patch;
    patch.control_points = {Vec4{0, 0, 0, 1}, Vec4{0, 1, 0, 1}, Vec4{2, 0, 1, 1}, Vec4{2, 1, 3, 1}};
    const SurfacePoint p = evaluate(patch, 0.25, 0.5);
    // (1-s)(1-t)P00 + (1-s)t P01 + s(1-t) P10 + s t P11 at s = ¼, t = ½.
    expect_near(p.point, {0.5, 0.5, 0.5}, 1e-15);
    expect_near(p.du, {2, 0, 2}, 1e-15);    // (1-t)(P10-P00) + t(P11-P01)
    expect_near(p.dv, {0, 1, 0.5}, 1e-15);  // (1-s)(P01-P00) + s(P11-P10)
}

TEST(BezierEval, RationalQuarterCircleMidpointByHand) {
    BezierPatch patch;
    patch.degree_u = 2;
    const double c = std::sqrt(0.5);
    patch.control_points = {Vec4::from_point({1, 0, 0}, 1), Vec4::from_point({1, 0, 1}, 1),
                            Vec4::from_point({1, 1, 0}, c), Vec4::from_point({1, 1, 1}, c),
                            Vec4::from_point({0, 1, 0}, 1), Vec4::from_point({0, 1, 1}, 1)};
    const SurfacePoint p = evaluate(patch, 0.5, 0.75);
    expect_near(p.point, {c, c, 0.75}, 1e-15);
    expect_near(p.du, Vec3{-1, 1, 0} / (0.5 * (1 + c)), 1e-14);
    expect_near(unit_normal(patch, 0.5, 0.75), {c, c, 0}, 1e-15);
}

TEST(BezierEval, AgreesWithTheNurbsEvaluatorOnEverySpanOfTheTorus) {
    const NurbsSurface& torus = test::analytic_surface("torus_R3_r1");
    test::SeededRandom random(31);
    for (int k = 0; k < 4; ++k) {
        for (int l = 0; l < 4; ++l) {
            const BezierPatch patch = span_patch(torus, k, l);
            for (int n = 0; n < 100; ++n) {
                const double s = random.unit();
                const double t = random.unit();
                const SurfacePoint local = evaluate(patch, s, t);
                const SurfacePoint global = evaluate(torus, (k + s) / 4, (l + t) / 4);
                expect_near(local.point, global.point, 1e-14);
                // d/ds = d/du · du/ds with du/ds = ¼.
                expect_near(local.du, global.du * 0.25, 1e-13);
                expect_near(local.dv, global.dv * 0.25, 1e-13);
            }
        }
    }
}

TEST(BezierEval, DerivativesMatchFiniteDifferences) {
    test::SeededRandom random(32);
    BezierPatch patch;
    patch.degree_u = 3;
    patch.degree_v = 2;
    for (int k = 0; k < 12; ++k) {
        patch.control_points.push_back(Vec4::from_point(
            {random.unit(), random.unit(), random.unit()}, random.uniform(0.3, 3)));
    }
    const double h = 1e-6;
    for (int n = 0; n < 1000; ++n) {
        const double s = random.uniform(0.01, 0.99);
        const double t = random.uniform(0.01, 0.99);
        const SurfacePoint p = evaluate(patch, s, t);
        const Vec3 fd_s =
            (evaluate_point(patch, s + h, t) - evaluate_point(patch, s - h, t)) / (2 * h);
        const Vec3 fd_t =
            (evaluate_point(patch, s, t + h) - evaluate_point(patch, s, t - h)) / (2 * h);
        EXPECT_LT(norm(p.du - fd_s), 1e-6 * (1 + norm(p.du)));
        EXPECT_LT(norm(p.dv - fd_t), 1e-6 * (1 + norm(p.dv)));
    }
}

TEST(BezierEval, PolePatchNormalIsNeverNaNAndPointsAlongThePole) {
    const NurbsSurface& sphere = test::analytic_surface("sphere_r1");
    for (int k = 0; k < 4; ++k) {
        const BezierPatch south = span_patch(sphere, k, 0);  // t = 0 is the south pole
        const BezierPatch north = span_patch(sphere, k, 1);  // t = 1 is the north pole
        for (double s : {0.0, 0.5, 1.0}) {
            expect_near(unit_normal(south, s, 0.0), {0, 0, -1}, 1e-5);
            expect_near(unit_normal(north, s, 1.0), {0, 0, 1}, 1e-5);
        }
    }
}

TEST(BezierEval, WrongControlPointCountIsRefused) {
    BezierPatch patch;
    patch.degree_u = 2;
    patch.control_points.resize(4);
    EXPECT_THROW(evaluate(patch, 0.5, 0.5), InputError);
}

}  // namespace
}  // namespace lamina
