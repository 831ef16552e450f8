// Scoring a layer against the exact section (see layer_score.hpp).
#include "bench/compare/lib/layer_score.hpp"

#include <cmath>

#include "tests/core/slice/support/section_metrics.hpp"

namespace lamina::compare {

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
    else if (!rings.empty()) score.hausdorff = testing::hausdorff(rings, loops, tolerance / 10).value();
    score.area_error = std::abs(area - score.exact_area);
    return score;
}

}  // namespace lamina::compare
