// The boundary walk with the dead-end rule.
#include "core/slice/ordering.hpp"

#include <algorithm>
#include <cstdlib>
#include <unordered_set>

namespace lamina {
namespace {

struct Walker {
    const CellGrid& grid;
    std::unordered_set<int> members;
    std::unordered_set<int> visited;

    // The next unvisited member around `index`: edge neighbours before corners.
    int next(int index) const {
        const Cell& cell = grid.cells()[static_cast<std::size_t>(index)];
        const int steps[8][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1},
                                 {1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
        for (const auto& step : steps) {
            int j = grid.index_of(cell.ix + step[0], cell.iy + step[1]);
            if (j >= 0 && members.count(j) && !visited.count(j)) return j;
        }
        return -1;
    }

    std::vector<int> walk_from(int start) {
        std::vector<int> path;
        for (int current = next(start); current >= 0; current = next(current)) {
            visited.insert(current);
            path.push_back(current);
        }
        return path;
    }
};

bool adjacent(const CellGrid& grid, int a, int b) {
    const Cell& p = grid.cells()[static_cast<std::size_t>(a)];
    const Cell& q = grid.cells()[static_cast<std::size_t>(b)];
    return std::abs(p.ix - q.ix) <= 1 && std::abs(p.iy - q.iy) <= 1;
}

}  // namespace

OrderedCells order_cells(const CellGrid& grid, const std::vector<int>& boundary) {
    OrderedCells result;
    if (boundary.empty()) return result;
    Walker walker{grid, std::unordered_set<int>(boundary.begin(), boundary.end()), {}};
    int start = boundary.front();
    walker.visited.insert(start);
    std::vector<int> forward = walker.walk_from(start);
    if (forward.size() >= 2 && adjacent(grid, forward.back(), start)) {
        result.cells.push_back(start);
        result.cells.insert(result.cells.end(), forward.begin(), forward.end());
        result.closed = true;
        return result;
    }
    // Dead end: resume from the start in the other direction.
    std::vector<int> backward = walker.walk_from(start);
    result.cells.assign(backward.rbegin(), backward.rend());
    result.cells.push_back(start);
    result.cells.insert(result.cells.end(), forward.begin(), forward.end());
    result.closed = false;
    return result;
}

}  // namespace lamina
