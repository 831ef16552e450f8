// Test support: properties of whole solids that do not depend on how a builder
// parametrised them — the oriented outward normal of a face, the volume a
// body's faces enclose (divergence theorem, Gauss-Legendre per knot span),
// and random parameters over a face's domain.
#pragma once

#include "core/geometry/vec.hpp"
#include "core/model/model.hpp"
#include "tests/core/nurbs/support/random.hpp"

namespace lamina::test {

// unit_normal of the face's surface, flipped when the face is reversed.
Vec3 outward_normal(const Face& face, double u, double v);

// (1/3) ∮ p · n dA over every face with its orientation: the enclosed volume
// for a closed, outward-oriented body (negative if it faces inwards).
double enclosed_volume(const Body& body);
double enclosed_volume(const NurbsSurface& closed_surface);

// Uniform random parameters in the face's domain.
struct UV {
    double u, v;
};
UV random_parameters(SeededRandom& random, const NurbsSurface& surface);

}  // namespace lamina::test
