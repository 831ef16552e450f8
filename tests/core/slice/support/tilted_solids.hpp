// Test solids in tilted placements — rotated about a horizontal axis, so that
// the parametric poles, seams and caps of their faces no longer line up with
// the slicing planes — with their exact sections: a cylinder tilted 30°
// (ellipse sections cut by its caps' chords, point touches at its lowest and
// highest rim points), a torus standing upright (point touches at top and
// bottom, a figure-eight pinch at the heights of its hole's top and bottom), a
// torus tilted 60° (the same at general heights), a cone lying on its side (a
// line touch along a ruling, parabolic sections), a sphere tilted so its poles
// are off the vertical and placed off the layer grid, a box lying on an edge
// and a box standing on a vertex. Each solid's model is built with the exact
// builders of core/nurbs and placed with core/nurbs/transform; its section
// comes from revolved_section or polytope_section, never from a slicer.
#pragma once

#include <string>
#include <vector>

#include "core/model/model.hpp"
#include "tests/core/slice/support/exact_sections.hpp"

namespace lamina::testing {

enum class TiltedKind {
    cylinder_tilted,  // r 10, length 30, axis tilted 30° from vertical about y; lowest rim point on z = 0
    torus_upright,    // R 20, r 5, axis along x; from z = 0 to z = 50
    torus_tilted,     // R 20, r 5, axis tilted 60° from vertical about y; lowest point on z = 0
    cone_on_side,     // base r 10, height 30, lying on a ruling along z = 0
    sphere_tilted,    // r 12.5, poles tilted 0.6 rad, lowest point at z = 0.0731 (off the 0.2 grid)
    box_on_edge,      // 30 × 20 × 16, turned 45° about y: an edge along y on z = 0
    box_on_vertex,    // 30 × 20 × 16, turned 0.5 rad about x then 0.7 rad about y: a corner on z = 0
};

std::vector<TiltedKind> all_tilted_solids();
std::string tilted_name(TiltedKind kind);

Model tilted_model(TiltedKind kind);
// The exact section at world height z.
ExactSection tilted_section(TiltedKind kind, double z);

struct SpecialHeight {
    double z = 0;
    std::string what;  // "lowest rim point: point touch", "hole top: pinch", ...
    bool nearby = true;  // worth slicing 1e-3 below and above too (touches, pinches, chords)
};
// Heights where the section changes its nature: touches, pinches, a cap's
// chord vanishing, an edge or a pole crossing the plane.
std::vector<SpecialHeight> tilted_special_heights(TiltedKind kind);
// Heights of ordinary layers, none on the 0.2 mm grid's special values.
std::vector<double> tilted_ordinary_heights(TiltedKind kind);

}  // namespace lamina::testing
