// Composition of walls, skins, infill and adhesion for one layer (see
// layer_planner.hpp).
#include "core/toolpath/layer_planner.hpp"

#include <algorithm>
#include <limits>

#include "core/toolpath/infill.hpp"
#include "core/toolpath/path_order.hpp"
#include "core/toolpath/perimeters.hpp"
#include "core/toolpath/simplify.hpp"
#include "core/toolpath/skirt.hpp"

namespace lamina::toolpath {

namespace {

double squared_distance_to_ring(const Ring& ring, Vec2 p) {
    double best = std::numeric_limits<double>::infinity();
    for (Vec2 q : ring) best = std::min(best, dot(q - p, q - p));
    return best;
}

// Islands in nearest-neighbour order from `position` (by their outlines).
Regions order_islands(Regions islands, Vec2 position) {
    Regions ordered;
    while (!islands.empty()) {
        auto nearest = std::min_element(islands.begin(), islands.end(),
                                        [&](const Region& a, const Region& b) {
                                            return squared_distance_to_ring(a.outer, position) <
                                                   squared_distance_to_ring(b.outer, position);
                                        });
        position = nearest->outer.empty() ? position : nearest->outer.front();
        ordered.push_back(std::move(*nearest));
        islands.erase(nearest);
    }
    return ordered;
}

std::vector<ExtrusionPath> infill_paths(const Regions& inner_area, const Regions& solid,
                                        int index, const ToolpathSettings& s) {
    const double w = s.line_width_mm;
    const double turn = (index % 2 == 0) ? 0.0 : 90.0;
    std::vector<ExtrusionPath> paths = fill_lines(solid, w, s.infill_angle_deg + turn, PathRole::skin);
    if (s.infill_density <= 0) return paths;
    Regions sparse = solid.empty() ? inner_area : subtract_regions(inner_area, solid);
    if (sparse.empty()) return paths;
    const double density = std::min(1.0, s.infill_density);
    std::vector<ExtrusionPath> sparse_lines;
    if (s.infill_pattern == InfillPattern::grid) {
        const double spacing = 2 * w / density;
        sparse_lines = fill_lines(sparse, spacing, s.infill_angle_deg, PathRole::infill);
        std::vector<ExtrusionPath> cross =
            fill_lines(sparse, spacing, s.infill_angle_deg + 90, PathRole::infill);
        sparse_lines.insert(sparse_lines.end(), cross.begin(), cross.end());
    } else {
        sparse_lines = fill_lines(sparse, w / density, s.infill_angle_deg + turn, PathRole::infill);
    }
    paths.insert(paths.end(), sparse_lines.begin(), sparse_lines.end());
    return paths;
}

std::vector<ExtrusionPath> simplified(std::vector<ExtrusionPath> loops, double tolerance) {
    for (ExtrusionPath& loop : loops) {
        if (loop.closed) loop.points = simplify_loop(loop.points, tolerance);
    }
    return loops;
}

void append(std::vector<ExtrusionPath>& out, std::vector<ExtrusionPath> more) {
    out.insert(out.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
}

// Walls printed from the innermost loops outwards, so the outer surface is laid
// against walls that are already there.
std::vector<ExtrusionPath> ordered_walls(std::vector<ExtrusionPath> walls, Vec2& position) {
    std::vector<ExtrusionPath> result;
    std::vector<ExtrusionPath> inner, outer;
    for (ExtrusionPath& wall : walls) {
        (wall.role == PathRole::outer_wall ? outer : inner).push_back(std::move(wall));
    }
    append(result, order_nearest(std::move(inner), position));
    append(result, order_nearest(std::move(outer), position));
    return result;
}

}  // namespace

LayerToolpath plan_layer(int index, const Regions& regions, const SkinWindow& window,
                         const ToolpathSettings& settings, Vec2& position) {
    LayerToolpath layer;
    layer.index = index;
    Regions islands = unite_regions(regions);
    const double tolerance = settings.path_tolerance_mm;
    if (index == 0) {
        append(layer.paths,
               order_nearest(simplified(adhesion_loops(islands, settings), tolerance), position));
    }
    for (Region& island : order_islands(std::move(islands), position)) {
        WallSet walls = generate_walls({island}, settings.wall_count, settings.line_width_mm);
        append(layer.paths, ordered_walls(simplified(std::move(walls.walls), tolerance), position));
        Regions solid = solid_skin_area(walls.inner_area, window, settings.bottom_layers,
                                        settings.top_layers);
        append(layer.paths,
               order_nearest(infill_paths(walls.inner_area, solid, index, settings), position));
    }
    return layer;
}

}  // namespace lamina::toolpath
