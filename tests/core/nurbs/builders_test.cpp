// Specification of core/nurbs/builders: every builder's faces lie on the
// analytic solid, face out of it (also at poles, apexes and disk centres),
// enclose its volume, agree with the independently generated shared file,
// and bad dimensions are refused naming the field.
#include "core/nurbs/builders.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "core/nurbs/surface_eval.hpp"
#include "core/nurbs/transform.hpp"
#include "tests/core/nurbs/support/analytic_solids.hpp"
#include "tests/core/nurbs/support/builder_cases.hpp"
#include "tests/core/nurbs/support/random.hpp"
#include "tests/core/nurbs/support/solid_checks.hpp"

namespace lamina {
namespace {

constexpr int kSamplesPerFace = 3000;

bool finite(Vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

TEST(Builders, EveryFaceLiesOnItsAnalyticShape) {
    test::SeededRandom random(41);
    for (const test::SolidCase& solid : test::builder_cases()) {
        SCOPED_TRACE(solid.label);
        for (int f = 0; f < static_cast<int>(solid.body.faces.size()); ++f) {
            const NurbsSurface& s = solid.body.faces[static_cast<std::size_t>(f)].surface;
            double worst = 0;
            for (int k = 0; k < kSamplesPerFace; ++k) {
                const auto [u, v] = test::random_parameters(random, s);
                worst = std::max(worst, solid.off_shape(f, evaluate_point(s, u, v)));
            }
            EXPECT_LE(worst, 1e-9 * solid.size) << "face " << f;
        }
    }
}

TEST(Builders, NormalsEqualTheAnalyticOutwardNormal) {
    test::SeededRandom random(42);
    for (const test::SolidCase& solid : test::builder_cases()) {
        SCOPED_TRACE(solid.label);
        for (int f = 0; f < static_cast<int>(solid.body.faces.size()); ++f) {
            const Face& face = solid.body.faces[static_cast<std::size_t>(f)];
            double worst = 0;
            for (int k = 0; k < kSamplesPerFace; ++k) {
                const auto [u, v] = test::random_parameters(random, face.surface);
                const Vec3 p = evaluate_point(face.surface, u, v);
                worst =
                    std::max(worst, norm(test::outward_normal(face, u, v) - solid.outward(f, p)));
            }
            EXPECT_LE(worst, 1e-8) << "face " << f;
        }
    }
}

TEST(Builders, StepAlongTheNormalLeavesTheSolidAndAgainstItEntersIt) {
    test::SeededRandom random(43);
    for (const test::SolidCase& solid : test::builder_cases()) {
        SCOPED_TRACE(solid.label);
        const double step = 1e-6 * solid.size;
        for (int f = 0; f < static_cast<int>(solid.body.faces.size()); ++f) {
            const Face& face = solid.body.faces[static_cast<std::size_t>(f)];
            int wrong = 0;
            for (int k = 0; k < 500; ++k) {
                const auto [u, v] = test::random_parameters(random, face.surface);
                const Vec3 p = evaluate_point(face.surface, u, v);
                const Vec3 n = test::outward_normal(face, u, v);
                if (solid.inside(p + n * step) || !solid.inside(p - n * step)) ++wrong;
            }
            EXPECT_EQ(wrong, 0) << "face " << f;
        }
    }
}

// Parameters on the edges of the domain, where poles, apexes and disk centres are.
TEST(Builders, NormalsOnDegenerateEdgesAreFiniteAndOutward) {
    for (const test::SolidCase& solid : test::builder_cases()) {
        SCOPED_TRACE(solid.label);
        for (int f = 0; f < static_cast<int>(solid.body.faces.size()); ++f) {
            const Face& face = solid.body.faces[static_cast<std::size_t>(f)];
            const NurbsSurface& s = face.surface;
            for (double a : {0.0, 0.3, 0.5, 1.0}) {
                for (double b : {0.0, 1.0}) {
                    for (bool edge_in_v : {true, false}) {
                        const double u = edge_in_v ? a : b;
                        const double v = edge_in_v ? b : a;
                        const Vec3 n = test::outward_normal(face, u, v);
                        ASSERT_TRUE(finite(n)) << "face " << f << " at " << u << ", " << v;
                        EXPECT_NEAR(norm(n), 1.0, 1e-12);
                        // The analytic normal just inside the domain (defined even at an apex).
                        const double ui = u + (u < 0.5 ? 1e-7 : -1e-7) * (s.u_max() - s.u_min());
                        const double vi = v + (v < 0.5 ? 1e-7 : -1e-7) * (s.v_max() - s.v_min());
                        const Vec3 expected = solid.outward(f, evaluate_point(s, ui, vi));
                        EXPECT_LT(norm(n - expected), 1e-4)
                            << "face " << f << " at " << u << ", " << v;
                    }
                }
            }
        }
    }
}

TEST(Builders, FacesEncloseTheAnalyticVolume) {
    for (const test::SolidCase& solid : test::builder_cases()) {
        EXPECT_NEAR(test::enclosed_volume(solid.body), solid.volume, 1e-9 * solid.volume)
            << solid.label;
    }
}

TEST(Builders, VolumeIntegratorAgreesOnTheSharedFilesClosedCylinder) {
    const NurbsSurface& closed =
        test::analytic_surface("cylinder_closed_r1.5_h4_one_surface_with_caps");
    EXPECT_NEAR(test::enclosed_volume(closed), std::numbers::pi * 1.5 * 1.5 * 4, 1e-10);
}

// Same construction as the independent generator: the same (u, v) gives the same point.
void expect_same_parametrisation(const NurbsSurface& built, const NurbsSurface& reference,
                                 double size) {
    test::SeededRandom random(44);
    double worst = 0;
    for (int k = 0; k < 2000; ++k) {
        const auto [u, v] = test::random_parameters(random, reference);
        worst =
            std::max(worst, distance(evaluate_point(built, u, v), evaluate_point(reference, u, v)));
    }
    EXPECT_LE(worst, 1e-12 * size);
}

TEST(Builders, AgreeWithTheSharedAnalyticSolids) {
    {
        SCOPED_TRACE("sphere");
        expect_same_parametrisation(make_sphere({0, 0, 0}, 1).faces[0].surface,
                                    test::analytic_surface("sphere_r1"), 1);
        expect_same_parametrisation(make_sphere({0, 0, 1}, 1).faces[0].surface,
                                    test::analytic_surface("sphere_r1_resting_on_z0"), 1);
    }
    {
        SCOPED_TRACE("torus");
        expect_same_parametrisation(make_torus({0, 0, 0}, 3, 1).faces[0].surface,
                                    test::analytic_surface("torus_R3_r1"), 4);
        expect_same_parametrisation(make_torus({0, 0, 1}, 3, 1).faces[0].surface,
                                    test::analytic_surface("torus_R3_r1_resting_on_z0"), 4);
    }
    {
        SCOPED_TRACE("cone");
        const Body cone = make_cone({0, 0, 0}, 2, 3);
        expect_same_parametrisation(cone.faces[0].surface,
                                    test::analytic_surface("cone_lateral_r2_h3_apex_up"), 3);
        expect_same_parametrisation(cone.faces[1].surface,
                                    test::analytic_surface("cone_base_disk_r2_z0"), 3);
    }
    {
        SCOPED_TRACE("cylinder");
        const Body cylinder = make_cylinder({0, 0, 0}, {0, 0, 4}, 1.5);
        expect_same_parametrisation(cylinder.faces[0].surface,
                                    test::analytic_surface("cylinder_wall_r1.5_h4"), 4);
        expect_same_parametrisation(cylinder.faces[1].surface,
                                    test::analytic_surface("cylinder_cap_bottom_r1.5_z0"), 4);
    }
}

TEST(Builders, SharedFilesTopCapAndSideCylinderLieOnTheBuiltSolids) {
    // Parametrised differently from the builder (v from the rim inwards), so
    // compare as point sets with normals.
    const test::SolidCase upright = test::cylinder_case({0, 0, 0}, {0, 0, 4}, 1.5);
    const NurbsSurface& top = test::analytic_surface("cylinder_cap_top_r1.5_z4");
    const test::SolidCase lying = test::cylinder_case({0, 0, 1.5}, {4, 0, 1.5}, 1.5);
    const NurbsSurface& side =
        test::analytic_surface("cylinder_closed_on_side_axis_x_r1.5_len4_resting_on_z0");
    test::SeededRandom random(45);
    for (int k = 0; k < 2000; ++k) {
        const auto [u, v] = test::random_parameters(random, top);
        const Vec3 p = evaluate_point(top, u, v);
        EXPECT_LE(upright.off_shape(2, p), 1e-12);
        EXPECT_LT(norm(unit_normal(top, u, v) - upright.outward(2, p)), 1e-12);
        const auto [a, b] = test::random_parameters(random, side);
        const Vec3 q = evaluate_point(side, a, b);
        const double off =
            std::min({lying.off_shape(0, q), lying.off_shape(1, q), lying.off_shape(2, q)});
        EXPECT_LE(off, 1e-12);
    }
    const Body built = make_cylinder({0, 0, 1.5}, {4, 0, 1.5}, 1.5);
    EXPECT_NEAR(test::enclosed_volume(built), test::enclosed_volume(side), 1e-10);
}

TEST(Builders, HollowSphereInnerFaceIsReversedAndFacesTheCentre) {
    const Body shell = make_hollow_sphere({0, 0, 20}, 20, 15);
    ASSERT_EQ(shell.faces.size(), 2u);
    EXPECT_FALSE(shell.faces[0].reversed);
    EXPECT_TRUE(shell.faces[1].reversed);
    const Vec3 p = evaluate_point(shell.faces[1].surface, 0.1, 0.5);  // on the equator
    const Vec3 n = test::outward_normal(shell.faces[1], 0.1, 0.5);
    EXPECT_GT(dot(n, Vec3{0, 0, 20} - p), 14.999);
}

TEST(Builders, StepFaceIsSplitIntoRectanglesAroundTheUpperBlock) {
    const Body stepped = make_stepped_block({-20, -20, 0}, {40, 40, 10}, {20, 20, 10});
    ASSERT_EQ(stepped.faces.size(), 14u);
    double step_area = 0;
    for (const Face& face : stepped.faces) {
        const SurfacePoint p = evaluate(face.surface, 0.5, 0.5);
        if (std::abs(p.point.z - 10) < 1e-12 &&
            std::abs(test::outward_normal(face, 0.5, 0.5).z - 1) < 1e-12) {
            step_area += norm(cross(p.du, p.dv));  // bilinear flat rectangles: constant
        }
    }
    EXPECT_NEAR(step_area, 40 * 40 - 20 * 20, 1e-9);
}

std::string error_of(const std::function<void()>& build) {
    try {
        build();
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

TEST(Builders, BadDimensionsAreRefusedNamingTheField) {
    EXPECT_NE(error_of([] {
                  make_sphere({0, 0, 0}, -1);
              }).find("make_sphere: radius"),
              std::string::npos);
    EXPECT_NE(error_of([] { make_sphere({0, 0, NAN}, 1); }).find("center"), std::string::npos);
    EXPECT_NE(error_of([] {
                  make_torus({0, 0, 0}, 5, 5);
              }).find("minor_radius"),
              std::string::npos);
    EXPECT_NE(error_of([] { make_cone({0, 0, 0}, 2, 0); }).find("height"), std::string::npos);
    EXPECT_NE(error_of([] {
                  make_cylinder({1, 2, 3}, {1, 2, 3}, 1);
              }).find("axis_start and axis_end"),
              std::string::npos);
    EXPECT_NE(error_of([] {
                  make_box({0, 0, 0}, {1, -1, 1});
              }).find("max - min"),
              std::string::npos);
    EXPECT_NE(error_of([] {
                  make_stepped_block({0, 0, 0}, {4, 4, 1}, {4, 2, 1});
              }).find("top_size"),
              std::string::npos);
    EXPECT_NE(error_of([] {
                  make_hollow_sphere({0, 0, 0}, 10, 12);
              }).find("inner_radius"),
              std::string::npos);
}

TEST(Builders, BodiesCarryTheirNames) {
    EXPECT_EQ(make_sphere({0, 0, 0}, 1).name, "sphere");
    EXPECT_EQ(make_box({0, 0, 0}, {1, 1, 1}, "crate").name, "crate");
}

}  // namespace
}  // namespace lamina
