// Building an exact section (exact_sections.hpp) from closed curves that an
// analytic oracle has sampled: each curve becomes a loop of segments, loops
// are nested into regions with holes (outer counter-clockwise, holes
// clockwise), and a region small enough to lie within τ of a point or a
// segment gets that zero-area feature as its Thinness, so a slicer may report
// the feature instead at a τ above the region's thickness.
#pragma once

#include <string>
#include <vector>

#include "core/geometry/vec.hpp"
#include "tests/core/slice/support/exact_sections.hpp"

namespace lamina::testing {

// A closed polyline (last point not repeating the first) as a loop of segments.
ExactLoop polyline_loop(const std::vector<Vec2>& points);

// The loop's vertex farthest from its centroid (named in descriptions).
Vec2 loop_probe(const ExactLoop& loop);

// Nest the simple closed loops (any orientation; they may touch at points) into
// regions and add them to `section`. `thin_side` is the side a thin region's
// zero-area feature has its material on.
void add_nested_regions(ExactSection& section, std::vector<ExactLoop> loops, MaterialSide thin_side,
                        const std::string& what);

// The zero-area feature nearest a small region bounded by `loop` (a point at its
// centre, or the segment between its two farthest points when it is elongated),
// and the farthest distance of the loop from it.
Thinness thinness_of(const ExactLoop& loop, MaterialSide side);

}  // namespace lamina::testing
