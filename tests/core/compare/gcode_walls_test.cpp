// Reading other slicers' layers back from G-code (bench/compare/lib/gcode_walls):
// the outer-wall extrusions of each layer become closed loops, other
// extrusion types and travel moves do not, absolute and relative E both
// work, and the contour rebuilt from a wall lies half a line width outside it.
#include <gtest/gtest.h>

#include <cmath>

#include "bench/compare/lib/gcode_walls.hpp"
#include "tests/core/slice/support/section_metrics.hpp"

namespace lamina::compare {
namespace {

// Layer 1 (z 0.2, absolute E): a 10 × 10 outer wall around a 4 × 4 hole
// wall, then infill. Layer 2 (z 0.4, relative E): the outer wall only.
const char* const kTwoLayers =
    "G90\nM82\nG92 E0\n"
    ";LAYER_CHANGE\n;Z:0.2\nG1 Z0.2 F600\n"
    ";TYPE:External perimeter\n"
    "G1 X0 Y0 F3000\nG1 X10 Y0 E1\nG1 X10 Y10 E2\nG1 X0 Y10 E3\nG1 X0 Y0.1 E4\n"
    "G1 X3 Y3 F3000\nG1 X3 Y7 E5\nG1 X7 Y7 E6\nG1 X7 Y3 E7\nG1 X3.1 Y3 E8\n"
    "G1 E7.2 F2400\n"
    ";TYPE:Solid infill\nG1 X1 Y1\nG1 X9 Y1 E9\nG1 X9 Y9 E10\nG1 X1 Y9 E11\n"
    ";LAYER_CHANGE\n;Z:0.4\nG1 Z0.4\nM83\n"
    ";TYPE:External perimeter\n"
    "G1 X0 Y0\nG1 X10 Y0 E0.5\nG1 X10 Y10 E0.5\nG1 X0 Y10 E0.5\nG1 X0 Y0.1 E0.5\n";

TEST(ReadOuterWalls, CollectsTheOuterWallLoopsOfEachLayer) {
    const std::vector<WallLayer> layers = read_outer_walls(kTwoLayers, {"External perimeter"});
    ASSERT_EQ(layers.size(), 2u);
    EXPECT_DOUBLE_EQ(layers[0].print_z, 0.2);
    EXPECT_DOUBLE_EQ(layers[1].print_z, 0.4);
    ASSERT_EQ(layers[0].loops.size(), 2u);  // outer and hole wall; the infill is not a wall
    EXPECT_EQ(layers[0].loops[0].size(), 5u);  // the start point and four extrusions
    EXPECT_EQ(layers[0].loops[0].front(), (Vec2{0, 0}));
    EXPECT_EQ(layers[0].loops[1].front(), (Vec2{3, 3}));
    ASSERT_EQ(layers[1].loops.size(), 1u);  // relative E (M83) extrudes too
}

TEST(ReadOuterWalls, OtherWallTypesAreIgnored) {
    EXPECT_TRUE(read_outer_walls(kTwoLayers, {"WALL-OUTER"})[0].loops.empty());
}

TEST(ReadOuterWalls, ALayerWithoutWallsIsStillALayer) {
    const std::vector<WallLayer> layers =
        read_outer_walls("G1 Z0.2\n;TYPE:FILL\nG1 X0 Y0\nG1 X5 Y0 E1\nG1 Z0.4\n;TYPE:WALL-OUTER\n"
                         "G1 X0 Y0\nG1 X5 Y0 E2\nG1 X5 Y5 E3\nG1 X0 Y5 E4\n",
                         {"WALL-OUTER"});
    ASSERT_EQ(layers.size(), 2u);
    EXPECT_TRUE(layers[0].loops.empty());
    EXPECT_EQ(layers[1].loops.size(), 1u);
}

TEST(ReadOuterWalls, EveryGivenTypeCountsAsOuterWall) {
    const std::vector<WallLayer> layers =
        read_outer_walls("G1 Z0.2\n;TYPE:Overhang perimeter\nG1 X0 Y0\nG1 X5 Y0 E1\nG1 X5 Y5 E2\nG1 X0 Y5 E3\n",
                         {"External perimeter", "Overhang perimeter"});
    ASSERT_EQ(layers.size(), 1u);
    EXPECT_EQ(layers[0].loops.size(), 1u);
}

TEST(ContourFromWalls, LiesHalfALineWidthOutsideTheWalls) {
    const std::vector<WallLayer> layers = read_outer_walls(kTwoLayers, {"External perimeter"});
    const Layer layer = contour_from_walls(layers[0], 0.2, {-5, -5}, 0.1);
    EXPECT_DOUBLE_EQ(layer.z, 0.1);
    ASSERT_EQ(layer.regions.size(), 1u);
    ASSERT_EQ(layer.regions[0].holes.size(), 1u);
    // Outer 10.4 × 10.4 (the seam gap of 0.1 is closed by the loop), hole
    // 3.6 × 3.6, centred on the origin after the shift.
    EXPECT_NEAR(signed_area(layer.regions[0].outer), 10.4 * 10.4, 1e-3);
    EXPECT_NEAR(signed_area(layer.regions[0].holes[0]), -3.6 * 3.6, 1e-2);
    for (Vec2 p : layer.regions[0].outer) EXPECT_NEAR(std::max(std::abs(p.x), std::abs(p.y)), 5.2, 1e-6);
}

}  // namespace
}  // namespace lamina::compare
