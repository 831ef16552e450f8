// What a group of STRONG cells is, from the WEAK cells around it (seed:
// "the line and curve touch cases"; ALGORITHM.md step 8), and the
// point-touch rule of the ordering step (step 10).
#pragma once

#include <vector>

#include "core/geometry/vec.hpp"

namespace lamina {

enum class ContactKind {
    crossing,       // WEAK_ABOVE and WEAK_BELOW neighbours: the surface crosses the plane
    touch_above,    // only WEAK_ABOVE neighbours: the surface stays above, touching
    touch_below,    // only WEAK_BELOW neighbours: the surface stays below, touching
    perpendicular,  // no weak neighbour at all: every examined cell has both voxels
};

ContactKind classify_contact(bool weak_above_nearby, bool weak_below_nearby);
const char* to_string(ContactKind kind);

// Point touch: one boundary point → that point; two → their average.
// Requires 1 or 2 points.
Vec2 point_touch_position(const std::vector<Vec2>& boundary_points);

// An open touch polyline is a line when every point lies within `tolerance`
// of the segment between its ends.
bool is_straight(const std::vector<Vec2>& polyline, double tolerance);

}  // namespace lamina
