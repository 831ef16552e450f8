// The point-based layer slicer (ALGORITHM.md steps 4–13): for one slicing
// height, sample the tiny patches near the plane, classify a sparse grid of
// τ × τ cells, separate, trace and refine the contours onto the true
// intersection, fit B-splines, detect touches and planar areas, and build
// the layer's regions as the non-zero union over all bodies.
//
// slice_layer() is the free-function face; LayerSlicer keeps its buffers
// between successive layers (one LayerSlicer per thread; the PatchIndex may
// be shared between threads).
#pragma once

#include <memory>
#include <vector>

#include "core/geometry/box.hpp"
#include "core/slice/layer.hpp"
#include "core/slice/patch_index.hpp"
#include "core/slice/slice_diagnostics.hpp"
#include "core/slice/slice_settings.hpp"

namespace lamina {

Layer slice_layer(const PatchIndex& index, double z, const SliceSettings& settings,
                  SliceDiagnostics* diagnostics = nullptr);

class LayerSlicer {
public:
    LayerSlicer(const PatchIndex& index, const SliceSettings& settings);
    ~LayerSlicer();
    LayerSlicer(LayerSlicer&&) noexcept;
    LayerSlicer& operator=(LayerSlicer&&) noexcept;

    // Any z, in any order (increasing z reuses the sweep's active set).
    Layer slice(double z, SliceDiagnostics* diagnostics = nullptr);

private:
    struct Engine;
    std::unique_ptr<Engine> engine_;
};

// The slicing heights of a model: z = zmin + (i + ½)·h for every layer whose
// plane lies inside [zmin, zmax]. Throws InputError for h ≤ 0.
std::vector<double> layer_heights(const Box3& model_bounds, const SliceSettings& settings);

}  // namespace lamina
