// How far one slicer's layer is from the exact section (the analytic oracle
// of tests/core/slice/support): the topology errors (regions, holes, touch
// features, planar flag, ring orientation) as the oracle's sentences, the
// symmetric Hausdorff distance to the exact curves, and the area error. The
// comparison tolerance is the method's own (chord t or τ). Pure computation.
#pragma once

#include <string>
#include <vector>

#include "core/slice/layer.hpp"
#include "tests/core/slice/support/exact_sections.hpp"

namespace lamina::compare {

struct LayerScore {
    std::vector<std::string> topology_errors;  // empty: the topology is right
    std::vector<std::string> geometry_errors;  // Hausdorff or area beyond the τ-band
    double hausdorff = 0;                      // mm; < 0 when one side is empty and the other not
    double area_error = 0;                     // |output area − exact area|, mm²
    double exact_area = 0;
};

LayerScore score_layer(const Layer& layer, const testing::ExactSection& exact, double tolerance);

}  // namespace lamina::compare
