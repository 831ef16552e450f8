// What a STEP file itself says about each face's orientation: an
// ADVANCED_FACE's same_sense flag tells whether the face's outward normal is
// its surface's normal. OpenCASCADE's healing may reverse a face and trim it
// to the other side of its loops (measured: a fused two-sphere solid came back
// as 12,043 mm³ instead of 26,180 mm³); comparing its result with the file's
// senses is how Lamina notices.
#pragma once

#include <optional>

#include <TopoDS_Face.hxx>
#include <XSControl_Reader.hxx>

namespace lamina::cad {

// The file's same_sense for the entity this face was made from, if the face
// came from a STEP face entity that the reader still knows.
std::optional<bool> step_same_sense(const XSControl_Reader& reader, const TopoDS_Face& face);

}  // namespace lamina::cad
