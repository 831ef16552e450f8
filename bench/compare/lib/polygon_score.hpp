// Scoring a layer against an exact section given as polygons rather than as
// analytic curves: the shared STEP models, whose exact answer is
// OpenCASCADE's plane section (discretised far below the tolerance), and the
// layers of other slicers. Topology errors are a wrong number of regions, a
// region split in two or merged, a missing or spurious region, a wrong number
// of holes in a region and a wrong planar flag; touch features are not scored
// (a polygon section has none). As in the analytic oracle, an exact region or
// hole thinner than the tolerance (every point of it within tolerance/2 of
// its outline) may be missing from the layer. The Hausdorff error is the symmetric distance
// between the output rings and the exact rings, both sampled finely. Pure
// computation.
#pragma once

#include <vector>

#include "bench/compare/lib/layer_score.hpp"
#include "core/slice/layer.hpp"

namespace lamina::compare {

struct PolygonSection {
    double z = 0;
    std::vector<Region> regions;  // outer counter-clockwise, holes clockwise
};

LayerScore score_against_polygons(const Layer& layer, const PolygonSection& exact, double tolerance);

}  // namespace lamina::compare
