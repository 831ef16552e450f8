// Gap filling over the sparse grid: each WEAK_ABOVE cell looks at its 8
// neighbours in the grid's neighbour table.
#include "core/slice/gap_filling.hpp"

#include <vector>

namespace lamina {

int fill_gaps(CellGrid& grid) {
    CellNeighbours neighbours;
    neighbours.build(grid);
    return fill_gaps(grid, neighbours);
}

int fill_gaps(CellGrid& grid, const CellNeighbours& neighbours) {
    std::vector<int> promote;
    auto& cells = grid.cells();
    // The WEAK_ABOVE cells, gathered without a branch (the states of
    // neighbouring cells in memory are a coin toss to a branch predictor).
    std::vector<int> weak_above(cells.size());
    std::size_t weak_above_count = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        weak_above[weak_above_count] = static_cast<int>(i);
        weak_above_count += static_cast<std::size_t>(cells[i].state == CellState::weak_above);
    }
    for (std::size_t k = 0; k < weak_above_count; ++k) {
        const int i = weak_above[k];
        for (int j : neighbours.of(i))
            if (j >= 0 && cells[static_cast<std::size_t>(j)].state == CellState::weak_below) {
                promote.push_back(i);
                promote.push_back(j);
            }
    }
    int count = 0;
    for (int index : promote) {
        Cell& cell = cells[static_cast<std::size_t>(index)];
        if (cell.state != CellState::strong) {
            cell.state = CellState::strong;
            cell.gap_filled = true;
            ++count;
        }
    }
    return count;
}

}  // namespace lamina
