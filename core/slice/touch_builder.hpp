// Turns a touch component of the cell grid into a Touch of the layer
// (ALGORITHM.md steps 9–10 for touches): the flood-filled boundary cells are
// ordered (dead-end rule), each ordered cell takes the sample nearest the
// plane among itself and its 3 × 3 neighbours in the component (the touch
// curve lies where the surface reaches the plane), and the result is a point
// (at most two boundary cells, or all within 2τ), a line (open and straight)
// or a curve. The material side comes from the samples' outward normals.
#pragma once

#include <optional>
#include <vector>

#include "core/slice/cell_grid.hpp"
#include "core/slice/layer.hpp"
#include "core/slice/layer_samples.hpp"
#include "core/slice/separation.hpp"

namespace lamina {

std::optional<Touch> build_touch(CellGrid& grid, const CellComponent& component,
                                 const std::vector<Sample>& samples, double tolerance);

}  // namespace lamina
