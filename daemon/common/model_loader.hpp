// Loading a model file at the edge of the program: reads the bytes
// (file_io.hpp) and hands them to the reader for the file's extension.
// .json is the native `lamina-nurbs` format; STEP/IGES (.step, .stp, .iges,
// .igs) go through the OpenCASCADE importer when it is built (otherwise a
// clear "STEP support not built"); .stl meshes become flat faces.
// Errors are InputError naming the path (and, from the reader, body, face and
// field). Called on whichever thread loads the job (the CLI's main thread,
// the daemon's slicing worker).
#pragma once

#include <string>
#include <vector>

#include "core/model/model.hpp"

namespace lamina {

struct ModelLoadOptions {
    double tolerance_mm = 0.02;  // τ: trim loops of imported faces are discretised within τ/10; STL corners closer than τ/4 are welded
};

// Warnings from the importers (an open shell, repaired mesh facets, a face
// trimmed on the wrong side) are appended to `warnings` when it is given.
// A closed JSON body that is inside out is turned outward and named in a
// warning (body_orientation.hpp); STL meshes are turned by their own winding
// repair, STEP/IGES shells by OpenCASCADE's reader.
Model load_model_file(const std::string& path, std::vector<std::string>* warnings = nullptr,
                      const ModelLoadOptions& options = {});

// Whether load_model_file can read files with this path's extension here.
bool is_model_file(const std::string& path);

}  // namespace lamina
