// Builds the patch index (Bezier decomposition of every face, the exact bounds)
// and sweeps a plane through it, subdividing lazily. See patch_index.hpp.
#include "core/slice/patch_index.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "core/error.hpp"
#include "core/nurbs/bezier_decomposition.hpp"
#include "core/nurbs/bezier_eval.hpp"

namespace lamina {
namespace {

void check_settings(const SliceSettings& settings) {
    if (!std::isfinite(settings.tolerance_mm) || settings.tolerance_mm <= 0)
        throw InputError("slice settings: tolerance must be a positive number of mm, got " +
                         std::to_string(settings.tolerance_mm));
    if (!std::isfinite(settings.layer_height_mm) || settings.layer_height_mm <= 0)
        throw InputError("slice settings: layer height must be a positive number of mm, got " +
                         std::to_string(settings.layer_height_mm));
}

TinyPatch to_tiny(PatchPiece piece) {
    return TinyPatch{std::move(piece.patch), piece.bounds, piece.body, piece.face};
}

bool box_contains(const Box3& outer, const Box3& inner) {
    return outer.contains(inner.min) && outer.contains(inner.max);
}

// Visits every tiny patch of the pieces, depth first, while `visit` returns
// true.
template <typename Visit>
void subdivide_all(std::vector<PatchPiece> stack, const SliceSettings& settings, Visit&& visit) {
    while (!stack.empty()) {
        PatchPiece piece = std::move(stack.back());
        stack.pop_back();
        if (is_tiny(piece, settings)) {
            if (!visit(std::move(piece))) return;
            continue;
        }
        auto halves = halve(piece, settings);
        stack.push_back(std::move(halves.second));
        stack.push_back(std::move(halves.first));
    }
}

// The union of the tiny patches' control boxes. Seeded with points on the
// surface (inside that union), a piece whose box the union already holds
// cannot widen it and is not subdivided.
Box3 tight_bounds(const std::vector<PatchPiece>& roots, const SliceSettings& settings) {
    Box3 box;
    for (const PatchPiece& root : roots)
        for (double s : {0.0, 0.5, 1.0})
            for (double t : {0.0, 0.5, 1.0}) box.add(evaluate_point(root.patch, s, t));
    std::vector<PatchPiece> stack(roots.begin(), roots.end());
    while (!stack.empty()) {
        PatchPiece piece = std::move(stack.back());
        stack.pop_back();
        if (box_contains(box, piece.bounds)) continue;
        if (is_tiny(piece, settings)) {
            box.add(piece.bounds);
            continue;
        }
        auto halves = halve(piece, settings);
        stack.push_back(std::move(halves.first));
        stack.push_back(std::move(halves.second));
    }
    return box;
}

bool lower_first(const TinyPatch* a, const TinyPatch* b) {
    return std::tie(a->bounds.min.z, a->body, a->face, a->patch.domain.u0, a->patch.domain.v0) <
           std::tie(b->bounds.min.z, b->body, b->face, b->patch.domain.u0, b->patch.domain.v0);
}

}  // namespace

PatchIndex PatchIndex::build(const Model& model, const SliceSettings& settings) {
    check_settings(settings);
    PatchIndex index;
    index.model_ = model;
    index.settings_ = settings;
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
        const Body& body = model.bodies[b];
        for (std::size_t f = 0; f < body.faces.size(); ++f)
            for (BezierPatch& patch : decompose_to_bezier(body.faces[f].surface))
                index.roots_.push_back(
                    make_piece(std::move(patch), static_cast<int>(b), static_cast<int>(f)));
    }
    std::stable_sort(index.roots_.begin(), index.roots_.end(),
                     [](const PatchPiece& a, const PatchPiece& c) {
                         return a.bounds.min.z < c.bounds.min.z;
                     });
    index.bounds_ = tight_bounds(index.roots_, settings);
    return index;
}

std::size_t PatchIndex::tiny_patch_count(std::size_t limit) const {
    std::size_t count = 0;
    subdivide_all(roots_, settings_, [&count, limit](PatchPiece&&) { return ++count < limit; });
    return count;
}

