// The named cells of the point-based slicer (seed paper, "General algorithm
// with anomaly detection"; ALGORITHM.md step 6). Every cell of a layer's
// sparse grid carries one of these states; the pipeline moves cells from the
// voxel states (weak_below, weak_above, strong) to the contour states
// (boundary, interior_boundary, planar, repaired_exterior, exterior).
// Plain values; any thread.
#pragma once

namespace lamina {

enum class CellState : unsigned char {
    empty,              // both voxels empty
    weak_below,         // only the voxel below the plane holds samples
    weak_above,         // only the voxel above the plane holds samples
    strong,             // samples below and above: the surface crosses (or lies in) the plane
    boundary,           // holds an intersection point of a contour
    interior_boundary,  // contour of a hole inside a planar (in-plane face) area
    planar,             // inside an area where a face lies in the plane
    repaired_exterior,  // a strong cell dropped because the contour does not need it
    exterior,           // none of the above after the flood fill
};

const char* to_string(CellState state);

}  // namespace lamina
