// The rows of a sweep (see layer_sweep.hpp).
#include "bench/compare/lib/layer_sweep.hpp"

namespace lamina::compare {

Row row_of(const SweepCell& cell, const Height& h, LayerScore score, double layer_ms) {
    Row row;
    row.model = cell.model;
    row.method = cell.method;
    row.tolerance = cell.tolerance;
    row.z = h.z;
    row.kind = h.kind;
    row.topology_errors = std::move(score.topology_errors);
    row.hausdorff = score.hausdorff;
    row.area_error = score.area_error;
    row.exact_area = score.exact_area;
    row.layer_ms = layer_ms;
    return row;
}

bool pictured(const SweepCell& cell) {
    return (cell.method == Method::tessellation && cell.tolerance == kPictureChord) ||
           (cell.method == Method::point_based && cell.tolerance == kPicturePoint);
}

}  // namespace lamina::compare
