// STL meshes (binary and ASCII) as models for the point-based slicer: every
// triangle becomes a flat face (a bilinear patch with one collapsed edge), so
// meshes go through exactly the same slicer as NURBS solids. Facets are
// checked (NaN, infinite, degenerate), gaps narrower than the weld distance
// closed, duplicates dropped, and the winding made consistent across shared
// edges and outward by signed volume; everything repaired is counted in a
// warning. Pure: it is handed the bytes.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/geometry/triangle.hpp"
#include "core/geometry/vec.hpp"
#include "core/model/model.hpp"

namespace lamina {

struct MeshImport {
    Model model;
    std::size_t triangle_count = 0;  // after dropping degenerate and duplicate facets
    std::vector<std::string> warnings;
};

// Throws InputError naming `source` and the facet (by index) that is wrong.
std::vector<Triangle> parse_stl(std::string_view bytes, const std::string& source);

struct MeshImportOptions {
    // Corners closer than this are one vertex (τ/4 at the default τ = 0.02):
    // gaps narrower than it close, and no corner moves by more than twice it.
    double weld_distance_mm = 0.005;
};

// Triangles → one body of flat faces, with the repairs described above.
MeshImport mesh_to_model(std::vector<Triangle> triangles, const std::string& name,
                         const MeshImportOptions& options = {});

}  // namespace lamina
