// Specification of core/nurbs/transform: translating, rotating and scaling
// bodies and models moves the exact shape, keeps its orientation, and
// refuses degenerate parameters.
#include "core/nurbs/transform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/nurbs/builders.hpp"
#include "core/nurbs/surface_eval.hpp"
#include "tests/core/nurbs/support/builder_cases.hpp"
#include "tests/core/nurbs/support/random.hpp"
#include "tests/core/nurbs/support/solid_checks.hpp"

namespace lamina {
namespace {

constexpr double kPi = std::numbers::pi;

// Every face of `body` lies on `expected`'s analytic faces and faces out of it.
void expect_body_is(const Body& body, const test::SolidCase& expected) {
    ASSERT_EQ(body.faces.size(), expected.body.faces.size());
    test::SeededRandom random(61);
    for (int f = 0; f < static_cast<int>(body.faces.size()); ++f) {
        const Face& face = body.faces[static_cast<std::size_t>(f)];
        for (int k = 0; k < 1000; ++k) {
            const auto [u, v] = test::random_parameters(random, face.surface);
            const Vec3 p = evaluate_point(face.surface, u, v);
            EXPECT_LE(expected.off_shape(f, p), 1e-9 * expected.size);
            EXPECT_LT(norm(test::outward_normal(face, u, v) - expected.outward(f, p)), 1e-8);
        }
    }
}

TEST(Transform, TranslatedSphereIsTheSphereAboutTheMovedCentre) {
    expect_body_is(translated(make_sphere({1, 2, 3}, 5), {10, -4, 0.5}),
                   test::sphere_case({11, -2, 3.5}, 5));
}

TEST(Transform, RotatedCylinderIsTheCylinderOnTheRotatedAxis) {
    // A quarter turn about z through (1, 0, 0) takes (1,0,0)+(t,0,0) to (1,0,0)+(0,t,0).
    const Body rotated_body =
        rotated(make_cylinder({1, 0, 0}, {11, 0, 0}, 2), {0, 0, 1}, kPi / 2, {1, 0, 0});
    expect_body_is(rotated_body, test::cylinder_case({1, 0, 0}, {1, 10, 0}, 2));
}

TEST(Transform, RotationAboutASkewAxisKeepsVolumeAndOrientation) {
    const Body box = make_box({0, 0, 0}, {3, 2, 1});
    const Body turned = rotated(box, {1, 1, 1}, 0.7, {5, 5, 5});
    EXPECT_NEAR(test::enclosed_volume(turned), 6, 1e-9);
    // A full turn is the identity.
    const Body full = rotated(box, {1, -2, 0.5}, 2 * kPi, {1, 1, 1});
    for (std::size_t f = 0; f < box.faces.size(); ++f) {
        for (std::size_t k = 0; k < box.faces[f].surface.control_points.size(); ++k) {
            EXPECT_LT(distance(full.faces[f].surface.control_points[k].point,
                               box.faces[f].surface.control_points[k].point),
                      1e-13);
        }
    }
}

TEST(Transform, ScalingAboutAPointScalesTheVolumeByTheCube) {
    const Body torus = make_torus({0, 0, 0}, 4, 1);
    const Body big = scaled(torus, 2.5, {1, 1, 1});
    EXPECT_NEAR(test::enclosed_volume(big), 2.5 * 2.5 * 2.5 * 2 * kPi * kPi * 4, 1e-8);
    const Body half = scaled(make_sphere({2, 2, 2}, 4), 0.5, {2, 2, 2});
    expect_body_is(half, test::sphere_case({2, 2, 2}, 2));
}

TEST(Transform, WeightsReversedFlagsAndTrimLoopsAreKept) {
    Body shell = make_hollow_sphere({0, 0, 0}, 3, 2);
    shell.faces[0].trim = {{{0, 0}, {1, 0}, {1, 1}}};
    const Body moved = rotated(translated(shell, {1, 2, 3}), {0, 1, 0}, 1.0);
    for (std::size_t f = 0; f < shell.faces.size(); ++f) {
        EXPECT_EQ(moved.faces[f].reversed, shell.faces[f].reversed);
        EXPECT_EQ(moved.faces[f].trim, shell.faces[f].trim);
        for (std::size_t k = 0; k < shell.faces[f].surface.control_points.size(); ++k) {
            EXPECT_EQ(moved.faces[f].surface.control_points[k].weight,
                      shell.faces[f].surface.control_points[k].weight);
        }
    }
    EXPECT_EQ(moved.name, shell.name);
}

TEST(Transform, ModelTransformsApplyToEveryBody) {
    Model model;
    model.bodies = {make_sphere({0, 0, 0}, 1, "a"), make_sphere({5, 0, 0}, 1, "b")};
    const Model moved = scaled(rotated(translated(model, {0, 0, 1}), {0, 0, 1}, kPi), 2);
    ASSERT_EQ(moved.bodies.size(), 2u);
    EXPECT_EQ(moved.units, model.units);
    expect_body_is(moved.bodies[0], test::sphere_case({0, 0, 2}, 2));
    expect_body_is(moved.bodies[1], test::sphere_case({-10, 0, 2}, 2));
}

TEST(Transform, DegenerateParametersAreRefused) {
    const Body sphere = make_sphere({0, 0, 0}, 1);
    EXPECT_THROW(rotated(sphere, {0, 0, 0}, 1.0), InputError);
    EXPECT_THROW(scaled(sphere, 0), InputError);
    EXPECT_THROW(scaled(sphere, -2), InputError);
    EXPECT_THROW(translated(sphere, {NAN, 0, 0}), InputError);
    EXPECT_THROW(rotated(Model{}, {0, 0, 0}, 1.0), InputError);
}

}  // namespace
}  // namespace lamina
