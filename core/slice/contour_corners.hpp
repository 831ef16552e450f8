// The sharp corners of a contour (for its fit, contour_fit.hpp): the exact
// points where the section turns at one point, as where two faces meet (a
// box's walls, a step's edge, a cylinder meeting a plane). The fit keeps such
// a point as an exact vertex of its curve and fits the pieces on either side
// on their own; a uniform cubic through it would round the corner and
// overshoot it.
//
// A point's turn is the angle between its arms: the directions from the
// nearest point before it and to the nearest point after it that lie
// farther than τ/4 from it (the corner's cluster radius: nearer points, such
// as a refined crossing beside a corner or an imported face's trim point
// 1e-3 mm beyond it, count as the corner). A point is a corner when its turn
// is at least 10° and at least 4 times the turn that the curvature on either
// side predicts there: each arm's far point's own turn, divided by the
// length of that point's arms and multiplied by the length of this one's.
// On a smooth curve the turns follow the curvature κ (a turn ≈ κ times the
// mean of its arms), so a point's turn and its neighbours' scaled turns agree
// within π/2 on any circle, however coarse or uneven its points (radius τ,
// points 0.5τ or 2τ apart), and where a line meets an arc tangentially the
// arc side predicts at least the point's own turn. Only a turn concentrated
// at one point passes. Of corner points within τ/4 of each other (a cluster)
// the one nearest to where the lines of the two sides beyond it meet is the
// corner. Two corners farther apart than τ/4 but next to each other (a wall
// thinner than the points' spacing) predict each other's turn and are left
// to the smooth fit, which holds its τ/2 anyway. Open contours: the end
// points are never corners.
// Pure computation; any thread.
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry/vec.hpp"

namespace lamina {

// Points within this distance of a corner count as the corner: τ/4.
inline double corner_cluster_radius(double tolerance) { return tolerance / 4; }

// Indices of the corner points, increasing.
std::vector<std::size_t> contour_corners(const std::vector<Vec2>& points, bool closed, double tolerance);

}  // namespace lamina
