// Model loading by file extension (see model_loader.hpp).
#include "daemon/common/model_loader.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/error.hpp"
#include "core/import/body_orientation.hpp"
#include "core/import/stl_reader.hpp"
#include "core/model/model_json.hpp"
#include "daemon/common/file_io.hpp"
#ifdef LAMINA_HAVE_CAD_IMPORT
#include "daemon/cad_import/cad_import.hpp"
#endif

namespace lamina {
namespace {

std::string lower_case_extension(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension;
}

}  // namespace

bool is_model_file(const std::string& path) {
    const std::string extension = lower_case_extension(path);
    return extension == ".json" || extension == ".stl" || extension == ".step" ||
           extension == ".stp" || extension == ".iges" || extension == ".igs";
}

Model load_model_file(const std::string& path, std::vector<std::string>* warnings,
                      [[maybe_unused]] const ModelLoadOptions& options) {
    auto keep = [&](std::vector<std::string> found) {
        if (warnings) warnings->insert(warnings->end(), found.begin(), found.end());
    };
    const std::string extension = lower_case_extension(path);
    if (extension == ".json") {
        Model model = parse_model_json(read_file(path), path);
        keep(turn_inverted_bodies_outward(model));
        return model;
    }
    if (extension == ".step" || extension == ".stp" || extension == ".iges" || extension == ".igs") {
#ifdef LAMINA_HAVE_CAD_IMPORT
        CadImport imported = import_cad_file(path, {options.tolerance_mm / 10});
        keep(std::move(imported.warnings));
        return std::move(imported.model);
#else
        throw InputError(path + ": STEP support not built (STEP and IGES need the OpenCASCADE importer)");
#endif
    }
    if (extension == ".stl") {
        const std::string name = std::filesystem::path(path).stem().string();
        MeshImport mesh = mesh_to_model(parse_stl(read_file(path), path), name, {options.tolerance_mm / 4});
        keep(std::move(mesh.warnings));
        return std::move(mesh.model);
    }
    throw InputError(path + ": unknown model file type '" + extension +
                     "' (expected .json, .step, .stp, .iges, .igs or .stl)");
}

}  // namespace lamina
