// The shared STEP models as OpenCASCADE sees them, for the comparison: the
// exact answer at a height is OpenCASCADE's plane section of the shape
// (BRepAlgoAPI_Section, through tests/daemon/cad_import/support/
// occt_reference, as the import tests take it), discretised far
// below the tolerance, filled per solid (even-odd) and united over solids;
// at the height of a horizontal planar face it is the closure of the section
// (the union of the sections just below and just above) with the regions
// that contain such a face flagged planar. The tessellation baseline of a
// STEP model is OpenCASCADE's own mesher (BRepMesh_IncrementalMesh) at chord
// deflection t. Not thread-safe: one OcctShape, one thread; the OpenCASCADE
// readers are best used from one thread at a time.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "bench/compare/lib/polygon_score.hpp"
#include "core/geometry/box.hpp"
#include "core/geometry/triangle.hpp"

namespace lamina::compare {

class OcctShape {
public:
    // Reads a .step/.stp (or .iges/.igs) file; throws std::runtime_error naming it.
    explicit OcctShape(const std::string& path);
    ~OcctShape();
    OcctShape(const OcctShape&) = delete;
    OcctShape& operator=(const OcctShape&) = delete;

    Box3 bounds() const;
    int solid_count() const;
    // Heights of the faces that are planes with a vertical normal, ascending, distinct.
    std::vector<double> horizontal_face_heights() const;
    // The exact section at z (see above), loops discretised within `chord`.
    PolygonSection section(double z, double chord) const;
    // OpenCASCADE's mesh of every face at chord deflection t, outward winding.
    std::vector<Triangle> mesh(double chord) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace lamina::compare
