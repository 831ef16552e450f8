// Neighbour table of a sparse cell grid by a row sweep (see the header).
#include "core/slice/cell_neighbours.hpp"

#include <algorithm>

namespace lamina {
namespace {

// Stable counting sort of `from` into `to` by key(entry), in [0, range).
template <typename Entry, typename Key>
void counting_sort(const std::vector<Entry>& from, std::vector<Entry>& to, std::size_t range, Key key,
                   std::vector<int>& counts) {
    counts.assign(range + 1, 0);
    for (const Entry& e : from) ++counts[static_cast<std::size_t>(key(e)) + 1];
    for (std::size_t k = 0; k < range; ++k) counts[k + 1] += counts[k];
    for (const Entry& e : from) to[static_cast<std::size_t>(counts[static_cast<std::size_t>(key(e))]++)] = e;
}

}  // namespace

void CellNeighbours::build(const CellGrid& grid) {
    const std::vector<Cell>& cells = grid.cells();
    const std::size_t n = cells.size();
    table_.assign(n, std::array<int, 8>{-1, -1, -1, -1, -1, -1, -1, -1});
    if (n == 0) return;
    // The cells in order of (iy, ix): two stable counting sorts (by ix, then
    // by iy) while the indices span a modest range, else one sort.
    int min_ix = cells[0].ix, max_ix = cells[0].ix, min_iy = cells[0].iy, max_iy = cells[0].iy;
    for (const Cell& cell : cells) {
        min_ix = std::min(min_ix, cell.ix);
        max_ix = std::max(max_ix, cell.ix);
        min_iy = std::min(min_iy, cell.iy);
        max_iy = std::max(max_iy, cell.iy);
    }
    const auto x_range = static_cast<std::size_t>(static_cast<long long>(max_ix) - min_ix + 1);
    const auto y_range = static_cast<std::size_t>(static_cast<long long>(max_iy) - min_iy + 1);
    const std::size_t modest = 4 * n + 65536;
    sorted_.resize(n);
    for (std::size_t i = 0; i < n; ++i) sorted_[i] = Entry{cells[i].iy, cells[i].ix, static_cast<int>(i)};
    if (x_range <= modest && y_range <= modest) {
        by_ix_.resize(n);
        counting_sort(sorted_, by_ix_, x_range, [&](const Entry& e) { return e.ix - min_ix; }, counts_);
        counting_sort(by_ix_, sorted_, y_range, [&](const Entry& e) { return e.iy - min_iy; }, counts_);
    } else {
        std::sort(sorted_.begin(), sorted_.end(),
                  [](const Entry& a, const Entry& b) { return a.iy != b.iy ? a.iy < b.iy : a.ix < b.ix; });
    }
    // Slot of (dx, dy) in neighbour_offsets: 3·(dx + 1) + (dy + 1), less one past the centre.
    auto slot = [](int dx, int dy) {
        const int k = 3 * (dx + 1) + (dy + 1);
        return static_cast<std::size_t>(k > 4 ? k - 1 : k);
    };
    // Cells of row [begin, end) against the row [other, other_end) at dy.
    auto link_rows = [&](std::size_t begin, std::size_t end, std::size_t other, std::size_t other_end, int dy) {
        std::size_t cursor = other;
        for (std::size_t p = begin; p < end; ++p) {
            const Entry own = sorted_[p];
            while (cursor < other_end && sorted_[cursor].ix < own.ix - 1) ++cursor;
            std::array<int, 8>& neighbours = table_[static_cast<std::size_t>(own.index)];
            for (std::size_t q = cursor; q < other_end && sorted_[q].ix <= own.ix + 1; ++q)
                neighbours[slot(sorted_[q].ix - own.ix, dy)] = sorted_[q].index;
        }
    };
    // Walk the rows; each links with the row before it if that is iy − 1.
    std::size_t previous_begin = 0, previous_end = 0;
    for (std::size_t begin = 0; begin < n;) {
        std::size_t end = begin + 1;
        while (end < n && sorted_[end].iy == sorted_[begin].iy) ++end;
        for (std::size_t p = begin; p + 1 < end; ++p)  // along the row
            if (sorted_[p + 1].ix == sorted_[p].ix + 1) {
                table_[static_cast<std::size_t>(sorted_[p].index)][slot(1, 0)] = sorted_[p + 1].index;
                table_[static_cast<std::size_t>(sorted_[p + 1].index)][slot(-1, 0)] = sorted_[p].index;
            }
        if (begin > 0 && sorted_[previous_begin].iy == sorted_[begin].iy - 1) {
            link_rows(begin, end, previous_begin, previous_end, -1);
            link_rows(previous_begin, previous_end, begin, end, 1);
        }
        previous_begin = begin;
        previous_end = end;
        begin = end;
    }
}

}  // namespace lamina
