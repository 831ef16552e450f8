// Builds the patch index (ALGORITHM.md steps 1–3) and answers "which tiny
// patches are near this plane": Bezier decomposition of every face (kernel),
// then subdivision until each piece is flat within τ/4 and its control net's
// z-extent is at most h. Queries use a binary search on the sorted minimum z
// and the largest z-extent, so a query costs O(log n + patches returned).
#include "core/slice/patch_index.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/nurbs/bezier_decomposition.hpp"
#include "core/nurbs/patch_bounds.hpp"
#include "core/nurbs/subdivision.hpp"

namespace lamina {
namespace {

// Subdivision stops at this depth even if the criteria are not met (a
// degenerate or wildly curved net); 2^40 pieces are never reached in practice.
constexpr int max_subdivision_depth = 40;

// Length of the control polygon along s (rows: i varies) and along t, the
// largest over all rows/columns: which direction to split.
void control_extents(const BezierPatch& patch, double& along_s, double& along_t) {
    along_s = 0;
    along_t = 0;
    for (int j = 0; j < patch.cols(); ++j) {
        double length = 0;
        for (int i = 0; i + 1 < patch.rows(); ++i)
            length += distance(patch.cp(i + 1, j).project(), patch.cp(i, j).project());
        along_s = std::max(along_s, length);
    }
    for (int i = 0; i < patch.rows(); ++i) {
        double length = 0;
        for (int j = 0; j + 1 < patch.cols(); ++j)
            length += distance(patch.cp(i, j + 1).project(), patch.cp(i, j).project());
        along_t = std::max(along_t, length);
    }
}

// How much z changes along s and along t over the net: the direction that
// reduces the z-extent fastest when split.
void z_variation(const BezierPatch& patch, double& along_s, double& along_t) {
    along_s = 0;
    along_t = 0;
    for (int i = 0; i + 1 < patch.rows(); ++i)
        for (int j = 0; j < patch.cols(); ++j)
            along_s = std::max(along_s, std::abs(patch.cp(i + 1, j).project().z -
                                                 patch.cp(i, j).project().z));
    for (int i = 0; i < patch.rows(); ++i)
        for (int j = 0; j + 1 < patch.cols(); ++j)
            along_t = std::max(along_t, std::abs(patch.cp(i, j + 1).project().z -
                                                 patch.cp(i, j).project().z));
}

void subdivide(const BezierPatch& patch, int depth, const SliceSettings& settings, int body,
               int face, std::vector<TinyPatch>& out) {
    Box3 bounds = control_bounds(patch);
    bool flat = flatness_deviation(patch) <= settings.tolerance_mm / 4;
    bool low = bounds.max.z - bounds.min.z <= settings.layer_height_mm;
    if ((flat && low) || depth >= max_subdivision_depth) {
        out.push_back(TinyPatch{patch, bounds, body, face});
        return;
    }
    bool split_along_s;
    if (!low) {
        double zs = 0, zt = 0;
        z_variation(patch, zs, zt);
        split_along_s = zs >= zt;
    } else {
        double ls = 0, lt = 0;
        control_extents(patch, ls, lt);
        split_along_s = ls >= lt;
    }
    auto halves = split_along_s ? split_u(patch) : split_v(patch);
    subdivide(halves.first, depth + 1, settings, body, face, out);
    subdivide(halves.second, depth + 1, settings, body, face, out);
}

void check_settings(const SliceSettings& settings) {
    if (!std::isfinite(settings.tolerance_mm) || settings.tolerance_mm <= 0)
        throw InputError("slice settings: tolerance must be a positive number of mm, got " +
                         std::to_string(settings.tolerance_mm));
    if (!std::isfinite(settings.layer_height_mm) || settings.layer_height_mm <= 0)
        throw InputError("slice settings: layer height must be a positive number of mm, got " +
                         std::to_string(settings.layer_height_mm));
}

}  // namespace

PatchIndex PatchIndex::build(const Model& model, const SliceSettings& settings) {
    check_settings(settings);
    PatchIndex index;
    index.model_ = model;
    index.settings_ = settings;
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
        const Body& body = model.bodies[b];
        for (std::size_t f = 0; f < body.faces.size(); ++f) {
            std::vector<BezierPatch> beziers = decompose_to_bezier(body.faces[f].surface);
            index.bezier_patch_count_ += beziers.size();
            for (const BezierPatch& patch : beziers)
                subdivide(patch, 0, settings, static_cast<int>(b), static_cast<int>(f),
                          index.patches_);
        }
    }
    std::stable_sort(index.patches_.begin(), index.patches_.end(),
                     [](const TinyPatch& a, const TinyPatch& b) {
                         return a.bounds.min.z < b.bounds.min.z;
                     });
    index.min_z_.reserve(index.patches_.size());
    for (const TinyPatch& patch : index.patches_) {
        index.min_z_.push_back(patch.bounds.min.z);
        index.max_z_extent_ = std::max(index.max_z_extent_, patch.bounds.max.z - patch.bounds.min.z);
        index.bounds_.add(patch.bounds);
    }
    return index;
}

std::vector<const TinyPatch*> PatchIndex::patches_near(double z) const {
    double tau = settings_.tolerance_mm;
    // Every patch near z has min z in [z - τ - max extent, z + τ].
    auto first = std::lower_bound(min_z_.begin(), min_z_.end(), z - tau - max_z_extent_);
    auto last = std::upper_bound(min_z_.begin(), min_z_.end(), z + tau);
    std::vector<const TinyPatch*> result;
    for (auto it = first; it != last; ++it) {
        const TinyPatch& patch = patches_[static_cast<std::size_t>(it - min_z_.begin())];
        if (patch.bounds.max.z >= z - tau) result.push_back(&patch);
    }
    return result;
}

const std::vector<const TinyPatch*>& PatchIndex::Sweep::advance_to(double z) {
    double tau = index_->settings_.tolerance_mm;
    const std::vector<TinyPatch>& all = index_->patches_;
    if (!started_ || z < last_z_) {
        active_.clear();
        next_ = 0;
        started_ = true;
    }
    last_z_ = z;
    // Leave: patches entirely below the plane's band. Kept in min-z order.
    std::erase_if(active_, [&](const TinyPatch* p) { return p->bounds.max.z < z - tau; });
    // Enter: patches whose min z has come within the band.
    while (next_ < all.size() && all[next_].bounds.min.z <= z + tau) {
        if (all[next_].bounds.max.z >= z - tau) active_.push_back(&all[next_]);
        ++next_;
    }
    return active_;
}

}  // namespace lamina
