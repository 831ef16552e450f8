// What sampling one layer produces (ALGORITHM.md step 4), the input of every
// later step: samples near the plane (position, outward normal, body, face),
// the exact crossing points where the sampled surface meets the plane with
// the links that join neighbouring crossings across the surface (marching
// over each patch's sample grid), and the outlines of patches lying in the
// plane. Reused between layers (clear() keeps the capacity).
#pragma once

#include <vector>

#include "core/geometry/vec.hpp"
#include "core/slice/layer.hpp"
#include "core/slice/patch_index.hpp"

namespace lamina {

// The outward unit normal is not stored but evaluated on demand from the
// sample's tiny patch and its local (s, t) (sample_normal() in
// patch_sampler.hpp): most samples never need it.
struct Sample {
    Vec3 position;
    double height = 0;    // z − z_plane, snapped to 0 within 1e-9 mm
    const TinyPatch* patch = nullptr;
    double s = 0, t = 0;  // local parameters on patch->patch
    int body = 0;
    int face = 0;
    bool reversed = false;  // the face's outward normal is −(Ss × St)
    bool in_plane = false;  // from a patch that lies in the plane
};

// A point on the true intersection of a face with the plane (root-found on
// the patch to ~1e-13 mm). Its outward normal, like a sample's, is evaluated
// on demand (crossing_normal() in patch_sampler.hpp): only the few a
// contour's orientation looks at are ever needed.
struct Crossing {
    Vec2 position;
    const TinyPatch* patch = nullptr;
    double s = 0, t = 0;  // local parameters on patch->patch
    int body = 0;
    int face = 0;
    bool reversed = false;   // the face's outward normal is −(Ss × St)
    bool on_vertex = false;  // lies on a grid point exactly on the plane
    // Whether another crossing may lie at the same point: one on the border
    // of the sampled piece (the neighbouring piece or patch finds it too), on
    // a grid point on the plane (shared by that point's edges) or where a
    // contour leaves the trim. Only these are merged by position when chained.
    bool shareable = true;
};

// Two crossings joined by the surface between them (one cell of a patch grid).
struct CrossingLink {
    int a = 0, b = 0;
};

// A tiny patch lying in the plane: its outline in the plane (the kept points
// of its border; fewer than three when the border lies outside the trim).
struct InPlaneFootprint {
    int body = 0;
    int face = 0;
    Ring outline;
};

struct LayerSamples {
    std::vector<Sample> samples;
    std::vector<Crossing> crossings;
    std::vector<CrossingLink> links;
    std::vector<InPlaneFootprint> footprints;

    void clear() {
        samples.clear();
        crossings.clear();
        links.clear();
        footprints.clear();
    }
};

// |z − z_plane| at or below this counts as on the plane (mm).
constexpr double on_plane_epsilon_mm = 1e-9;

}  // namespace lamina
