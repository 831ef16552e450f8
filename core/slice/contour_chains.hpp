// Contours from the exact crossings (ALGORITHM.md steps 10–11, refined onto
// the true intersection): the crossings of one body are merged where they
// coincide (a crossing on a border shared by two patches or faces is found
// by both), joined along the sampler's links into chains, open ends closer
// than τ are bridged (gaps between faces), and every chain (open ones too)
// is oriented from the outward normals so that the material is on its left
// (the normals of up to 64 nodes spread evenly along the chain: every one on
// a short chain).
// Chains that enclose no area (a plane touching along a ruling or at a pole)
// are dropped: those are touches, found by the cells; so are pieces of a
// ridge in the plane, traced from both sides (an edge twice over between two
// points on the plane). Where the surface is horizontal at a crossing (a
// fillet tangent to the plane) the side comes from just below the plane
// (material_side.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/geometry/ring_area.hpp"
#include "core/geometry/vec.hpp"
#include "core/slice/layer_samples.hpp"

namespace lamina {

struct Contour {
    std::vector<Vec2> points;
    bool closed = true;
    int body = 0;
};

class ContourChainer {
public:
    // Contours of `body` from out.crossings / out.links (crossings of other
    // bodies are ignored). `degenerate_points` receives the points of dropped
    // zero-area chains.
    std::vector<Contour> build(const LayerSamples& samples, int body, double tolerance,
                               std::vector<Vec2>* degenerate_points = nullptr);

private:
    std::vector<int> node_of_;     // crossing → merged node
    std::vector<Vec2> node_position_;
    std::vector<int> node_first_crossing_;  // node → one of its crossings
    std::vector<int> next_crossing_;        // crossing → the next of the same node, −1
    std::vector<std::uint8_t> node_on_vertex_;  // bytes, not bits: read for every edge
    std::vector<int> first_edge_;  // node → its first entry in edge_ids_ (node_count + 1)
    std::vector<int> edge_ids_;    // the edges of every node, node after node
    std::vector<int> fill_;        // scratch: next free entry per node
    std::vector<std::pair<int, int>> edges_;
    std::vector<std::uint8_t> edge_used_;
    std::vector<std::array<int, 3>> ridge_;  // scratch: (lower node, higher node, edge)
    // The merge table (open addressing): a slot is in use when its stamp is
    // the current build's, so it is never cleared between builds.
    struct Slot {
        long long x = 0, y = 0;
        int node = -1;
        unsigned stamp = 0;
    };
    std::vector<Slot> table_;
    unsigned stamp_ = 0;
};

}  // namespace lamina
