// Specification of core/nurbs/revolution: surfaces of revolution of rational
// profiles about any axis, their orientation rule, seams, disks, and the
// errors for bad profiles.
#include "core/nurbs/revolution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "core/nurbs/surface_eval.hpp"
#include "tests/core/nurbs/support/random.hpp"

namespace lamina {
namespace {

// A frustum-like band: the segment from radius 2 at height 1 to radius 5 at height 4.
const RationalProfile kSegment{1, {0, 0, 1, 1}, {{{2, 0, 1}, 1}, {{5, 0, 4}, 1}}};

struct AxisFrame {
    Vec3 origin, direction;  // direction: unit
};

double height_along(const AxisFrame& axis, Vec3 p) {
    return dot(p - axis.origin, axis.direction);
}
Vec3 radial(const AxisFrame& axis, Vec3 p) {
    return (p - axis.origin) - axis.direction * height_along(axis, p);
}

TEST(Revolution, LinearProfileSweepsAFrustumAboutASkewAxis) {
    const AxisFrame axis{{1, -2, 3}, Vec3{1, 2, 2} / 3.0};
    const NurbsSurface s = make_revolution(kSegment, axis.origin, axis.direction * 7.0);
    test::SeededRandom random(51);
    for (int k = 0; k < 3000; ++k) {
        const double u = random.unit();
        const double v = random.unit();
        const Vec3 p = evaluate_point(s, u, v);
        EXPECT_NEAR(height_along(axis, p), 1 + 3 * v, 1e-12);
        EXPECT_NEAR(norm(radial(axis, p)), 2 + 3 * v, 1e-12);
    }
}

TEST(Revolution, QuarterKnotsAndArcMidpointsAreAtMultiplesOfFortyFiveDegrees) {
    const NurbsSurface s = make_revolution(kSegment, {0, 0, 0}, {0, 0, 1});
    for (int k = 0; k <= 8; ++k) {
        const Vec3 p = evaluate_point(s, k / 8.0, 0.0);
        const double angle = k * std::numbers::pi / 4;
        EXPECT_NEAR(p.x, 2 * std::cos(angle), 1e-14) << k;
        EXPECT_NEAR(p.y, 2 * std::sin(angle), 1e-14) << k;
    }
}

TEST(Revolution, RationalProfileArcSweepsASphere) {
    // A quarter circle of radius 3 from the equator to the pole, weights 1, √2/2, 1.
    const RationalProfile arc{
        2, {0, 0, 0, 1, 1, 1}, {{{3, 0, 0}, 1}, {{3, 0, 3}, std::sqrt(0.5)}, {{0, 0, 3}, 1}}};
    const NurbsSurface s = make_revolution(arc, {0, 0, 0}, {0, 1, 0});
    test::SeededRandom random(52);
    for (int k = 0; k < 3000; ++k) {
        const Vec3 p = evaluate_point(s, random.unit(), random.unit());
        EXPECT_NEAR(norm(p), 3, 1e-13);
        EXPECT_GE(p.y, -1e-13);  // the upper hemisphere about +y
    }
}

TEST(Revolution, NormalIsOnTheRightOfTheProfilesDirectionOfTravel) {
    // Travelling up the axis at positive radius: facing away from the axis.
    const NurbsSurface up =
        make_revolution({1, {0, 0, 1, 1}, {{{2, 0, 0}, 1}, {{2, 0, 5}, 1}}}, {0, 0, 0}, {0, 0, 1});
    EXPECT_NEAR(dot(unit_normal(up, 0.0, 0.5), Vec3{1, 0, 0}), 1, 1e-14);
    // Travelling outwards from the axis: facing down the axis.
    const NurbsSurface out =
        make_revolution({1, {0, 0, 1, 1}, {{{0, 0, 0}, 1}, {{2, 0, 0}, 1}}}, {0, 0, 0}, {0, 0, 1});
    EXPECT_NEAR(dot(unit_normal(out, 0.3, 0.5), Vec3{0, 0, -1}), 1, 1e-14);
}

TEST(Revolution, SeamIsTheLeastAlignedWorldAxisAndTheSameForOppositeAxes) {
    const Vec3 z_seam = revolution_seam_direction({0, 0, 1});
    EXPECT_EQ(z_seam, (Vec3{1, 0, 0}));
    EXPECT_EQ(revolution_seam_direction({0, 0, -2}), z_seam);
    const Vec3 x_seam = revolution_seam_direction({3, 0, 0});
    EXPECT_EQ(x_seam, (Vec3{0, 1, 0}));
    const Vec3 skew{1, 2, 3};
    const Vec3 seam = revolution_seam_direction(skew);
    EXPECT_NEAR(dot(seam, skew), 0, 1e-15);
    EXPECT_NEAR(norm(seam), 1, 1e-15);
    EXPECT_EQ(revolution_seam_direction(-skew), seam);
}

TEST(Revolution, DiskLiesInItsPlaneAndFacesAlongItsNormal) {
    const Vec3 center{1, 2, 3};
    const Vec3 normal = Vec3{-2, 1, 2} / 3.0;
    const NurbsSurface disk = make_disk(center, normal * 5.0, 4);
    test::SeededRandom random(53);
    for (int k = 0; k < 3000; ++k) {
        const double u = random.unit();
        const double v = random.unit();
        const Vec3 p = evaluate_point(disk, u, v);
        EXPECT_NEAR(dot(p - center, normal), 0, 1e-13);
        EXPECT_NEAR(distance(p, center), 4 * v, 1e-13);
        EXPECT_NEAR(dot(unit_normal(disk, u, v), normal), 1, 1e-13);
    }
    EXPECT_NEAR(dot(unit_normal(disk, 0.2, 0.0), normal), 1, 1e-13);  // the centre row
}

std::string error_of(const RationalProfile& profile, Vec3 direction = {0, 0, 1}) {
    try {
        make_revolution(profile, {0, 0, 0}, direction);
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

TEST(Revolution, BadProfilesAreRefusedNamingTheField) {
    RationalProfile negative = kSegment;
    negative.points[1].point.x = -1;
    EXPECT_NE(error_of(negative).find("revolution profile points[1].x"), std::string::npos);
    RationalProfile weightless = kSegment;
    weightless.points[0].weight = 0;
    EXPECT_NE(error_of(weightless).find("revolution profile points[0].weight"), std::string::npos);
    RationalProfile short_knots = kSegment;
    short_knots.knots = {0, 0, 1};
    EXPECT_NE(error_of(short_knots).find("revolution profile knots"), std::string::npos);
    EXPECT_NE(error_of(kSegment, {0, 0, 0}).find("axis direction"), std::string::npos);
    EXPECT_THROW(make_disk({0, 0, 0}, {0, 0, 1}, 0), InputError);
}

}  // namespace
}  // namespace lamina
