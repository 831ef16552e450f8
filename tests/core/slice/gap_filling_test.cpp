// Gap filling: WEAK_ABOVE and WEAK_BELOW cells that touch become STRONG.
#include "core/slice/gap_filling.hpp"

#include <gtest/gtest.h>

namespace lamina {
namespace {

void put(CellGrid& grid, int ix, int iy, CellState state) { grid.at(ix, iy).state = state; }

TEST(GapFilling, TouchingWeakCellsOfOppositeSidesBecomeStrong) {
    CellGrid grid;
    grid.reset(1);
    put(grid, 0, 0, CellState::weak_below);
    put(grid, 1, 1, CellState::weak_above);   // diagonal neighbour: touches
    put(grid, 5, 0, CellState::weak_above);   // alone
    put(grid, 6, 0, CellState::weak_above);   // same side as its neighbour
    EXPECT_EQ(fill_gaps(grid), 2);
    EXPECT_EQ(grid.find(0, 0)->state, CellState::strong);
    EXPECT_EQ(grid.find(1, 1)->state, CellState::strong);
    EXPECT_TRUE(grid.find(1, 1)->gap_filled);
    EXPECT_EQ(grid.find(5, 0)->state, CellState::weak_above);
    EXPECT_EQ(grid.find(6, 0)->state, CellState::weak_above);
}

TEST(GapFilling, ABandOfColourChangeIsAtMostTwoCellsWide) {
    // Rows y < 0 below, y >= 0 above: only the two rows at the change fill.
    CellGrid grid;
    grid.reset(1);
    for (int x = 0; x < 10; ++x)
        for (int y = -3; y < 3; ++y) put(grid, x, y, y < 0 ? CellState::weak_below : CellState::weak_above);
    fill_gaps(grid);
    for (int x = 0; x < 10; ++x)
        for (int y = -3; y < 3; ++y) {
            bool strong = grid.find(x, y)->state == CellState::strong;
            EXPECT_EQ(strong, y == -1 || y == 0) << x << "," << y;
        }
}

}  // namespace
}  // namespace lamina
