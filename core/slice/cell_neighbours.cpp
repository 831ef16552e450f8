// Neighbour table of a sparse cell grid by a row sweep (see the header).
#include "core/slice/cell_neighbours.hpp"

#include <algorithm>

namespace lamina {

void CellNeighbours::build(const CellGrid& grid) {
    const std::vector<Cell>& cells = grid.cells();
    const std::size_t n = cells.size();
    table_.assign(n, std::array<int, 8>{-1, -1, -1, -1, -1, -1, -1, -1});
    if (n == 0) return;
    int min_iy = cells[0].iy, max_iy = cells[0].iy;
    for (const Cell& cell : cells) {
        min_iy = std::min(min_iy, cell.iy);
        max_iy = std::max(max_iy, cell.iy);
    }
    // Counting sort by row: row r's cells are by_row_[row_start_[r] … row_start_[r + 1]).
    const auto rows = static_cast<std::size_t>(static_cast<long long>(max_iy) - min_iy + 1);
    row_start_.assign(rows + 1, 0);
    for (const Cell& cell : cells) ++row_start_[static_cast<std::size_t>(cell.iy - min_iy) + 1];
    for (std::size_t r = 0; r < rows; ++r) row_start_[r + 1] += row_start_[r];
    by_row_.resize(n);
    {
        std::vector<int> next(row_start_.begin(), row_start_.end() - 1);
        for (std::size_t i = 0; i < n; ++i)
            by_row_[static_cast<std::size_t>(next[static_cast<std::size_t>(cells[i].iy - min_iy)]++)] =
                static_cast<int>(i);
    }
    auto ix_of = [&](int index) { return cells[static_cast<std::size_t>(index)].ix; };
    for (std::size_t r = 0; r < rows; ++r)
        std::sort(by_row_.begin() + row_start_[r], by_row_.begin() + row_start_[r + 1],
                  [&](int a, int b) { return ix_of(a) < ix_of(b); });
    // Slot of (dx, dy) in neighbour_offsets: 3·(dx + 1) + (dy + 1), less one past the centre.
    auto slot = [](int dx, int dy) {
        const int k = 3 * (dx + 1) + (dy + 1);
        return static_cast<std::size_t>(k > 4 ? k - 1 : k);
    };
    for (std::size_t r = 0; r < rows; ++r) {
        const int begin = row_start_[r], end = row_start_[r + 1];
        // Cursors into the row below (dy = −1) and above (dy = +1), if present.
        for (int dy : {-1, 1}) {
            const long long other = static_cast<long long>(r) + dy;
            if (other < 0 || other >= static_cast<long long>(rows)) continue;
            int cursor = row_start_[static_cast<std::size_t>(other)];
            const int other_end = row_start_[static_cast<std::size_t>(other) + 1];
            for (int p = begin; p < end; ++p) {
                const int index = by_row_[static_cast<std::size_t>(p)];
                const int ix = ix_of(index);
                while (cursor < other_end && ix_of(by_row_[static_cast<std::size_t>(cursor)]) < ix - 1) ++cursor;
                std::array<int, 8>& own = table_[static_cast<std::size_t>(index)];
                for (int q = cursor; q < other_end; ++q) {
                    const int neighbour = by_row_[static_cast<std::size_t>(q)];
                    const int dx = ix_of(neighbour) - ix;
                    if (dx > 1) break;
                    own[slot(dx, dy)] = neighbour;
                }
            }
        }
        // Along the row: the cells just before and after in ix order.
        for (int p = begin; p + 1 < end; ++p) {
            const int index = by_row_[static_cast<std::size_t>(p)];
            const int next = by_row_[static_cast<std::size_t>(p + 1)];
            if (ix_of(next) == ix_of(index) + 1) {
                table_[static_cast<std::size_t>(index)][slot(1, 0)] = next;
                table_[static_cast<std::size_t>(next)][slot(-1, 0)] = index;
            }
        }
    }
}

}  // namespace lamina
