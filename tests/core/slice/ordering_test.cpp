// Ordering boundary cells: closed walks, and the dead-end rule for open ones.
#include "core/slice/ordering.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace lamina {
namespace {

std::vector<int> add_cells(CellGrid& grid, const std::vector<std::pair<int, int>>& cells) {
    std::vector<int> indices;
    for (auto [x, y] : cells) {
        grid.at(x, y).state = CellState::boundary;
        indices.push_back(grid.index_of(x, y));
    }
    return indices;
}

bool consecutive_cells_touch(const CellGrid& grid, const std::vector<int>& order) {
    for (std::size_t i = 0; i + 1 < order.size(); ++i) {
        const Cell& a = grid.cells()[static_cast<std::size_t>(order[i])];
        const Cell& b = grid.cells()[static_cast<std::size_t>(order[i + 1])];
        if (std::abs(a.ix - b.ix) > 1 || std::abs(a.iy - b.iy) > 1) return false;
    }
    return true;
}

TEST(Ordering, ARingOfCellsIsAClosedWalkThroughEveryCell) {
    CellGrid grid;
    grid.reset(1);
    std::vector<std::pair<int, int>> ring;
    for (int x = 0; x < 4; ++x) ring.emplace_back(x, 0);
    for (int y = 1; y < 4; ++y) ring.emplace_back(3, y);
    for (int x = 2; x >= 0; --x) ring.emplace_back(x, 3);
    for (int y = 2; y >= 1; --y) ring.emplace_back(0, y);
    std::vector<int> boundary = add_cells(grid, ring);
    OrderedCells ordered = order_cells(grid, boundary);
    EXPECT_TRUE(ordered.closed);
    EXPECT_EQ(ordered.cells.size(), ring.size());
    EXPECT_TRUE(consecutive_cells_touch(grid, ordered.cells));
}

TEST(Ordering, ALineStartedInItsMiddleDeadEndsAndResumesTheOtherWay) {
    CellGrid grid;
    grid.reset(1);
    std::vector<std::pair<int, int>> line;
    for (int x = 5; x < 15; ++x) line.emplace_back(x, 2);  // start cell (5,2) is not an end
    for (int x = 0; x < 5; ++x) line.emplace_back(x, 2);
    std::vector<int> boundary = add_cells(grid, line);
    OrderedCells ordered = order_cells(grid, boundary);
    EXPECT_FALSE(ordered.closed);
    ASSERT_EQ(ordered.cells.size(), 15u);
    EXPECT_TRUE(consecutive_cells_touch(grid, ordered.cells));
    const Cell& first = grid.cells()[static_cast<std::size_t>(ordered.cells.front())];
    const Cell& last = grid.cells()[static_cast<std::size_t>(ordered.cells.back())];
    EXPECT_EQ(std::min(first.ix, last.ix), 0);
    EXPECT_EQ(std::max(first.ix, last.ix), 14);
}

TEST(Ordering, ADiagonalStaircaseIsWalkedThroughCorners) {
    CellGrid grid;
    grid.reset(1);
    std::vector<int> boundary = add_cells(grid, {{0, 0}, {1, 1}, {2, 2}, {3, 3}});
    OrderedCells ordered = order_cells(grid, boundary);
    EXPECT_FALSE(ordered.closed);
    EXPECT_EQ(ordered.cells.size(), 4u);
}

TEST(Ordering, ASingleCellIsAnOpenWalkOfOne) {
    CellGrid grid;
    grid.reset(1);
    std::vector<int> boundary = add_cells(grid, {{7, 7}});
    OrderedCells ordered = order_cells(grid, boundary);
    EXPECT_FALSE(ordered.closed);
    EXPECT_EQ(ordered.cells.size(), 1u);
}

}  // namespace
}  // namespace lamina
