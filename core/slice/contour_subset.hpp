// The points of a contour that its B-spline interpolates (contour_fit.hpp).
// A span of the subset may skip points as long as they lie within a chord
// tolerance of the span's chord: the spans then follow the curvature (on a
// circle of radius R, chord tolerance c gives spans of about √(8Rc)), not a
// fixed length. The longest admissible span from each start is found in one
// pass over the points (the cone of chord directions that pass within the
// tolerance of every point so far narrows point by point: O(1) a point).
// A uniform cubic interpolating a subset strays where neighbouring spans
// differ much in length or meet at a corner, so the subset can be graded:
// the pieces at a corner of turning angle θ at most corner_span · max(1, 1/θ)
// long, and no piece more than about twice as long as its neighbour (pieces
// shorter than corner_span / 2 count as corner_span / 2): a long straight
// side between two corners gets pieces doubling from each corner.
// Pure computation; any thread.
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry/vec.hpp"

namespace lamina {

// Indices into `points`, increasing, starting at 0. Open: the last is n − 1.
// Closed: all below n (the last span runs back to point 0). Every skipped
// point lies within chord_tolerance of its span's chord; spans are at most
// max_span long (max_span <= 0: no limit).
std::vector<std::size_t> chord_subset(const std::vector<Vec2>& points, bool closed,
                                      double chord_tolerance, double max_span);

// The same pass over points from..to (to may be ≥ n: past the end of a
// closed contour, wrapped), as an open piece: appends `from` and the chosen
// points after it, all below n, not `to` (the next piece's start).
void append_chord_subset(const std::vector<Vec2>& points, std::size_t from, std::size_t to,
                         double chord_tolerance, double max_span, std::vector<std::size_t>& chosen);

// Adds points of `points` to `chosen` (a chord_subset; closed: increasing,
// any start) so that its spans are graded as described above. At the
// `corners` (indices of points, increasing), where the fit breaks, spans are
// not limited, as at open ends.
void grade_subset(const std::vector<Vec2>& points, bool closed, double corner_span,
                  std::vector<std::size_t>& chosen, const std::vector<std::size_t>& corners = {});

// Closed subsets: the last two spans (the greedy pass leaves the one back to
// point 0 as a remainder, often short) made about equally long where the
// points skipped stay within the chord tolerance.
void balance_closing_span(const std::vector<Vec2>& points, double chord_tolerance,
                          std::vector<std::size_t>& chosen);

// Next to each corner (contour_corners.hpp; indices of points, increasing,
// each in `chosen`): the chosen points within `cluster_radius` of it are
// dropped (they count as the corner, which the curve passes through); then
// a span less than half as long as the span beyond it (where the sampler's
// coarse crossings meet a corner the points are unevenly spaced: 0.028 and
// 0.0094 mm either side of a box's corner at τ = 0.02) loses its far point
// if the points it then skips stay within the chord tolerance of the longer
// chord, else has it moved to where the two spans are about equally long if
// both still hold their points. A uniform cubic leaving a corner along a
// span much shorter than the next one turns back beyond the corner first.
void balance_corner_spans(const std::vector<Vec2>& points, bool closed, const std::vector<std::size_t>& corners,
                          double cluster_radius, double chord_tolerance, std::vector<std::size_t>& chosen);

// Splits each listed span (span k runs from chosen[k] to the next chosen
// point) at the point halfway between its ends by index; spans without a
// point between their ends stay. Returns whether any span was split.
bool split_spans(std::size_t point_count, bool closed, const std::vector<int>& spans,
                 std::vector<std::size_t>& chosen);

}  // namespace lamina
