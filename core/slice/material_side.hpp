// Which side of a contour the material lies on, at one of its crossings:
// the horizontal part of the face's outward normal there (the material is
// on the side it points away from). Where the face is (nearly) horizontal at
// the crossing — a fillet tangent to the plane along the edge where it meets
// a face lying in the plane, like a rounded top edge sliced exactly at the
// top — that part is rounding noise, and is taken instead from the normal a
// step of τ away on the surface, on the side where it goes down from the
// plane (crossings are where it passes from at or above the plane to below
// it): the side the section a hair below the plane sees.
#pragma once

#include "core/geometry/vec.hpp"
#include "core/slice/layer_samples.hpp"

namespace lamina {

// The horizontal outward direction at `crossing` (not normalised; zero only
// where the surface is horizontal all round it within τ).
Vec2 outward_horizontal(const Crossing& crossing, double tolerance);

}  // namespace lamina
