// The slicer's output contract (ALGORITHM.md, "What a layer is"): for one
// slicing height, the material regions (polygons with holes, union over all
// bodies), the zero-area touch features, and the fitted contour curves.
// Produced by the slicer, consumed by toolpaths, the layer file writer and
// the SVG pictures.
#pragma once

#include <string>
#include <vector>

#include "core/geometry/vec.hpp"

namespace lamina {

// A closed polygon, the last point not repeating the first.
using Ring = std::vector<Vec2>;

struct Region {
    Ring outer;               // counter-clockwise
    std::vector<Ring> holes;  // each clockwise
    bool planar = false;      // a face lies in the plane inside this region
};

enum class TouchType { point, line, curve };
enum class MaterialSide { above, below };

struct Touch {
    TouchType type = TouchType::point;
    MaterialSide side = MaterialSide::below;  // where the material is
    std::vector<Vec2> points;                 // point: one; line: two ends; curve: a polyline
};

// A fitted contour: a planar cubic B-spline, periodic when closed.
struct ContourCurve {
    int degree = 3;
    std::vector<double> knots;
    std::vector<Vec2> control_points;
    bool closed = true;
};

struct Layer {
    double z = 0;
    std::vector<Region> regions;
    std::vector<Touch> touches;
    std::vector<ContourCurve> curves;
    std::vector<std::string> warnings;  // e.g. "body 'x' is not closed at z=3.2: open contour"
};

}  // namespace lamina
