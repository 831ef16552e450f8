// Connected components of STRONG cells with a stack-based fill over the
// grid's neighbour table.
#include "core/slice/separation.hpp"

namespace lamina {

std::vector<CellComponent> separate_components(CellGrid& grid) {
    CellNeighbours neighbours;
    neighbours.build(grid);
    return separate_components(grid, neighbours);
}

std::vector<CellComponent> separate_components(CellGrid& grid, const CellNeighbours& neighbours) {
    std::vector<CellComponent> components;
    auto& cells = grid.cells();
    for (Cell& cell : cells) cell.component = -1;
    std::vector<int> stack;
    for (std::size_t seed = 0; seed < cells.size(); ++seed) {
        if (cells[seed].state != CellState::strong || cells[seed].component >= 0) continue;
        int id = static_cast<int>(components.size());
        components.emplace_back();
        CellComponent& component = components.back();
        cells[seed].component = id;
        stack.assign(1, static_cast<int>(seed));
        while (!stack.empty()) {
            int index = stack.back();
            stack.pop_back();
            component.cells.push_back(index);
            Cell& cell = cells[static_cast<std::size_t>(index)];
            component.has_crossing |= cell.crossing;
            component.in_plane |= cell.in_plane;
            component.off_above |= cell.off_above();
            component.off_below |= cell.off_below();
            for (int j : neighbours.of(index)) {
                if (j < 0) continue;
                Cell& next = cells[static_cast<std::size_t>(j)];
                if (next.state == CellState::strong) {
                    if (next.component < 0) {
                        next.component = id;
                        stack.push_back(j);
                    }
                } else if (next.state == CellState::weak_above) {
                    component.weak_above_nearby = true;
                } else if (next.state == CellState::weak_below) {
                    component.weak_below_nearby = true;
                }
            }
        }
        component.kind = classify_contact(component.weak_above_nearby, component.weak_below_nearby);
        // Strong everywhere with no weak cell around, yet nothing strictly on
        // one side: a feature smaller than a cell, strong only through samples
        // on the plane (a cone's apex whose samples, all at the apex within
        // 1e-15, fall into the four cells of a grid corner). The surface stays
        // on one side: a touch, not a perpendicular wall.
        if (component.kind == ContactKind::perpendicular && component.off_above != component.off_below)
            component.kind = component.off_above ? ContactKind::touch_above : ContactKind::touch_below;
    }
    return components;
}

}  // namespace lamina
