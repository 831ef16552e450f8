// De Casteljau subdivision of a rational Bezier patch in homogeneous
// coordinates (ALGORITHM.md step 2): split into two patches along s (the
// face's u) or t (the face's v). Pure functions; any thread.
#pragma once

#include <utility>

#include "core/nurbs/bezier_patch.hpp"

namespace lamina {

// Splits at local s (0 < s < 1): first covers [0, s], second [s, 1] of the
// parent; their domains are the corresponding parts of the parent's domain
// (the halves for s = 0.5).
std::pair<BezierPatch, BezierPatch> split_u(const BezierPatch& patch, double s = 0.5);
std::pair<BezierPatch, BezierPatch> split_v(const BezierPatch& patch, double t = 0.5);

}  // namespace lamina
