// Loading a model file at the edge of the program: reads the bytes
// (file_io.hpp) and hands them to the reader for the file's extension.
// .json is the native `lamina-nurbs` format; STEP/IGES (.step, .stp, .iges,
// .igs) and STL are refused with a clear message until their importers land.
// Errors are InputError naming the path (and, from the reader, body, face and
// field). Called on whichever thread loads the job (the CLI's main thread,
// the daemon's slicing worker).
#pragma once

#include <string>

#include "core/model/model.hpp"

namespace lamina {

Model load_model_file(const std::string& path);

}  // namespace lamina
