// Connected components of STRONG cells with a stack-based fill over the
// grid's neighbour table; the slicer's form leaves out the components that
// hold a crossing.
#include "core/slice/separation.hpp"

namespace lamina {

std::vector<CellComponent> separate_components(CellGrid& grid) {
    CellNeighbours neighbours;
    neighbours.build(grid);
    return separate_components(grid, neighbours);
}

namespace {

// The component of STRONG cells from `seed` (labelled `id`), depth first in
// the neighbour table's order; cells labelled `stop` are not entered, and
// meeting one sets met_stop.
void follow_component(std::vector<Cell>& cells, const CellNeighbours& neighbours, int seed, int id,
                      int stop, CellComponent& component, bool& met_stop, std::vector<int>& stack) {
    cells[static_cast<std::size_t>(seed)].component = id;
    stack.assign(1, seed);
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
                if (next.component == -1) {
                    next.component = id;
                    stack.push_back(j);
                } else if (next.component == stop) {
                    met_stop = true;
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

}  // namespace

std::vector<CellComponent> separate_components(CellGrid& grid, const CellNeighbours& neighbours) {
    std::vector<CellComponent> components;
    auto& cells = grid.cells();
    for (Cell& cell : cells) cell.component = -1;
    std::vector<int> stack;
    bool met_crossing_label = false;  // never: every cell was labelled −1 above
    for (std::size_t seed = 0; seed < cells.size(); ++seed) {
        if (cells[seed].state != CellState::strong || cells[seed].component >= 0) continue;
        const int id = static_cast<int>(components.size());
        follow_component(cells, neighbours, static_cast<int>(seed), id, in_crossing_component,
                         components.emplace_back(), met_crossing_label, stack);
    }
    return components;
}

// Why this gives separate_components' crossing-free components exactly: a
// component without a crossing has no crossing cell, so no search stops in
// it; its lowest-numbered cell is the first seed reached in it here as
// there (no other search enters it), and every STRONG neighbour of its
// cells is its own, so the search visits the same cells in the same order.
// A search that meets a crossing cell is in a component with a crossing.
std::vector<CellComponent> separate_crossing_free_components(CellGrid& grid,
                                                             const CellNeighbours& neighbours) {
    std::vector<CellComponent> components;
    auto& cells = grid.cells();
    // The seeds, in order: the STRONG cells without a crossing, gathered
    // without a branch (the states of neighbouring cells in memory are a
    // coin toss to a branch predictor).
    std::vector<int> seeds(cells.size());
    std::size_t seed_count = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        Cell& cell = cells[i];
        const bool strong = cell.state == CellState::strong;
        cell.component = strong && cell.crossing ? in_crossing_component : -1;
        seeds[seed_count] = static_cast<int>(i);
        seed_count += static_cast<std::size_t>(strong && !cell.crossing);
    }
    std::vector<int> stack;
    for (std::size_t k = 0; k < seed_count; ++k) {
        const int seed = seeds[k];
        if (cells[static_cast<std::size_t>(seed)].component != -1) continue;  // in an earlier one
        const int id = static_cast<int>(components.size());
        bool met_crossing = false;
        follow_component(cells, neighbours, seed, id, in_crossing_component, components.emplace_back(),
                         met_crossing, stack);
        if (met_crossing) {
            for (int index : components.back().cells)
                cells[static_cast<std::size_t>(index)].component = in_crossing_component;
            components.pop_back();
        }
    }
    return components;
}

}  // namespace lamina
