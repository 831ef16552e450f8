// One cell of the comparison (a model, a method, a tolerance) swept over the
// model's heights: each layer sliced, timed (the thread's CPU time), scored
// against the exact section of its height, and turned into a Row; the
// touch-height layers of the picture tolerances are kept. The exact sections
// are computed once per model by the caller and shared by every cell: the
// example models (analytic oracle) and the STEP models (OpenCASCADE's
// polygon section) differ only in the type of the exact answer and in the
// scoring function. Runs on the calling thread.
#pragma once

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "bench/compare/lib/comparison_run.hpp"
#include "bench/compare/lib/cpu_clock.hpp"

namespace lamina::compare {

struct Height {
    double z = 0;
    HeightKind kind = HeightKind::ordinary;
};

struct SweepCell {
    std::string model;
    Method method = Method::tessellation;
    double tolerance = 0;
    bool verbose = false;
};

Row row_of(const SweepCell& cell, const Height& h, LayerScore score, double layer_ms);

// Whether the cell's touch layers go into the side-by-side pictures.
bool pictured(const SweepCell& cell);

// exact[k] is the exact section at heights[k]; slice(z) → Layer;
// score(layer, exact, tolerance) → LayerScore.
template <typename Exact, typename SliceFn, typename ScoreFn>
void sweep_heights(const SweepCell& cell, const std::vector<Height>& heights, const std::vector<Exact>& exact,
                   SliceFn&& slice, ScoreFn&& score, RunResult& result) {
    double slice_ms = 0, score_ms = 0;
    for (std::size_t k = 0; k < heights.size(); ++k) {
        const Height& h = heights[k];
        const double t0 = thread_cpu_ms();
        Layer layer = slice(h.z);
        const double t1 = thread_cpu_ms();
        result.rows.push_back(row_of(cell, h, score(layer, exact[k], cell.tolerance), t1 - t0));
        slice_ms += t1 - t0;
        score_ms += thread_cpu_ms() - t1;
        const Row& row = result.rows.back();
        if (cell.verbose && cell.method == Method::point_based && !row.topology_errors.empty())
            std::fprintf(stderr, "  %s point-based tau=%g z=%g: %s\n", cell.model.c_str(), cell.tolerance, h.z,
                         row.topology_errors.front().c_str());
        if (h.kind == HeightKind::touch && pictured(cell))
            result.kept.push_back({cell.model, h.z, cell.method, cell.tolerance, std::move(layer)});
    }
    result.costs.push_back({cell.model, "slice", cell.method, cell.tolerance, slice_ms});
    result.costs.push_back({cell.model, "score", cell.method, cell.tolerance, score_ms});
}

}  // namespace lamina::compare
