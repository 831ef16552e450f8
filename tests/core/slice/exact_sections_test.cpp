// The analytic oracle itself is checked against closed-form values, so that a
// special-case test failing means the slicer is wrong, not the oracle; and
// the comparison is checked to catch each kind of mistake a slicer can make.
#include "tests/core/slice/support/exact_sections.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/core/slice/support/section_metrics.hpp"

namespace lamina::testing {
namespace {

constexpr double kPi = std::numbers::pi;

Ring polygon_on_circle(Vec2 c, double r, int n, bool clockwise = false) {
    Ring ring;
    for (int k = 0; k < n; ++k) {
        const double a = 2 * kPi * k / n * (clockwise ? -1 : 1);
        ring.push_back(c + Vec2{std::cos(a), std::sin(a)} * r);
    }
    return ring;
}

TEST(ExactSections, SphereJustAboveItsBottomPoleIsADiscOfRadiusSqrt2RDz) {
    const ExactSection s = exact_section(SolidKind::sphere, 1e-3);
    ASSERT_EQ(s.regions.size(), 1u);
    const double rho2 = 2 * 20 * 1e-3 - 1e-6;
    EXPECT_NEAR(s.regions[0].area(), kPi * rho2, 1e-12);
    EXPECT_NEAR(s.regions[0].outer.length(), 2 * kPi * std::sqrt(rho2), 1e-12);
    ASSERT_TRUE(s.regions[0].thin.has_value());
    EXPECT_NEAR(s.regions[0].thin->thickness, std::sqrt(rho2), 1e-12);
    EXPECT_TRUE(s.touches.empty());
}

TEST(ExactSections, PolesAreRequiredAtTheirHeightAndToleratedJustOutside) {
    const ExactSection top = exact_section(SolidKind::sphere, 40);
    ASSERT_EQ(top.touches.size(), 1u);
    EXPECT_EQ(top.touches[0].type, TouchType::point);
    EXPECT_EQ(top.touches[0].side, MaterialSide::below);
    EXPECT_TRUE(top.regions.empty());
    const ExactSection below = exact_section(SolidKind::sphere, -1e-3);
    EXPECT_TRUE(below.touches.empty());
    ASSERT_EQ(below.tolerated_touches.size(), 1u);
    EXPECT_EQ(below.tolerated_touches[0].side, MaterialSide::above);
    EXPECT_NEAR(below.tolerated_touches[0].gap, 1e-3, 1e-12);
}

TEST(ExactSections, TorusIsAnAnnulusBetweenItsCurveTouches) {
    const ExactSection bed = exact_section(SolidKind::torus, 0);
    ASSERT_EQ(bed.touches.size(), 1u);
    EXPECT_EQ(bed.touches[0].type, TouchType::curve);
    EXPECT_EQ(bed.touches[0].side, MaterialSide::above);
    EXPECT_TRUE(bed.regions.empty());
    const ExactSection mid = exact_section(SolidKind::torus, 5);
    ASSERT_EQ(mid.regions.size(), 1u);
    ASSERT_EQ(mid.regions[0].holes.size(), 1u);
    EXPECT_NEAR(mid.regions[0].area(), kPi * (25.0 * 25.0 - 15.0 * 15.0), 1e-9);
}

TEST(ExactSections, TwoSpheresMergeIntoOneLensUnionAboveTheirWaistTangency) {
    const double tangency = 15 - std::sqrt(125.0);
    EXPECT_EQ(exact_section(SolidKind::two_spheres, tangency - 1e-3).regions.size(), 2u);
    EXPECT_TRUE(exact_section(SolidKind::two_spheres, tangency).regions_may_merge);
    const ExactSection waist = exact_section(SolidKind::two_spheres, 15);
    ASSERT_EQ(waist.regions.size(), 1u);
    // Union of two discs r=15 at distance 20: 2πr² − (2r²·acos(d/2r) − (d/2)·√(4r² − d²)).
    const double r = 15, d = 20;
    const double overlap = 2 * r * r * std::acos(d / (2 * r)) - d / 2 * std::sqrt(4 * r * r - d * d);
    EXPECT_NEAR(waist.regions[0].area(), 2 * kPi * r * r - overlap, 1e-9);
}

TEST(ExactSections, HollowSphereHasAHoleBetweenTheVoidsPoles) {
    const ExactSection s = exact_section(SolidKind::hollow_sphere, 20);
    ASSERT_EQ(s.regions.size(), 1u);
    ASSERT_EQ(s.regions[0].holes.size(), 1u);
    EXPECT_NEAR(s.regions[0].area(), kPi * (400.0 - 225.0), 1e-9);
    const ExactSection void_bottom = exact_section(SolidKind::hollow_sphere, 5);
    ASSERT_EQ(void_bottom.touches.size(), 1u);
    EXPECT_EQ(void_bottom.touches[0].side, MaterialSide::below);
    EXPECT_EQ(exact_section(SolidKind::hollow_sphere, 35).touches.at(0).side, MaterialSide::above);
}

TEST(ExactSections, PlanarFlagOnlyWhereAFaceLiesInThePlane) {
    EXPECT_TRUE(exact_section(SolidKind::stepped_one_body, 10).regions.at(0).planar);
    EXPECT_NEAR(exact_section(SolidKind::stepped_one_body, 10).regions.at(0).area(), 1600, 1e-9);
    EXPECT_FALSE(exact_section(SolidKind::stepped_one_body, 10 + 1e-3).regions.at(0).planar);
    EXPECT_NEAR(exact_section(SolidKind::stepped_one_body, 10 + 1e-3).regions.at(0).area(), 400, 1e-9);
    EXPECT_TRUE(exact_section(SolidKind::box, 20 + 1e-3).regions.empty());
}

TEST(ExactSections, PlacementMovesTheSectionLikeTheSolid) {
    const Placement p{0.6, {7.25, -3.5, 2.75}};
    const ExactSection here = exact_section(SolidKind::box, 9.1);
    const ExactSection there = exact_section(SolidKind::box, 9.1 + 2.75, p);
    ASSERT_EQ(there.regions.size(), 1u);
    EXPECT_NEAR(there.regions[0].area(), here.regions[0].area(), 1e-9);
    const Vec2 corner = p.apply({20, 15});
    EXPECT_LT(there.regions[0].outer.distance(corner), 1e-12);
    const ExactSection pole = exact_section(SolidKind::sphere, 42.75, p);
    ASSERT_EQ(pole.touches.size(), 1u);
    EXPECT_LT(distance(pole.touches[0].points[0], Vec2{7.25, -3.5}), 1e-12);
}

TEST(SectionMetrics, AFineInscribedPolygonAgrees) {
    Layer layer;
    layer.z = 20;
    Region disc;
    disc.outer = polygon_on_circle({0, 0}, 20, 2000);  // chord error 20·(1 − cos(π/2000)) ≈ 2.5e-5
    layer.regions.push_back(disc);
    EXPECT_EQ(compare_layer(layer, exact_section(SolidKind::sphere, 20), 0.005), std::vector<std::string>{});
}

TEST(SectionMetrics, NamesEachKindOfMistake) {
    const ExactSection exact = exact_section(SolidKind::sphere, 20);
    Layer shifted;
    Region off;
    off.outer = polygon_on_circle({0.05, 0}, 20, 2000);
    shifted.regions.push_back(off);
    const auto shifted_problems = compare_layer(shifted, exact, 0.02);
    ASSERT_FALSE(shifted_problems.empty());
    EXPECT_NE(shifted_problems[0].find("Hausdorff distance 0.05"), std::string::npos) << shifted_problems[0];

    Layer clockwise;
    Region cw;
    cw.outer = polygon_on_circle({0, 0}, 20, 2000, true);
    clockwise.regions.push_back(cw);
    EXPECT_NE(compare_layer(clockwise, exact, 0.02).at(0).find("not counter-clockwise"), std::string::npos);

    Layer extra = shifted;
    extra.regions[0].outer = polygon_on_circle({0, 0}, 20, 2000);
    extra.touches.push_back({TouchType::point, MaterialSide::below, {{0, 0}}});
    EXPECT_NE(compare_layer(extra, exact, 0.02).at(0).find("unexpected point touch"), std::string::npos);

    Layer nothing;
    EXPECT_NE(compare_layer(nothing, exact, 0.02).at(0).find("missing region"), std::string::npos);
    const auto pole = compare_layer(nothing, exact_section(SolidKind::sphere, 40), 0.02);
    ASSERT_EQ(pole.size(), 1u);
    EXPECT_NE(pole[0].find("missing point touch (material below) at (0, 0)"), std::string::npos) << pole[0];
}

TEST(SectionMetrics, AThinRegionMayBeReportedAsItsTouchOnlyWhenThinnerThanTau) {
    const ExactSection s = exact_section(SolidKind::sphere, 1e-3);  // disc r ≈ 0.2
    Layer as_touch;
    as_touch.touches.push_back({TouchType::point, MaterialSide::above, {{0.01, 0}}});
    EXPECT_EQ(compare_layer(as_touch, s, 0.2), std::vector<std::string>{});
    EXPECT_FALSE(compare_layer(as_touch, s, 0.1).empty());
}

TEST(SectionMetrics, AreaMustStayWithinTheTauBand) {
    Layer layer;
    Region disc;
    disc.outer = polygon_on_circle({0, 0}, 20 - 0.015, 4000);
    layer.regions.push_back(disc);
    const ExactSection exact = exact_section(SolidKind::sphere, 20);
    EXPECT_EQ(compare_layer(layer, exact, 0.02), std::vector<std::string>{});
    disc.outer = polygon_on_circle({0, 0}, 20 - 0.05, 4000);  // area off by 2π·20·0.05 > 2τ·2π·20
    layer.regions = {disc};
    const auto problems = compare_layer(layer, exact, 0.02);
    ASSERT_EQ(problems.size(), 3u);  // Hausdorff both ways, and the area
    EXPECT_NE(problems[2].find("area"), std::string::npos) << problems[2];
}

}  // namespace
}  // namespace lamina::testing
