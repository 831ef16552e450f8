// Scoring a layer against the exact section (see layer_score.hpp).
#include "bench/compare/lib/layer_score.hpp"

#include <algorithm>
#include <cmath>

#include "bench/compare/lib/segment_distance.hpp"

#include "tests/core/slice/support/section_metrics.hpp"

namespace lamina::compare {
namespace {

// The symmetric Hausdorff distance between the output rings and the exact
// curves, both sampled every `spacing` (the exact curves as the polyline of
// their samples: within spacing²/8R of the curve, far below the spacing).
double exact_hausdorff(const std::vector<const Ring*>& rings, const std::vector<const testing::ExactLoop*>& loops,
                       double spacing) {
    SegmentDistance to_output, to_exact;
    std::vector<std::vector<Vec2>> samples;
    for (const testing::ExactLoop* loop : loops) {
        samples.push_back(loop->sample(spacing));
        to_exact.add(samples.back(), true);
    }
    for (const Ring* r : rings) to_output.add(*r, true);
    to_output.build();
    to_exact.build();
    std::vector<const Ring*> exact_polylines;
    for (const std::vector<Vec2>& loop : samples) exact_polylines.push_back(&loop);
    return std::max(farthest_sample(rings, to_exact, spacing), farthest_sample(exact_polylines, to_output, spacing));
}

}  // namespace

LayerScore score_layer(const Layer& layer, const testing::ExactSection& exact, double tolerance) {
    LayerScore score;
    for (std::string& problem : testing::compare_layer(layer, exact, tolerance)) {
        const bool geometric = problem.rfind("Hausdorff distance", 0) == 0 || problem.rfind("area ", 0) == 0;
        (geometric ? score.geometry_errors : score.topology_errors).push_back(std::move(problem));
    }
    std::vector<const Ring*> rings;
    double area = 0;
    for (const Region& r : layer.regions) {
        rings.push_back(&r.outer);
        for (const Ring& h : r.holes) rings.push_back(&h);
        area += testing::region_area(r);
    }
    std::vector<const testing::ExactLoop*> loops;
    for (const testing::ExactRegion& r : exact.regions) {
        loops.push_back(&r.outer);
        for (const testing::ExactHole& h : r.holes) loops.push_back(&h.loop);
        score.exact_area += r.area();
    }
    if (rings.empty() != loops.empty()) score.hausdorff = -1;
    else if (!rings.empty()) score.hausdorff = exact_hausdorff(rings, loops, tolerance / 10);
    score.area_error = std::abs(area - score.exact_area);
    return score;
}

}  // namespace lamina::compare
