// Turns one OpenCASCADE face into a Lamina Face: the underlying surface as a
// clamped, non-periodic NURBS surface restricted to the face's (u, v) box,
// and the face's wires as closed trim loops in that surface's own parameters
// (outer loop counter-clockwise, holes clockwise).
#pragma once

#include <string>

#include <TopoDS_Face.hxx>

#include "core/model/model.hpp"

namespace lamina::cad {

// How much of the underlying surface the converted face keeps.
enum class SurfaceExtent {
    face_box,       // the (u, v) box of the face's loops: the least surface to sample
    whole_surface,  // a full period of every closed direction (so the face can be
                    // trimmed to the other side of its loops), the face box elsewhere
};

// Throws InputError naming `where` when the surface cannot be converted.
Face convert_face(const TopoDS_Face& face, double trim_chord_error_mm, const std::string& where,
                  SurfaceExtent extent = SurfaceExtent::face_box);

}  // namespace lamina::cad
