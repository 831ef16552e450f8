// Separation with the 3 × 3 mask and the crossing / touch / perpendicular
// classification from the WEAK neighbours, on synthetic cells.
#include "core/slice/separation.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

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

// The slicer's form against the full separation, on random grids of named
// cells with random crossings: the components without a crossing are the
// same, cell for cell in the same order, with the same flags and kind; every
// cell of a component with a crossing is labelled in_crossing_component, and
// no other cell is.
TEST(Separation, CrossingFreeComponentsAreTheFullSeparationsWithoutCrossings) {
    std::mt19937 random(20261223);
    const CellState states[] = {CellState::strong, CellState::weak_above, CellState::weak_below};
    std::size_t crossing_free = 0, with_crossing = 0;
    for (int trial = 0; trial < 200; ++trial) {
        CellGrid full, fast;
        full.reset(1);
        fast.reset(1);
        const int side = 4 + trial % 20;
        std::uniform_int_distribution<int> coordinate(-side, side), state(0, 2), percent(0, 99);
        for (int k = 0; k < side * side; ++k) {
            const int ix = coordinate(random), iy = coordinate(random);
            const CellState named = states[state(random)];
            const bool crossing = percent(random) < 5, in_plane = percent(random) < 3;
            for (CellGrid* grid : {&full, &fast}) {
                Cell& cell = grid->at(ix, iy);
                cell.state = named;
                cell.crossing = crossing;
                cell.in_plane = in_plane;
            }
        }
        CellNeighbours neighbours;
        neighbours.build(full);
        const std::vector<CellComponent> all = separate_components(full, neighbours);
        const std::vector<CellComponent> free = separate_crossing_free_components(fast, neighbours);
        std::vector<const CellComponent*> expected;
        for (const CellComponent& component : all) {
            if (!component.has_crossing) expected.push_back(&component);
            else ++with_crossing;
        }
        ASSERT_EQ(free.size(), expected.size()) << "trial " << trial;
        crossing_free += free.size();
        for (std::size_t c = 0; c < free.size(); ++c) {
            EXPECT_EQ(free[c].cells, expected[c]->cells) << "trial " << trial;
            EXPECT_EQ(free[c].kind, expected[c]->kind);
            EXPECT_EQ(free[c].in_plane, expected[c]->in_plane);
            EXPECT_EQ(free[c].weak_above_nearby, expected[c]->weak_above_nearby);
            EXPECT_EQ(free[c].weak_below_nearby, expected[c]->weak_below_nearby);
            EXPECT_FALSE(free[c].has_crossing);
            for (int index : free[c].cells)
                EXPECT_EQ(fast.cells()[static_cast<std::size_t>(index)].component, static_cast<int>(c));
        }
        for (std::size_t i = 0; i < full.cells().size(); ++i) {
            const int label = full.cells()[i].component;
            const bool in_crossing = label >= 0 && all[static_cast<std::size_t>(label)].has_crossing;
            EXPECT_EQ(fast.cells()[i].component == in_crossing_component, in_crossing) << "trial " << trial;
        }
    }
    EXPECT_GT(crossing_free, 100u) << "the grids have components of both kinds";
    EXPECT_GT(with_crossing, 100u);
}

}  // namespace
}  // namespace lamina
