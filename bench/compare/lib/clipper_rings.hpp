// Between the comparison's rings (mm, doubles) and Clipper's integer paths
// (nanometres), and from a Clipper polygon tree to regions with holes: the
// conversions the tessellation baseline, the G-code wall reader, the polygon
// scorer and the OpenCASCADE section share. Pure computation.
#pragma once

#include <vector>

#include <polyclipping/clipper.hpp>

#include "core/slice/layer.hpp"

namespace lamina::compare {

constexpr double kClipperScale = 1e6;  // Clipper units per mm: nanometres

// The ring in Clipper units, moved by `shift` (mm) first.
ClipperLib::Path to_clipper(const std::vector<Vec2>& ring, Vec2 shift = {0, 0});
Ring from_clipper(const ClipperLib::Path& path);

// The regions of a polygon tree: each outer contour with the holes right
// inside it, then the islands inside those holes as regions of their own.
std::vector<Region> regions_of(const ClipperLib::PolyNode& tree);

}  // namespace lamina::compare
