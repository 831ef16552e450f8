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
    for (std::size_t i = 0; i < cells.size(); ++i) {
        if (cells[i].state != CellState::weak_above) continue;
        for (int j : neighbours.of(static_cast<int>(i)))
            if (j >= 0 && cells[static_cast<std::size_t>(j)].state == CellState::weak_below) {
                promote.push_back(static_cast<int>(i));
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
