// Where two loops of a layer share a piece of boundary (ALGORITHM.md step 13,
// "touching bodies merge"): a box standing beside a box, a rod resting in a
// bracket's hole. Their loops then run along the same line in opposite
// directions, with no gap or a gap of rounding size between them, and a
// polygon union does not reliably join polygons that only touch along an edge
// (Clipper leaves AS1's rod and bracket two regions at z = 57.6). This finds
// such shared pieces and returns thin strips that cover them, to be united
// with the loops: the union then overlaps instead of touching.
//
// A piece counts as shared when two edges of different rings run
// antiparallel within `coincidence` of each other, and the run of such edges
// between the same two rings is longer than `min_length` (each edge may be
// short: fitted contours are dense polylines), counting only the edges within
// `coincidence`; edges of the same run within `sliver_width` are covered as
// well. Two rings that merely touch at
// a point — two spheres tangent in the plane — come within `coincidence` only
// along a run far shorter than `min_length`, and stay apart. Pure computation;
// any thread.
#pragma once

#include <vector>

#include "core/slice/layer.hpp"

namespace lamina {

struct SharedBoundaryRule {
    double coincidence = 0;  // mm: how far apart two boundaries may be and still be one
    double min_length = 0;   // mm: how long the shared run must be
    // mm: next to a shared run, the wedge where the two boundaries part, while
    // closer than this, is a sliver of the same contact (a fitted contour
    // rounding the corner where a nut's face meets the rod it sits on) and is
    // covered too. At most `coincidence` means no wedges.
    double sliver_width = 0;
};

// rings: closed, each with its material on the left (counter-clockwise outer
// loops, clockwise holes). Returns counter-clockwise strips, each covering one
// shared edge pair and reaching `coincidence` into the material on both sides.
std::vector<Ring> shared_boundary_strips(const std::vector<const Ring*>& rings,
                                         const SharedBoundaryRule& rule);

}  // namespace lamina
