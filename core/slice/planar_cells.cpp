// Rasterising planar regions into named cells for the pictures.
#include "core/slice/planar_cells.hpp"

#include <algorithm>
#include <cmath>

#include "core/slice/region_union.hpp"

namespace lamina {
namespace {

constexpr long long max_planar_cells = 4'000'000;

void mark_ring(const Ring& ring, double size, CellState state, std::vector<CellView>& out) {
    for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
        Vec2 a = ring[i], b = ring[(i + 1) % n];
        int steps = std::max(1, static_cast<int>(std::ceil(distance(a, b) / (size / 2))));
        for (int k = 0; k <= steps; ++k) {
            Vec2 p = a + (b - a) * (static_cast<double>(k) / steps);
            out.push_back(CellView{static_cast<int>(std::floor(p.x / size)),
                                   static_cast<int>(std::floor(p.y / size)), state});
        }
    }
}

}  // namespace

void add_planar_cells(const std::vector<Region>& regions, double size,
                      SliceDiagnostics& diagnostics) {
    for (const Region& region : regions) {
        if (!region.planar || region.outer.empty()) continue;
        double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
        for (const Vec2& p : region.outer) {
            x0 = std::min(x0, p.x);
            x1 = std::max(x1, p.x);
            y0 = std::min(y0, p.y);
            y1 = std::max(y1, p.y);
        }
        int ix0 = static_cast<int>(std::floor(x0 / size)), ix1 = static_cast<int>(std::floor(x1 / size));
        int iy0 = static_cast<int>(std::floor(y0 / size)), iy1 = static_cast<int>(std::floor(y1 / size));
        long long count = static_cast<long long>(ix1 - ix0 + 1) * (iy1 - iy0 + 1);
        if (count <= max_planar_cells) {
            for (int ix = ix0; ix <= ix1; ++ix)
                for (int iy = iy0; iy <= iy1; ++iy) {
                    Vec2 centre{(ix + 0.5) * size, (iy + 0.5) * size};
                    if (winding_number(region.outer, centre) == 0) continue;
                    bool in_hole = std::any_of(region.holes.begin(), region.holes.end(),
                                               [&](const Ring& hole) { return winding_number(hole, centre) != 0; });
                    if (!in_hole) diagnostics.cells.push_back(CellView{ix, iy, CellState::planar});
                }
        }
        mark_ring(region.outer, size, CellState::boundary, diagnostics.cells);
        for (const Ring& hole : region.holes)
            mark_ring(hole, size, CellState::interior_boundary, diagnostics.cells);
    }
}

}  // namespace lamina
