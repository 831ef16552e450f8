// Reading another slicer's layers back from its G-code, so PrusaSlicer and
// CuraEngine can be scored like the two methods of the comparison: the
// extrusion moves of the outer wall (PrusaSlicer ";TYPE:External perimeter",
// CuraEngine ";TYPE:WALL-OUTER") are collected per print height as
// polylines, and the layer's contour is rebuilt from them by filling the
// loops (even-odd) and offsetting the result outwards by half the wall's
// line width, where the wall's centre line lies inside the slice contour.
// The rebuilt contour carries the other slicer's path generation too
// (simplification, seam gaps): its Hausdorff error is an upper bound on
// that slicer's slicing error, its region and hole counts are exact. Pure
// computation on the G-code text.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/slice/layer.hpp"

namespace lamina::compare {

struct WallLayer {
    double print_z = 0;                      // the nozzle height of the layer
    std::vector<std::vector<Vec2>> loops;    // outer-wall polylines, each taken as closed
};

// The outer-wall polylines of each layer, in printing order of the layers.
// `wall_types` are the texts after ";TYPE:" that mark the outer wall
// (PrusaSlicer calls an outer wall over thin air "Overhang perimeter").
// Understands G0/G1 with X Y Z E, G90/G91 (absolute/relative XYZ), M82/M83
// (absolute/relative E) and G92 E; a move extrudes when E grows.
std::vector<WallLayer> read_outer_walls(std::string_view gcode, const std::vector<std::string>& wall_types);

// The contour rebuilt from one layer's outer walls (see above), moved by
// `shift` (G-code frame → model frame) and placed at height `z`.
Layer contour_from_walls(const WallLayer& walls, double half_line_width, Vec2 shift, double z);

}  // namespace lamina::compare
