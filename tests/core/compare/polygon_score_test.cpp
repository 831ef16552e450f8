// Scoring a layer against a polygon section (bench/compare/lib/polygon_score),
// as the STEP models and the other slicers are scored: the right layer has
// no topology errors and no distance; a missing hole, a split region, a
// spurious region and a wrong planar flag are each named; the Hausdorff
// distance is the farthest either outline gets from the other.
#include <gtest/gtest.h>

#include "bench/compare/lib/polygon_score.hpp"

namespace lamina::compare {
namespace {

Ring square(double x0, double y0, double x1, double y1, bool clockwise = false) {
    Ring r{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    if (clockwise) std::reverse(r.begin(), r.end());
    return r;
}

PolygonSection plate_with_hole() {
    PolygonSection s;
    s.z = 1;
    s.regions.push_back({square(0, 0, 10, 10), {square(4, 4, 6, 6, true)}, false});
    return s;
}

Layer layer_of(std::vector<Region> regions) {
    Layer layer;
    layer.z = 1;
    layer.regions = std::move(regions);
    return layer;
}

TEST(ScoreAgainstPolygons, TheExactLayerHasNoErrors) {
    const PolygonSection exact = plate_with_hole();
    const LayerScore s = score_against_polygons(layer_of(exact.regions), exact, 0.02);
    EXPECT_TRUE(s.topology_errors.empty());
    EXPECT_NEAR(s.hausdorff, 0, 1e-12);
    EXPECT_NEAR(s.area_error, 0, 1e-12);
    EXPECT_NEAR(s.exact_area, 96, 1e-12);
}

TEST(ScoreAgainstPolygons, AMissingHoleIsATopologyError) {
    const LayerScore s = score_against_polygons(layer_of({{square(0, 0, 10, 10), {}, false}}), plate_with_hole(), 0.02);
    ASSERT_EQ(s.topology_errors.size(), 1u);
    EXPECT_NE(s.topology_errors[0].find("expected 1 hole(s), got 0"), std::string::npos) << s.topology_errors[0];
    EXPECT_NEAR(s.area_error, 4, 1e-12);
    EXPECT_NEAR(s.hausdorff, 4, 1e-9);  // the hole's corner (4, 4) to the nearest outer edge
}

TEST(ScoreAgainstPolygons, AHoleThinnerThanTheToleranceMayBeMissing) {
    PolygonSection exact = plate_with_hole();
    exact.regions[0].holes.push_back(square(1, 1, 3, 1.01, true));  // 0.01 wide
    const Layer without = layer_of(plate_with_hole().regions);
    EXPECT_TRUE(score_against_polygons(without, exact, 0.02).topology_errors.empty());
    EXPECT_EQ(score_against_polygons(without, exact, 0.005).topology_errors.size(), 1u);
}

TEST(ScoreAgainstPolygons, ASplitRegionAndASpuriousRegionAreNamed) {
    PolygonSection exact;
    exact.regions.push_back({square(0, 0, 10, 2), {}, false});
    const Layer split = layer_of({{square(0, 0, 5, 2), {}, false}, {square(5, 0, 10, 2), {}, false},
                                  {square(20, 20, 21, 21), {}, false}});
    const LayerScore s = score_against_polygons(split, exact, 0.02);
    std::string all;
    for (const std::string& e : s.topology_errors) all += e + "\n";
    EXPECT_NE(all.find("expected 1 region(s), got 3"), std::string::npos) << all;
    EXPECT_NE(all.find("came out as 2 regions"), std::string::npos) << all;
    EXPECT_NE(all.find("spurious region 2"), std::string::npos) << all;
}

TEST(ScoreAgainstPolygons, AWrongPlanarFlagIsATopologyError) {
    PolygonSection exact = plate_with_hole();
    exact.regions[0].planar = true;
    const LayerScore s = score_against_polygons(layer_of(plate_with_hole().regions), exact, 0.02);
    ASSERT_EQ(s.topology_errors.size(), 1u);
    EXPECT_NE(s.topology_errors[0].find("planar flag expected true"), std::string::npos);
}

TEST(ScoreAgainstPolygons, AnEmptyLayerWhereMaterialIsMissesEveryRegion) {
    const LayerScore s = score_against_polygons(layer_of({}), plate_with_hole(), 0.02);
    EXPECT_EQ(s.topology_errors.size(), 2u);  // the count, and the region itself
    EXPECT_LT(s.hausdorff, 0);
}

}  // namespace
}  // namespace lamina::compare
