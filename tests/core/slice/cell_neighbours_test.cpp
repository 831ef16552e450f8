// The neighbour table against the grid's own lookups: every cell's 8
// neighbours (or their absence) are the cells find() gives at the offsets.
#include "core/slice/cell_neighbours.hpp"

#include <gtest/gtest.h>

#include <random>

namespace lamina {
namespace {

void expect_table_matches_lookups(CellGrid& grid) {
    CellNeighbours neighbours;
    neighbours.build(grid);
    ASSERT_EQ(neighbours.size(), grid.size());
    for (std::size_t i = 0; i < grid.size(); ++i) {
        const Cell& cell = grid.cells()[i];
        for (std::size_t k = 0; k < 8; ++k) {
            const auto [dx, dy] = CellNeighbours::neighbour_offsets[k];
            EXPECT_EQ(neighbours.of(static_cast<int>(i))[k], grid.index_of(cell.ix + dx, cell.iy + dy))
                << "cell (" << cell.ix << ", " << cell.iy << ") offset (" << dx << ", " << dy << ")";
        }
    }
}

TEST(CellNeighbours, AFullBlockHasEveryInnerNeighbourAndNoneBeyondItsEdge) {
    CellGrid grid;
    grid.reset(1);
    for (int iy = 2; iy >= -2; --iy)  // inserted out of row order
        for (int ix = -3; ix <= 3; ++ix) grid.at(ix, iy);
    expect_table_matches_lookups(grid);
    CellNeighbours neighbours;
    neighbours.build(grid);
    const int centre = grid.index_of(0, 0), corner = grid.index_of(3, 2);
    for (int j : neighbours.of(centre)) EXPECT_GE(j, 0);
    int present = 0;
    for (int j : neighbours.of(corner)) present += j >= 0;
    EXPECT_EQ(present, 3) << "a corner of the block has 3 neighbours";
}

TEST(CellNeighbours, ScatteredCellsAndNegativeIndicesMatchTheLookups) {
    CellGrid grid;
    grid.reset(0.5);
    std::mt19937 random(7);
    std::uniform_int_distribution<int> coordinate(-40, 40);
    for (int k = 0; k < 1500; ++k) grid.at(coordinate(random), coordinate(random));
    expect_table_matches_lookups(grid);
}

TEST(CellNeighbours, CellsSpreadOverAHugeRangeOfRowsMatchTheLookups) {
    // Rows 2·10⁸ apart (bodies a metre apart at τ = 0.005): no table per row.
    CellGrid grid;
    grid.reset(0.005);
    for (int base : {-100000000, 0, 100000000})
        for (int dy = 0; dy < 3; ++dy)
            for (int dx = 0; dx < 4; ++dx) grid.at(base / 2 + dx, base + dy);
    expect_table_matches_lookups(grid);
}

TEST(CellNeighbours, LoneCellsAndAnEmptyGridHaveNoNeighbours) {
    CellGrid grid;
    grid.reset(1);
    CellNeighbours neighbours;
    neighbours.build(grid);
    EXPECT_EQ(neighbours.size(), 0u);
    grid.at(0, 0);
    grid.at(5, 0);  // same row, not adjacent
    grid.at(0, 7);  // same column, rows apart
    expect_table_matches_lookups(grid);
    neighbours.build(grid);
    for (int i = 0; i < 3; ++i)
        for (int j : neighbours.of(i)) EXPECT_EQ(j, -1);
}

}  // namespace
}  // namespace lamina
