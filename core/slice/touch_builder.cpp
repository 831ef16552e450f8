// Touch features from touch components.
#include "core/slice/touch_builder.hpp"

#include <algorithm>
#include <cmath>

#include "core/slice/boundary.hpp"
#include "core/slice/ordering.hpp"
#include "core/slice/patch_sampler.hpp"
#include "core/slice/touch_classification.hpp"

namespace lamina {
namespace {

// The sample nearest the plane in the 3 × 3 block around `index` within the component.
int nearest_sample(const CellGrid& grid, int index, int component) {
    const Cell& cell = grid.cells()[static_cast<std::size_t>(index)];
    int best = cell.best_sample;
    double best_height = best >= 0 ? std::abs(cell.best_height) : 1e300;
    for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) {
            const Cell* next = grid.find(cell.ix + dx, cell.iy + dy);
            if (!next || next->component != component || next->best_sample < 0) continue;
            if (std::abs(next->best_height) < best_height) {
                best_height = std::abs(next->best_height);
                best = next->best_sample;
            }
        }
    return best;
}

}  // namespace

std::optional<Touch> build_touch(CellGrid& grid, const CellComponent& component,
                                 const std::vector<Sample>& samples, double tolerance) {
    int id = grid.cells()[static_cast<std::size_t>(component.cells.front())].component;
    // Side from the normals of the samples nearest the plane.
    double normal_z = 0;
    int overall_best = -1;
    double overall_height = 1e300;
    for (int index : component.cells) {
        const Cell& cell = grid.cells()[static_cast<std::size_t>(index)];
        if (cell.best_sample < 0) continue;
        normal_z += sample_normal(samples[static_cast<std::size_t>(cell.best_sample)]).z;
        if (std::abs(cell.best_height) < overall_height) {
            overall_height = std::abs(cell.best_height);
            overall_best = cell.best_sample;
        }
    }
    if (overall_best < 0) return std::nullopt;
    Touch touch;
    touch.side = normal_z > 0 ? MaterialSide::below : MaterialSide::above;

    std::vector<int> boundary = mark_touch_boundary(grid, component);
    OrderedCells ordered = order_cells(grid, boundary);
    std::vector<Vec2> points;
    for (int index : ordered.cells) {
        int s = nearest_sample(grid, index, id);
        if (s < 0) continue;
        Vec2 p = samples[static_cast<std::size_t>(s)].position.xy();
        if (points.empty() || distance(points.back(), p) > 1e-12) points.push_back(p);
    }
    if (ordered.closed && points.size() > 1 && distance(points.front(), points.back()) <= 1e-12)
        points.pop_back();
    double extent = 0;
    for (const Vec2& p : points) extent = std::max(extent, distance(p, points.front()));
    if (boundary.size() <= 2 && !points.empty()) {
        touch.type = TouchType::point;
        std::vector<Vec2> ends{points.front()};
        if (points.size() >= 2) ends.push_back(points.back());
        touch.points = {point_touch_position(ends)};
    } else if (points.size() < 2 || extent <= 2 * tolerance) {
        touch.type = TouchType::point;
        touch.points = {samples[static_cast<std::size_t>(overall_best)].position.xy()};
    } else if (!ordered.closed && is_straight(points, tolerance)) {
        touch.type = TouchType::line;
        touch.points = {points.front(), points.back()};
    } else {
        touch.type = TouchType::curve;
        touch.points = std::move(points);
    }
    return touch;
}

}  // namespace lamina
