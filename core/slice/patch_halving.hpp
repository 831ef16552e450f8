// Halving a rational Bezier patch at s = ½ or t = ½ into two patches the
// caller owns and reuses: the sampler's inner subdivision (ALGORITHM.md
// step 4) splits thousands of small pieces per layer, and writing the halves
// into kept buffers costs no allocation; the patch index's subdivision into
// tiny patches (patch_subdivision.hpp) halves with it too. Same de Casteljau arithmetic, in the
// same order, as split_u / split_v of core/nurbs/subdivision.hpp: the halves
// are identical to theirs. Pure function; any thread.
#pragma once

#include "core/nurbs/bezier_patch.hpp"

namespace lamina {

// first ← [0, ½], second ← [½, 1] of `patch` along s (along_s) or t; their
// domains are the halves of the patch's. `first`, `second` must not alias `patch`.
void halve_into(const BezierPatch& patch, bool along_s, BezierPatch& first, BezierPatch& second);

}  // namespace lamina
