// The 8 neighbours of every cell of a CellGrid, found in one sweep instead
// of 8 hash lookups per cell: the cells are put in order of rows and of ix
// within a row (two counting sorts while the indices span a modest range),
// and a walk along each row keeps a cursor in the row below it, so every
// cell's neighbours are read from memory the walk is already at. Separation
// and gap filling visit every neighbour of most cells; with the table they
// cost a sequential read each. The table describes the grid's cells when it
// was built: a cell created afterwards (CellGrid::at) is not in it.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "core/slice/cell_grid.hpp"

namespace lamina {

class CellNeighbours {
public:
    // The order of neighbour_offsets: (dx, dy) for dx = −1, 0, 1 and, within
    // each, dy = −1, 0, 1, without (0, 0).
    static constexpr std::array<std::array<int, 2>, 8> neighbour_offsets{
        {{-1, -1}, {-1, 0}, {-1, 1}, {0, -1}, {0, 1}, {1, -1}, {1, 0}, {1, 1}}};

    void build(const CellGrid& grid);
    // The indices into grid.cells() of cell `index`'s neighbours in the
    // order of neighbour_offsets, −1 where there is no cell.
    const std::array<int, 8>& of(int index) const { return table_[static_cast<std::size_t>(index)]; }
    std::size_t size() const { return table_.size(); }

private:
    std::vector<std::array<int, 8>> table_;
    // Scratch, kept between builds: the cells in order of (iy, ix).
    struct Entry {
        int iy, ix, index;
    };
    std::vector<Entry> sorted_, by_ix_;
    std::vector<int> counts_;
};

}  // namespace lamina
