// Walls by Clipper offsetting (see perimeters.hpp).
//
// Wall k may use the band between depth k·w and (k+1)·w of the region. Its
// centre line is the boundary of "shrink the remaining area by w, grow it back
// by w/2": every point of that loop has a full line width of material around
// it, and two stretches of the same loop are never closer than w, so the line
// never overlaps itself or the previous wall. Where a wall does not fit (a
// band narrower than two line widths), the band is left to the infill, which
// fills it with short lines as long as it is at least a quarter line wide
// (a gap fill: such a line overlaps the walls beside it a little).
#include "core/toolpath/perimeters.hpp"

namespace lamina::toolpath {

namespace {

void add_loops(const Regions& centre, PathRole role, std::vector<ExtrusionPath>& out) {
    for (const Region& region : centre) {
        out.push_back({role, region.outer, true});
        for (const Ring& hole : region.holes) out.push_back({role, hole, true});
    }
}

}  // namespace

WallSet generate_walls(const Regions& island, int wall_count, double line_width_mm) {
    WallSet result;
    const double w = line_width_mm;
    Regions remaining = unite_regions(island);
    Regions gaps;  // parts too narrow for the next wall, left to the infill
    for (int k = 0; k < wall_count && !remaining.empty(); ++k) {
        Regions core = offset_regions(remaining, -w);
        Regions centre = offset_regions(core, w / 2);
        if (centre.empty()) break;  // no room for this wall anywhere: the rest is infill
        add_loops(centre, k == 0 ? PathRole::outer_wall : PathRole::inner_wall, result.walls);
        Regions narrow = open_regions(subtract_regions(remaining, offset_regions(centre, w / 2)), w / 8);
        gaps.insert(gaps.end(), narrow.begin(), narrow.end());
        remaining = std::move(core);
    }
    // What is left is for the infill, where at least a quarter line fits.
    remaining = open_regions(remaining, w / 8);
    if (!gaps.empty()) {
        remaining.insert(remaining.end(), gaps.begin(), gaps.end());
        remaining = unite_regions(remaining);
    }
    result.inner_area = std::move(remaining);
    return result;
}

}  // namespace lamina::toolpath
