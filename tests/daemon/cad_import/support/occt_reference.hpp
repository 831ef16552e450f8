// OpenCASCADE's own view of a CAD file, the oracle that Lamina's import is
// checked against (tests/daemon/cad_import) and scored against (bench/compare,
// which compiles this file in): the shape as OpenCASCADE's readers give it,
// its exact plane section walked into closed polylines, and a planar face's
// loops. Points are discretised within a chord deflection far below τ.
#pragma once

#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>

#include <string>
#include <vector>

#include "core/geometry/vec.hpp"

namespace lamina::occt_reference {

using Loop = std::vector<Vec2>;

// The shape of a .step/.stp or .iges/.igs file (any letter case) as
// OpenCASCADE reads it; throws std::runtime_error naming the file when it
// cannot be read or holds nothing.
TopoDS_Shape read_shape(const std::string& path);

// The points of one edge within `chord`, in the direction the edge runs in
// its wire (reversed edges reversed).
std::vector<Vec2> edge_points(const TopoDS_Edge& edge, double chord);

// OpenCASCADE's section of one solid by the plane at height z
// (BRepAlgoAPI_Section, non-destructive, its walked intersection lines
// rather than their B-spline approximation), as closed polylines.
std::vector<Loop> section_loops(const TopoDS_Shape& solid, double z, double chord);

// The loops of a planar face, one per wire, through its edges' 3D curves.
std::vector<Loop> face_loops(const TopoDS_Face& face, double chord);

}  // namespace lamina::occt_reference
