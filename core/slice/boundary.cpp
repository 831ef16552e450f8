// Halo flood fill and crossing boundaries.
#include "core/slice/boundary.hpp"

#include <algorithm>
#include <unordered_set>

namespace lamina {
namespace {

long long pack(int ix, int iy) {
    return (static_cast<long long>(ix) << 32) ^ static_cast<long long>(static_cast<unsigned>(iy));
}

}  // namespace

std::vector<int> mark_touch_boundary(CellGrid& grid, const CellComponent& component) {
    int id = grid.cells()[static_cast<std::size_t>(component.cells.front())].component;
    std::unordered_set<long long> halo, outside;
    std::vector<std::pair<int, int>> halo_cells;
    for (int index : component.cells) {
        const Cell& cell = grid.cells()[static_cast<std::size_t>(index)];
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy) {
                const Cell* next = grid.find(cell.ix + dx, cell.iy + dy);
                if (next && next->component == id && next->state == CellState::strong) continue;
                if (halo.insert(pack(cell.ix + dx, cell.iy + dy)).second)
                    halo_cells.emplace_back(cell.ix + dx, cell.iy + dy);
            }
    }
    if (halo_cells.empty()) return {};
    auto start = *std::min_element(halo_cells.begin(), halo_cells.end());
    std::vector<std::pair<int, int>> stack{start};
    outside.insert(pack(start.first, start.second));
    while (!stack.empty()) {
        auto [ix, iy] = stack.back();
        stack.pop_back();
        const int steps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        for (const auto& step : steps) {
            long long k = pack(ix + step[0], iy + step[1]);
            if (halo.count(k) && outside.insert(k).second) stack.emplace_back(ix + step[0], iy + step[1]);
        }
    }
    std::vector<int> boundary;
    for (int index : component.cells) {
        Cell& cell = grid.cells()[static_cast<std::size_t>(index)];
        bool touches_outside = outside.count(pack(cell.ix + 1, cell.iy)) ||
                               outside.count(pack(cell.ix - 1, cell.iy)) ||
                               outside.count(pack(cell.ix, cell.iy + 1)) ||
                               outside.count(pack(cell.ix, cell.iy - 1));
        cell.state = touches_outside ? CellState::boundary : CellState::repaired_exterior;
        if (touches_outside) boundary.push_back(index);
    }
    for (auto [ix, iy] : halo_cells) {
        if (!outside.count(pack(ix, iy))) continue;
        Cell& cell = grid.at(ix, iy);
        if (cell.state == CellState::empty || cell.state == CellState::weak_above ||
            cell.state == CellState::weak_below)
            cell.state = CellState::exterior;
    }
    return boundary;
}

void mark_crossing_boundaries(CellGrid& grid) {
    for (Cell& cell : grid.cells())
        if (cell.component == in_crossing_component)
            cell.state = cell.crossing ? CellState::boundary : CellState::repaired_exterior;
}

}  // namespace lamina
