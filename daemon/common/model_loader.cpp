// Model loading by file extension (see model_loader.hpp).
#include "daemon/common/model_loader.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/error.hpp"
#include "core/model/model_json.hpp"
#include "daemon/common/file_io.hpp"

namespace lamina {
namespace {

std::string lower_case_extension(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension;
}

}  // namespace

Model load_model_file(const std::string& path) {
    const std::string extension = lower_case_extension(path);
    if (extension == ".json") return parse_model_json(read_file(path), path);
    if (extension == ".step" || extension == ".stp" || extension == ".iges" || extension == ".igs")
        throw InputError(path + ": STEP support not built (STEP and IGES need the OpenCASCADE importer)");
    if (extension == ".stl")
        throw InputError(path + ": STL not supported yet (Lamina slices exact NURBS solids; "
                                "give a .json model)");
    throw InputError(path + ": unknown model file type '" + extension +
                     "' (expected .json, .step, .stp, .iges, .igs or .stl)");
}

}  // namespace lamina
