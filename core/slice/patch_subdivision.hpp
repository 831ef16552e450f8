// The subdivision rule of the patch index (ALGORITHM.md step 2): a piece of a
// Bezier patch is tiny once it is flat within τ/4 and its control net's
// z-extent is at most one layer height; otherwise it is halved — across z while
// it is too tall, else along its longer control polygon. The rule depends only
// on the piece, never on a slicing height, so subdividing lazily (only the
// pieces a plane reaches) gives exactly the tiny patches a full subdivision does.
#pragma once

#include <utility>

#include "core/geometry/box.hpp"
#include "core/nurbs/bezier_patch.hpp"
#include "core/slice/slice_settings.hpp"

namespace lamina {

// A piece of one face's Bezier patch on its way to tiny patches.
struct PatchPiece {
    BezierPatch patch;
    Box3 bounds;  // of the control net: contains the piece
    int body = 0;
    int face = 0;
    int depth = 0;  // halvings since the Bezier patch
};

PatchPiece make_piece(BezierPatch patch, int body, int face, int depth = 0);

// Whether the piece is a tiny patch (or so deep that it must stop).
bool is_tiny(const PatchPiece& piece, const SliceSettings& settings);

// The two halves of a piece that is not tiny.
std::pair<PatchPiece, PatchPiece> halve(const PatchPiece& piece, const SliceSettings& settings);
// The same, written into `first` and `second` (reusing their buffers); they
// must not be `piece`.
void halve(const PatchPiece& piece, const SliceSettings& settings, PatchPiece& first,
           PatchPiece& second);

}  // namespace lamina
