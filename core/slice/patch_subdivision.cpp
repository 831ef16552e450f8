// The subdivision rule of the patch index: see patch_subdivision.hpp.
#include "core/slice/patch_subdivision.hpp"

#include <algorithm>
#include <cmath>

#include "core/nurbs/knot_vector.hpp"
#include "core/nurbs/patch_bounds.hpp"
#include "core/slice/patch_halving.hpp"

namespace lamina {
namespace {

// Subdivision stops at this depth even if the criteria are not met (a
// degenerate or wildly curved net); 2^40 pieces are never reached in practice.
constexpr int max_subdivision_depth = 40;

// The control points projected once (the rules below read each several
// times), in plain doubles: an array of Vec3 would be zero-filled, all
// 26 × 26 of it, on every call.
struct ProjectedPoints {
    double xyz[3 * (kMaxDegree + 1) * (kMaxDegree + 1)];
    int cols = 0;
    explicit ProjectedPoints(const BezierPatch& patch) : cols(patch.cols()) {
        for (int i = 0; i < patch.rows(); ++i)
            for (int j = 0; j < cols; ++j) {
                const Vec3 p = patch.cp(i, j).project();
                double* out = &xyz[3 * (i * cols + j)];
                out[0] = p.x;
                out[1] = p.y;
                out[2] = p.z;
            }
    }
    Vec3 operator()(int i, int j) const {
        const double* p = &xyz[3 * (i * cols + j)];
        return {p[0], p[1], p[2]};
    }
};

// Length of the control polygon along s (rows: i varies) and along t, the
// largest over all rows/columns: which direction to split.
void control_extents(const BezierPatch& patch, const ProjectedPoints& p, double& along_s, double& along_t) {
    along_s = 0;
    along_t = 0;
    for (int j = 0; j < patch.cols(); ++j) {
        double length = 0;
        for (int i = 0; i + 1 < patch.rows(); ++i) length += distance(p(i + 1, j), p(i, j));
        along_s = std::max(along_s, length);
    }
    for (int i = 0; i < patch.rows(); ++i) {
        double length = 0;
        for (int j = 0; j + 1 < patch.cols(); ++j) length += distance(p(i, j + 1), p(i, j));
        along_t = std::max(along_t, length);
    }
}

// How much z changes along s and along t over the net: the direction that
// reduces the z-extent fastest when split.
void z_variation(const BezierPatch& patch, const ProjectedPoints& p, double& along_s, double& along_t) {
    along_s = 0;
    along_t = 0;
    for (int i = 0; i + 1 < patch.rows(); ++i)
        for (int j = 0; j < patch.cols(); ++j) along_s = std::max(along_s, std::abs(p(i + 1, j).z - p(i, j).z));
    for (int i = 0; i < patch.rows(); ++i)
        for (int j = 0; j + 1 < patch.cols(); ++j) along_t = std::max(along_t, std::abs(p(i, j + 1).z - p(i, j).z));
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

std::pair<PatchPiece, PatchPiece> halve(const PatchPiece& piece, const SliceSettings& settings) {
    const ProjectedPoints points(piece.patch);
    double along_s = 0, along_t = 0;
    if (!low_enough(piece, settings)) z_variation(piece.patch, points, along_s, along_t);
    else control_extents(piece.patch, points, along_s, along_t);
    // halve_into: de Casteljau at ½, the same sums as split_u / split_v at
    // 0.5 (so the same tiny patches), without their copies and scratch.
    std::pair<PatchPiece, PatchPiece> halves{PatchPiece{{}, {}, piece.body, piece.face, piece.depth + 1},
                                             PatchPiece{{}, {}, piece.body, piece.face, piece.depth + 1}};
    halve_into(piece.patch, along_s >= along_t, halves.first.patch, halves.second.patch);
    halves.first.bounds = control_bounds(halves.first.patch);
    halves.second.bounds = control_bounds(halves.second.patch);
    return halves;
}

}  // namespace lamina
