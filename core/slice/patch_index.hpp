// The patch index (ALGORITHM.md steps 1–3): every face of a model decomposed
// into rational Bezier patches, each subdivided into tiny patches (flat within
// τ/4, z-extent at most h), ordered by z so that a slicing plane finds the
// tiny patches near it without looking at the others. Built once per model
// and tolerance, then read-only: any number of threads may query it.
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry/box.hpp"
#include "core/model/model.hpp"
#include "core/nurbs/bezier_patch.hpp"
#include "core/slice/slice_settings.hpp"

namespace lamina {

struct TinyPatch {
    BezierPatch patch;
    Box3 bounds;  // of the control net: contains the patch
    int body = 0;
    int face = 0;
};

class PatchIndex {
public:
    // Throws InputError (naming body and face) for an invalid setting or surface.
    static PatchIndex build(const Model& model, const SliceSettings& settings);

    std::size_t bezier_patch_count() const { return bezier_patch_count_; }
    std::size_t tiny_patch_count() const { return patches_.size(); }
    Box3 bounds() const { return bounds_; }
    const Model& model() const { return model_; }
    const SliceSettings& settings() const { return settings_; }
    // Sorted by bounds.min.z.
    const std::vector<TinyPatch>& patches() const { return patches_; }

    // The tiny patches whose z-range comes within τ of z: every patch whose
    // true z-range does is in the list (the bounds are conservative), in
    // increasing order of bounds.min.z.
    std::vector<const TinyPatch*> patches_near(double z) const;

    // The active set for a plane moving up: advance_to(z) with non-decreasing z
    // costs only the patches that enter or leave since the last call; a lower
    // z restarts the sweep. Holds a reference to the index.
    class Sweep {
    public:
        explicit Sweep(const PatchIndex& index) : index_(&index) {}
        const std::vector<const TinyPatch*>& advance_to(double z);

    private:
        const PatchIndex* index_;
        std::vector<const TinyPatch*> active_;
        std::size_t next_ = 0;  // first patch (by min z) not yet entered
        double last_z_ = 0;
        bool started_ = false;
    };

private:
    Model model_;
    SliceSettings settings_;
    std::vector<TinyPatch> patches_;
    std::vector<double> min_z_;  // patches_[i].bounds.min.z, for binary search
    double max_z_extent_ = 0;    // largest bounds z-extent of any tiny patch
    std::size_t bezier_patch_count_ = 0;
    Box3 bounds_;
};

}  // namespace lamina
