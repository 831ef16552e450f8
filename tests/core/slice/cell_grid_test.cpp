// The sparse cell grid: voxel marking and the voxel states, on synthetic samples.
#include "core/slice/cell_grid.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace lamina
