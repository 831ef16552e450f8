// Closing a body's open contour along the edge of a face lying in the plane.
// Where a wall meets a face in the plane along an edge that no crossing
// traces — a fillet tangent to the in-plane face along their common edge,
// its arc peaking between two grid points of its patch, so that none of them
// lies on the plane (linkrods' bar top, at z = 1.474931) — the wall's
// contour stops at the face's edge at both ends. The section there is the
// closure of the sections beside the plane; the face in the plane is part of
// it, and the contour continues along the face's edge: from its last point
// along the face's ring, in the ring's own direction (the face's material on
// its left, as the contour's), back to its first point.
#pragma once

#include <optional>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/slice/layer.hpp"

namespace lamina {

// The closed ring made of `chain` (oriented: material on its left) and the
// part of one of `face_rings` from the chain's last point to its first, when
// both of its ends lie within `tolerance` of that ring; nullopt otherwise.
std::optional<Ring> close_along_planar_face(const std::vector<Vec2>& chain,
                                            const std::vector<std::vector<Ring>>& face_rings,
                                            double tolerance);

}  // namespace lamina
