// The patch index (ALGORITHM.md steps 1–3): every face of a model decomposed
// into rational Bezier patches, kept in order of their lowest z; the tiny
// patches (flat within τ/4, z-extent at most h; patch_subdivision.hpp) are made
// lazily, only where a slicing plane reaches. A plane moving up (Sweep) halves
// each piece once, when the plane's band first reaches it, and forgets the tiny
// patches the band has left behind: the work is that of subdividing the whole
// model once, spread over the layers, and the memory that of the band — a model
// four times taller needs no more, and the first layer is ready without waiting
// for the rest. Built once per model and tolerance, then read-only: any number
// of threads may query it (each with its own Sweep).
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include "core/geometry/box.hpp"
#include "core/model/model.hpp"
#include "core/nurbs/bezier_patch.hpp"
#include "core/slice/patch_subdivision.hpp"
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

    std::size_t bezier_patch_count() const { return roots_.size(); }
    // Subdivides the whole model to count (nothing is kept): as costly as
    // slicing every layer's share of the subdivision; for reports. Stops at
    // `limit` (a model metres tall has billions: reports say "at least").
    std::size_t tiny_patch_count(std::size_t limit = std::numeric_limits<std::size_t>::max()) const;
    // Where `lamina inspect` and `model.inspect` stop counting (a few seconds).
    static constexpr std::size_t count_limit_for_reports = 2'000'000;
    // Every tiny patch of the model (subdivides everything; for tests).
    std::vector<TinyPatch> all_tiny_patches() const;
    // The union of every tiny patch's control box (found by branch and bound:
    // only the pieces that could widen it are subdivided).
    Box3 bounds() const { return bounds_; }
    const Model& model() const { return model_; }
    const SliceSettings& settings() const { return settings_; }

    // The tiny patches whose control box's z-range comes within τ of z (every
    // patch whose true z-range does is among them), in increasing min z.
    std::vector<TinyPatch> patches_near(double z) const;

    // The active set for a plane moving up: advance_to(z) with non-decreasing z
    // halves only the pieces the band reaches for the first time; a lower z
    // restarts the sweep (costing only the pieces near the new plane). The
    // pointers stay valid until the next advance_to. Holds a reference to the index.
    class Sweep {
    public:
        explicit Sweep(const PatchIndex& index) : index_(&index) {}
        const std::vector<const TinyPatch*>& advance_to(double z);
        // Tiny patches and pending pieces held now (what the band costs in memory).
        std::size_t held_pieces() const { return live_.size() + pending_.size(); }

    private:
        // A pending piece: its lowest control height and where it is kept.
        struct Pending {
            double min_z;
            int slot;
        };
        void restart();
        int free_slot();  // a slot of pieces_ to write a piece into
        void push_pending(int slot);

        const PatchIndex* index_;
        // The pending pieces stay in their slots while the heap orders small
        // entries; a slot freed keeps its buffer for the next piece.
        std::vector<PatchPiece> pieces_;
        std::vector<int> free_slots_;
        std::vector<Pending> pending_;                 // a min-heap on min_z
        std::vector<std::unique_ptr<TinyPatch>> live_;  // made, not yet left behind; lower_first order
        std::vector<const TinyPatch*> active_;
        std::size_t next_root_ = 0;  // first root (by min z) not yet pending
        double last_z_ = 0;
        bool started_ = false;
    };

private:
    Model model_;
    SliceSettings settings_;
    std::vector<PatchPiece> roots_;  // the Bezier patches, sorted by bounds.min.z
    Box3 bounds_;
};

}  // namespace lamina
