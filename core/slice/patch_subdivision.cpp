// The subdivision rule of the patch index: see patch_subdivision.hpp.
#include "core/slice/patch_subdivision.hpp"

#include <algorithm>
#include <cmath>

#include "core/nurbs/patch_bounds.hpp"
#include "core/slice/patch_halving.hpp"
#include "core/slice/projected_net.hpp"

namespace lamina {
namespace {

// Subdivision stops at this depth even if the criteria are not met (a
// degenerate or wildly curved net); 2^40 pieces are never reached in practice.
constexpr int max_subdivision_depth = 40;

// Length of the control polygon along s (rows: i varies) and along t, the
// largest over all rows/columns: which direction to split.
void control_extents(const ProjectedNet& net, double& along_s, double& along_t) {
    along_s = 0;
    along_t = 0;
    for (int j = 0; j < net.cols; ++j) {
        double length = 0;
        for (int i = 0; i + 1 < net.rows; ++i) length += distance(net.at(i + 1, j), net.at(i, j));
        along_s = std::max(along_s, length);
    }
    for (int i = 0; i < net.rows; ++i) {
        double length = 0;
        for (int j = 0; j + 1 < net.cols; ++j) length += distance(net.at(i, j + 1), net.at(i, j));
        along_t = std::max(along_t, length);
    }
}

bool low_enough(const PatchPiece& piece, const SliceSettings& settings) {
    return piece.bounds.max.z - piece.bounds.min.z <= settings.layer_height_mm;
}

}  // namespace

PatchPiece make_piece(BezierPatch patch, int body, int face, int depth) {
    Box3 bounds = control_bounds(patch);
    return PatchPiece{std::move(patch), bounds, body, face, depth};
}

bool is_tiny(const PatchPiece& piece, const SliceSettings& settings) {
    if (piece.depth >= max_subdivision_depth) return true;
    return low_enough(piece, settings) &&
           flat_within(piece.patch, settings.tolerance_mm / 4);
}

void halve(const PatchPiece& piece, const SliceSettings& settings, PatchPiece& first,
           PatchPiece& second) {
    ProjectedNet net;
    project_points(piece.patch, net);
    // Too tall: across its rise (largest_rise), else along its longer control polygon.
    double along_s = 0, along_t = 0;
    if (!low_enough(piece, settings)) {
        along_s = largest_rise(net, true);
        along_t = largest_rise(net, false);
    } else {
        control_extents(net, along_s, along_t);
    }
    // halve_into: de Casteljau at ½, the same sums as split_u / split_v at
    // 0.5 (so the same tiny patches), without their copies and scratch.
    halve_into(piece.patch, along_s >= along_t, first.patch, second.patch);
    for (PatchPiece* half : {&first, &second}) {
        half->bounds = control_bounds(half->patch);
        half->body = piece.body;
        half->face = piece.face;
        half->depth = piece.depth + 1;
    }
}

std::pair<PatchPiece, PatchPiece> halve(const PatchPiece& piece, const SliceSettings& settings) {
    std::pair<PatchPiece, PatchPiece> halves;
    halve(piece, settings, halves.first, halves.second);
    return halves;
}

}  // namespace lamina
