// The sparse cell grid: voxel marking and the voxel states, on synthetic samples.
#include "core/slice/cell_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace lamina {
namespace {

TEST(CellGrid, SamplesBelowAboveAndOnThePlaneNameTheVoxelStates) {
    CellGrid grid;
    grid.reset(0.1);
    grid.add_sample({0.05, 0.05}, -0.05, 0.1, 0, false);  // cell (0,0): below
    grid.add_sample({0.15, 0.05}, +0.05, 0.1, 1, false);  // cell (1,0): above
    grid.add_sample({0.25, 0.05}, -0.05, 0.1, 2, false);  // cell (2,0): below and above
    grid.add_sample({0.26, 0.06}, +0.02, 0.1, 3, false);
    grid.add_sample({0.35, 0.05}, 0.0, 0.1, 4, false);    // cell (3,0): exactly on the plane
    grid.classify_voxels();
    EXPECT_EQ(grid.find(0, 0)->state, CellState::weak_below);
    EXPECT_EQ(grid.find(1, 0)->state, CellState::weak_above);
    EXPECT_EQ(grid.find(2, 0)->state, CellState::strong);
    EXPECT_EQ(grid.find(3, 0)->state, CellState::strong);
    EXPECT_EQ(grid.find(2, 0)->best_sample, 3) << "the sample nearest the plane";
}

TEST(CellGrid, SamplesFartherThanTheToleranceFromThePlaneMarkNothing) {
    CellGrid grid;
    grid.reset(0.1);
    grid.add_sample({0.05, 0.05}, 0.11, 0.1, 0, false);
    EXPECT_EQ(grid.size(), 0u);
}

TEST(CellGrid, IsSparseOnlyTouchedCellsAreStoredEvenFarApart) {
    CellGrid grid;
    grid.reset(0.005);
    grid.add_sample({-150, -150}, 0, 0.005, 0, false);
    grid.add_sample({150, 150}, 0, 0.005, 1, false);
    EXPECT_EQ(grid.size(), 2u);
    EXPECT_NE(grid.find(grid.ix_of(150), grid.iy_of(150)), nullptr);
    EXPECT_EQ(grid.find(0, 0), nullptr);
}

TEST(CellGrid, NegativeCoordinatesFallInTheCellBelowThem) {
    CellGrid grid;
    grid.reset(0.1);
    EXPECT_EQ(grid.ix_of(-0.01), -1);
    EXPECT_EQ(grid.ix_of(0.0), 0);
    EXPECT_EQ(grid.iy_of(0.1999), 1);
}

TEST(CellGrid, SurvivesGrowingWellBeyondItsInitialCapacity) {
    CellGrid grid;
    grid.reset(1);
    for (int i = 0; i < 5000; ++i) grid.at(i, -i).best_sample = i;
    ASSERT_EQ(grid.size(), 5000u);
    for (int i = 0; i < 5000; i += 97) EXPECT_EQ(grid.find(i, -i)->best_sample, i);
    grid.reset(1);
    EXPECT_EQ(grid.size(), 0u);
    EXPECT_EQ(grid.find(5, -5), nullptr);
}

TEST(CellGrid, EveryCellOfABlockAndOfItsNeighboursIsItsOwn) {
    // Cells are found through blocks of 8 × 8: cells on either side of a
    // block's edge, at negative indices too, must stay distinct, and a cell
    // next to stored ones in the same block must stay absent.
    CellGrid grid;
    grid.reset(1);
    for (int ix = -9; ix <= 9; ++ix)
        for (int iy = -9; iy <= 9; ++iy)
            if ((ix + iy) % 3 != 0) grid.at(ix, iy).best_sample = 100 * ix + iy;
    for (int ix = -9; ix <= 9; ++ix)
        for (int iy = -9; iy <= 9; ++iy) {
            const Cell* cell = grid.find(ix, iy);
            if ((ix + iy) % 3 == 0) {
                EXPECT_EQ(cell, nullptr) << ix << ", " << iy;
                continue;
            }
            ASSERT_NE(cell, nullptr) << ix << ", " << iy;
            EXPECT_EQ(cell->ix, ix);
            EXPECT_EQ(cell->iy, iy);
            EXPECT_EQ(cell->best_sample, 100 * ix + iy);
        }
}

// add_samples folds a run of samples of one cell (the union of their sides,
// the first of them nearest the plane) into one call: the cell ends as
// adding each in turn leaves it, and the call says whether the run's nearest
// sample became the cell's best, as the one add_sample that made it so did.
TEST(CellGrid, AFoldedRunOfSamplesLeavesTheCellAsAddingEachInTurn) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> height(-0.1, 0.1);
    std::uniform_int_distribution<int> length(1, 6), coin(0, 3);
    for (int trial = 0; trial < 500; ++trial) {
        CellGrid one_by_one, folded;
        one_by_one.reset(0.1);
        folded.reset(0.1);
        int next = 0;  // sample numbers, the same in both grids
        for (int run = 0; run < 4; ++run) {
            std::vector<double> heights(static_cast<std::size_t>(length(random)));
            for (double& h : heights) h = coin(random) == 0 ? 0.0 : height(random);  // some on the plane
            bool became_best = false;
            std::uint8_t sides = 0;
            std::size_t nearest = 0;
            for (std::size_t k = 0; k < heights.size(); ++k) {
                became_best |= one_by_one.add_sample({0.05, 0.05}, heights[k], 0.1, next + static_cast<int>(k), false);
                sides = static_cast<std::uint8_t>(sides | CellGrid::side_of(heights[k]));
                if (std::abs(heights[k]) < std::abs(heights[nearest])) nearest = k;
            }
            EXPECT_EQ(folded.add_samples(0, 0, sides, heights[nearest], next + static_cast<int>(nearest)), became_best);
            next += static_cast<int>(heights.size());
            const Cell& a = *one_by_one.find(0, 0);
            const Cell& b = *folded.find(0, 0);
            EXPECT_EQ(a.sides, b.sides);
            EXPECT_EQ(a.best_sample, b.best_sample);
            EXPECT_EQ(a.best_height, b.best_height);
        }
    }
}

}  // namespace
}  // namespace lamina
