// Specification of core/nurbs/knot_insertion: inserting knots changes the
// representation, never the surface, and refuses impossible requests.
#include "core/nurbs/knot_insertion.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "core/nurbs/builders.hpp"
#include "core/nurbs/knot_vector.hpp"
#include "core/nurbs/surface_eval.hpp"
#include "tests/core/nurbs/support/random.hpp"
#include "tests/core/nurbs/support/sample_surfaces.hpp"
#include "tests/core/nurbs/support/surface_size.hpp"

namespace lamina {
namespace {

double max_deviation(const NurbsSurface& a, const NurbsSurface& b, test::SeededRandom& random) {
    double worst = 0;
    for (int k = 0; k < 500; ++k) {
        const double u = random.uniform(a.u_min(), a.u_max());
        const double v = random.uniform(a.v_min(), a.v_max());
        worst = std::max(worst, distance(evaluate_point(a, u, v), evaluate_point(b, u, v)));
    }
    return worst;
}

TEST(KnotInsertion, InsertedKnotsLeaveGeneralSurfacesUnchanged) {
    test::SeededRandom random(71);
    for (int trial = 0; trial < 24; ++trial) {
        const int p = 1 + trial % 4;
        const int q = 1 + (trial / 4) % 3;
        NurbsSurface s = test::random_surface(random, p, q, p + 1 + trial % 3, q + 2 + trial % 2);
        const NurbsSurface original = s;
        for (int n = 0; n < 3; ++n) {
            const double u = random.uniform(0.01, 0.99);
            const double v = random.uniform(0.01, 0.99);
            s = insert_knot_u(s, u, 1 + n % p);
            s = insert_knot_v(s, v, 1 + n % q);
        }
        EXPECT_LE(max_deviation(original, s, random), 1e-12 * test::control_diagonal(original))
            << "trial " << trial;
        EXPECT_NO_THROW(validate_knot_vector(s.knots_u, s.degree_u, s.rows, "knots_u"));
        EXPECT_NO_THROW(validate_knot_vector(s.knots_v, s.degree_v, s.cols, "knots_v"));
    }
}

TEST(KnotInsertion, InsertingAnExistingKnotRaisesItsMultiplicity) {
    test::SeededRandom random(72);
    // Interior knots_u: a double knot at [4], [5], then simple ones at [6], [7].
    const NurbsSurface s = test::random_surface(random, 3, 3, 8, 6);
    const double knot = s.knots_u[6];
    ASSERT_EQ(knot_multiplicity(s.knots_u, knot), 1);
    const NurbsSurface raised = insert_knot_u(s, knot, 2);
    EXPECT_EQ(knot_multiplicity(raised.knots_u, knot), 3);
    EXPECT_EQ(raised.rows, s.rows + 2);
    EXPECT_EQ(raised.cols, s.cols);
    EXPECT_EQ(raised.knots_v, s.knots_v);
    EXPECT_LE(max_deviation(s, raised, random), 1e-12 * test::control_diagonal(s));
    // The quadratic circle's knot ¼ is already at full multiplicity.
    const NurbsSurface torus = make_torus({0, 0, 0}, 3, 1).faces[0].surface;
    EXPECT_THROW(insert_knot_u(torus, 0.25, 1), InputError);
}

TEST(KnotInsertion, ExactSolidsStayOnTheirShape) {
    const NurbsSurface sphere = make_sphere({1, 2, 3}, 7).faces[0].surface;
    const NurbsSurface refined = insert_knot_v(insert_knot_u(sphere, 0.1, 2), 0.3, 1);
    test::SeededRandom random(73);
    for (int k = 0; k < 2000; ++k) {
        const Vec3 p = evaluate_point(refined, random.unit(), random.unit());
        EXPECT_NEAR(distance(p, {1, 2, 3}), 7, 1e-12 * 7);
    }
    for (const WeightedPoint& cp : refined.control_points) EXPECT_GT(cp.weight, 0);
}

TEST(KnotInsertion, ZeroTimesReturnsTheSurfaceUnchanged) {
    const NurbsSurface sphere = make_sphere({0, 0, 0}, 1).faces[0].surface;
    const NurbsSurface same = insert_knot_u(sphere, 0.3, 0);
    EXPECT_EQ(same.knots_u, sphere.knots_u);
    EXPECT_EQ(same.control_points, sphere.control_points);
}

std::string error_of(double u, int times) {
    const NurbsSurface cylinder = make_cylinder({0, 0, 0}, {0, 0, 1}, 1).faces[0].surface;
    try {
        insert_knot_u(cylinder, u, times);
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

TEST(KnotInsertion, ImpossibleRequestsAreRefusedWithTheReason) {
    EXPECT_NE(error_of(0.0, 1).find("not inside the open domain"), std::string::npos);
    EXPECT_NE(error_of(1.5, 1).find("not inside the open domain"), std::string::npos);
    EXPECT_NE(error_of(0.3, 3).find("above the degree 2"), std::string::npos);
    EXPECT_EQ(error_of(0.3, 2), "");
}

}  // namespace
}  // namespace lamina