std::vector<TinyPatch> PatchIndex::all_tiny_patches() const {
    std::vector<TinyPatch> all;
    subdivide_all(roots_, settings_, [&all](PatchPiece&& piece) {
        all.push_back(to_tiny(std::move(piece)));
        return true;
    });
    return all;
}

std::vector<TinyPatch> PatchIndex::patches_near(double z) const {
    Sweep sweep(*this);
    std::vector<TinyPatch> near;
    for (const TinyPatch* patch : sweep.advance_to(z)) near.push_back(*patch);
    return near;
}

void PatchIndex::Sweep::restart() {
    pending_.clear();
    free_slots_.clear();
    for (std::size_t slot = pieces_.size(); slot > 0; --slot) free_slots_.push_back(static_cast<int>(slot - 1));
    live_.clear();
    next_root_ = 0;
}

int PatchIndex::Sweep::free_slot() {
    if (free_slots_.empty()) {
        pieces_.emplace_back();
        return static_cast<int>(pieces_.size()) - 1;
    }
    const int slot = free_slots_.back();
    free_slots_.pop_back();
    return slot;
}

void PatchIndex::Sweep::push_pending(int slot) {
    pending_.push_back(Pending{pieces_[static_cast<std::size_t>(slot)].bounds.min.z, slot});
    std::push_heap(pending_.begin(), pending_.end(),
                   [](const Pending& a, const Pending& b) { return a.min_z > b.min_z; });
}

const std::vector<const TinyPatch*>& PatchIndex::Sweep::advance_to(double z) {
    const SliceSettings& settings = index_->settings_;
    const double below = z - settings.tolerance_mm;
    const double above = z + settings.tolerance_mm;
    if (!started_ || z < last_z_) restart();
    started_ = true;
    last_z_ = z;
    // Leave: tiny patches entirely below the plane's band.
    std::erase_if(live_, [below](const std::unique_ptr<TinyPatch>& p) { return p->bounds.max.z < below; });
    // Enter: Bezier patches the band has reached.
    const std::vector<PatchPiece>& roots = index_->roots_;
    while (next_root_ < roots.size() && roots[next_root_].bounds.min.z <= above) {
        const int slot = free_slot();
        pieces_[static_cast<std::size_t>(slot)] = roots[next_root_++];
        push_pending(slot);
    }
    // Halve what the band reaches; a piece already below it is never needed again.
    const auto higher_min = [](const Pending& a, const Pending& b) { return a.min_z > b.min_z; };
    const std::size_t kept = live_.size();  // sorted by lower_first
    while (!pending_.empty() && pending_.front().min_z <= above) {
        std::pop_heap(pending_.begin(), pending_.end(), higher_min);
        const int slot = pending_.back().slot;
        pending_.pop_back();
        if (pieces_[static_cast<std::size_t>(slot)].bounds.max.z < below) {
            free_slots_.push_back(slot);
            continue;
        }
        if (is_tiny(pieces_[static_cast<std::size_t>(slot)], settings)) {
            live_.push_back(std::make_unique<TinyPatch>(to_tiny(std::move(pieces_[static_cast<std::size_t>(slot)]))));
            free_slots_.push_back(slot);
            continue;
        }
        const int first = free_slot(), second = free_slot();  // before the references below
        halve(pieces_[static_cast<std::size_t>(slot)], settings, pieces_[static_cast<std::size_t>(first)],
              pieces_[static_cast<std::size_t>(second)]);
        free_slots_.push_back(slot);
        push_pending(first);
        push_pending(second);
    }
    // The new tiny patches sorted among themselves, then merged with the
    // kept ones: live_ stays in lower_first order without sorting it whole.
    const auto by_lower_first = [](const std::unique_ptr<TinyPatch>& a, const std::unique_ptr<TinyPatch>& b) {
        return lower_first(a.get(), b.get());
    };
    const auto first_new = live_.begin() + static_cast<std::ptrdiff_t>(kept);
    std::sort(first_new, live_.end(), by_lower_first);
    std::inplace_merge(live_.begin(), first_new, live_.end(), by_lower_first);
    active_.clear();
    for (const auto& patch : live_) active_.push_back(patch.get());
    return active_;
}

}  // namespace lamina
