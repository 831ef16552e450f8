// The layer's regions (ALGORITHM.md step 13): the union of every body's
// oriented closed loops and in-plane outlines under the non-zero rule, with
// Clipper on integer coordinates (1e9 per mm, so loops a few µm apart stay
// apart). Overlapping and touching bodies merge; a clockwise loop (a void)
// becomes a hole; results without area are dropped, and so are holes whose
// mean width (2·area / perimeter) is below `min_hole_width_mm`: the slivers
// left where trimmed faces of a CAD model meet with gaps far below τ. Loops
// that share a piece of boundary longer than 20 × that width, within a
// thousandth of it (touching bodies), merge (shared_boundary.hpp); loops that
// touch at a point do not. A region is planar when an in-plane outline lies
// inside it.
#pragma once

#include <vector>

#include "core/slice/layer.hpp"

namespace lamina {

// loops: oriented (counter-clockwise outer, clockwise holes), each body's
// loops together; planar_outlines: any orientation (made counter-clockwise).
std::vector<Region> union_regions(const std::vector<Ring>& loops,
                                  const std::vector<Ring>& planar_outlines,
                                  double min_hole_width_mm = 0);

// The same, with the outlines of whole faces lying in the plane besides:
// each face's rings oriented (outer counter-clockwise, holes clockwise) and
// filled on its own, so a face's hole stays a hole (a trimmed plane from STEP
// with holes: the bottom faces of linkrods and boxed_sphere had theirs
// filled) unless another face or a body's loop covers it.
std::vector<Region> union_regions(const std::vector<Ring>& loops,
                                  const std::vector<Ring>& planar_outlines,
                                  const std::vector<std::vector<Ring>>& planar_faces,
                                  double min_hole_width_mm);

// Winding number of `ring` around p (non-zero: inside).
int winding_number(const Ring& ring, Vec2 p);

}  // namespace lamina
