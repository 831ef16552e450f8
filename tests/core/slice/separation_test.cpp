// Separation with the 3 × 3 mask and the crossing / touch / perpendicular
// classification from the WEAK neighbours, on synthetic cells.
#include "core/slice/separation.hpp"

#include <gtest/gtest.h>

namespace lamina {
namespace {

void put(CellGrid& grid, int ix, int iy, CellState state) { grid.at(ix, iy).state = state; }

TEST(Separation, DiagonalNeighboursAreOneComponentDistantCellsAreTwo) {
    CellGrid grid;
    grid.reset(1);
    put(grid, 0, 0, CellState::strong);
    put(grid, 1, 1, CellState::strong);  // 8-neighbour of (0,0)
    put(grid, 2, 2, CellState::strong);
    put(grid, 4, 2, CellState::strong);  // two cells away: separate
    std::vector<CellComponent> components = separate_components(grid);
    ASSERT_EQ(components.size(), 2u);
    EXPECT_EQ(components[0].cells.size(), 3u);
    EXPECT_EQ(components[1].cells.size(), 1u);
    EXPECT_NE(grid.find(0, 0)->component, grid.find(4, 2)->component);
}

TEST(Separation, WeakCellsOfBothSidesAroundMeanACrossing) {
    CellGrid grid;
    grid.reset(1);
    for (int x = 0; x < 5; ++x) {
        put(grid, x, 0, CellState::strong);
        put(grid, x, 1, CellState::weak_above);
        put(grid, x, -1, CellState::weak_below);
    }
    auto components = separate_components(grid);
    ASSERT_EQ(components.size(), 1u);
    EXPECT_EQ(components[0].kind, ContactKind::crossing);
}

TEST(Separation, OnlyWeakAboveAroundMeansTheSurfaceTouchesFromAbove) {
    CellGrid grid;
    grid.reset(1);
    put(grid, 0, 0, CellState::strong);
    for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
            if (dx || dy) put(grid, dx, dy, CellState::weak_above);
    auto components = separate_components(grid);
    ASSERT_EQ(components.size(), 1u);
    EXPECT_EQ(components[0].kind, ContactKind::touch_above);
}

TEST(Separation, OnlyWeakBelowAroundMeansTheSurfaceTouchesFromBelow) {
    CellGrid grid;
    grid.reset(1);
    put(grid, 0, 0, CellState::strong);
    put(grid, 1, 0, CellState::weak_below);
    auto components = separate_components(grid);
    ASSERT_EQ(components.size(), 1u);
    EXPECT_EQ(components[0].kind, ContactKind::touch_below);
}

TEST(Separation, NoWeakCellAroundMeansThePlaneIsPerpendicularToTheSurface) {
    CellGrid grid;
    grid.reset(1);
    for (int y = 0; y < 6; ++y) put(grid, 3, y, CellState::strong);  // a vertical wall
    auto components = separate_components(grid);
    ASSERT_EQ(components.size(), 1u);
    EXPECT_EQ(components[0].kind, ContactKind::perpendicular);
}

TEST(Separation, ComponentsRememberCrossingsAndInPlaneSamples) {
    CellGrid grid;
    grid.reset(1);
    put(grid, 0, 0, CellState::strong);
    grid.at(0, 0).crossing = true;
    put(grid, 5, 5, CellState::strong);
    grid.at(5, 5).in_plane = true;
    auto components = separate_components(grid);
    ASSERT_EQ(components.size(), 2u);
    EXPECT_TRUE(components[0].has_crossing);
    EXPECT_FALSE(components[0].in_plane);
    EXPECT_TRUE(components[1].in_plane);
    EXPECT_FALSE(components[1].has_crossing);
}

TEST(Separation, StrongCellsWithNoWeakNeighbourAndSamplesBelowOnlyAreATouch) {
    // A cone's apex at a grid corner: its samples on the plane (height 0)
    // fall into all four cells, with the tip's samples below: four STRONG
    // cells and no weak one around, yet nothing above the plane.
    CellGrid grid;
    grid.reset(1);
    for (int ix : {-1, 0})
        for (int iy : {-1, 0}) {
            grid.add_sample({ix + 0.5, iy + 0.5}, 0.0, 1, 0, false);
            grid.add_sample({ix + 0.6, iy + 0.6}, -0.3, 1, 1, false);
        }
    grid.classify_voxels();
    auto components = separate_components(grid);
    ASSERT_EQ(components.size(), 1u);
    EXPECT_EQ(components[0].kind, ContactKind::touch_below);
}

TEST(Separation, StrongCellsWithSamplesOnBothSidesAndNoWeakNeighbourArePerpendicular) {
    CellGrid grid;
    grid.reset(1);
    for (int ix : {0, 1}) {
        grid.add_sample({ix + 0.5, 0.5}, 0.2, 1, 0, false);
        grid.add_sample({ix + 0.5, 0.5}, -0.2, 1, 1, false);
    }
    grid.classify_voxels();
    auto components = separate_components(grid);
    ASSERT_EQ(components.size(), 1u);
    EXPECT_EQ(components[0].kind, ContactKind::perpendicular);
}

}  // namespace
}  // namespace lamina
