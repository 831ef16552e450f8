// Names of the cell states, as the diagnostics, the SVG pictures and the tests
// print them.
#include "core/slice/cell_state.hpp"

namespace lamina {

const char* to_string(CellState state) {
    switch (state) {
        case CellState::empty: return "empty";
        case CellState::weak_below: return "weak_below";
        case CellState::weak_above: return "weak_above";
        case CellState::strong: return "strong";
        case CellState::boundary: return "boundary";
        case CellState::interior_boundary: return "interior_boundary";
        case CellState::planar: return "planar";
        case CellState::repaired_exterior: return "repaired_exterior";
        case CellState::exterior: return "exterior";
    }
    return "unknown";
}

}  // namespace lamina
