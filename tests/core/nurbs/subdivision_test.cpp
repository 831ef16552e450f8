// Specification of core/nurbs/subdivision: de Casteljau splits of rational
// Bezier patches; the children reproduce their parent over its halves.
#include "core/nurbs/subdivision.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/nurbs/bezier_decomposition.hpp"
#include "core/nurbs/bezier_eval.hpp"
#include "core/nurbs/builders.hpp"
#include "tests/core/nurbs/support/random.hpp"
#include "tests/core/nurbs/support/surface_size.hpp"

namespace lamina {
namespace {

BezierPatch random_patch(test::SeededRandom& random, int p, int q) {
    BezierPatch patch;
    patch.degree_u = p;
    patch.degree_v = q;
    for (int k = 0; k < (p + 1) * (q + 1); ++k) {
        patch.control_points.push_back(Vec4::from_point(
            {random.unit(), random.unit(), random.unit()}, random.uniform(0.3, 3)));
    }
    patch.domain = {0.2, 0.6, -1, 3};
    return patch;
}

// Child over [a, b] of the parent's local parameter in the split direction.
void expect_child_reproduces(const BezierPatch& parent, const BezierPatch& child, double a,
                             double b, bool along_u, test::SeededRandom& random) {
    double worst = 0;
    for (int k = 0; k < 300; ++k) {
        const double s = random.unit();
        const double t = random.unit();
        const double mapped = a + (b - a) * (along_u ? s : t);
        const Vec3 expected =
            along_u ? evaluate_point(parent, mapped, t) : evaluate_point(parent, s, mapped);
        worst = std::max(worst, distance(evaluate_point(child, s, t), expected));
    }
    EXPECT_LE(worst, 1e-12 * test::control_diagonal(parent));
}

TEST(Subdivision, ChildrenReproduceTheirParentInBothDirections) {
    test::SeededRandom random(91);
    for (int trial = 0; trial < 16; ++trial) {
        const BezierPatch parent = random_patch(random, 1 + trial % 4, 1 + trial / 4);
        const double at = trial % 2 == 0 ? 0.5 : random.uniform(0.05, 0.95);
        const auto [left, right] = split_u(parent, at);
        expect_child_reproduces(parent, left, 0, at, true, random);
        expect_child_reproduces(parent, right, at, 1, true, random);
        const auto [low, high] = split_v(parent, at);
        expect_child_reproduces(parent, low, 0, at, false, random);
        expect_child_reproduces(parent, high, at, 1, false, random);
    }
}

TEST(Subdivision, ChildrensDomainsAreThePartsOfTheParents) {
    test::SeededRandom random(92);
    const BezierPatch parent = random_patch(random, 2, 2);  // domain [0.2, 0.6] × [-1, 3]
    const auto [left, right] = split_u(parent);
    EXPECT_DOUBLE_EQ(left.domain.u0, 0.2);
    EXPECT_DOUBLE_EQ(left.domain.u1, 0.4);
    EXPECT_DOUBLE_EQ(right.domain.u0, 0.4);
    EXPECT_DOUBLE_EQ(right.domain.u1, 0.6);
    EXPECT_EQ(left.domain.v0, -1.0);
    EXPECT_EQ(right.domain.v1, 3.0);
    const auto [low, high] = split_v(parent, 0.25);
    EXPECT_DOUBLE_EQ(low.domain.v1, 0.0);
    EXPECT_DOUBLE_EQ(high.domain.v0, 0.0);
    EXPECT_EQ(low.domain.u0, 0.2);
    EXPECT_EQ(high.domain.u1, 0.6);
}

TEST(Subdivision, RepeatedSplitsOfASpherePatchStayOnTheSphere) {
    const auto patches = decompose_to_bezier(make_sphere({0, 0, 0}, 10).faces[0].surface);
    BezierPatch patch = patches[1];  // touches the north pole
    test::SeededRandom random(93);
    for (int level = 0; level < 12; ++level) {
        patch = level % 2 == 0 ? split_u(patch).second : split_v(patch).second;
        for (int k = 0; k < 50; ++k) {
            EXPECT_NEAR(norm(evaluate_point(patch, random.unit(), random.unit())), 10, 1e-11);
        }
        for (const Vec4& cp : patch.control_points) EXPECT_GT(cp.w, 0);
    }
}

TEST(Subdivision, SplitParameterMustBeInsideTheOpenInterval) {
    test::SeededRandom random(94);
    const BezierPatch patch = random_patch(random, 2, 1);
    EXPECT_THROW(split_u(patch, 0.0), InputError);
    EXPECT_THROW(split_u(patch, 1.0), InputError);
    EXPECT_THROW(split_v(patch, -0.5), InputError);
}

}  // namespace
}  // namespace lamina
