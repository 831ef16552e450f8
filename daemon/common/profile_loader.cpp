// Profile lookup and loading (see profile_loader.hpp). Main thread or the
// daemon's configuration loading; no shared state.
#include "daemon/common/profile_loader.hpp"

#include <cstdlib>
#include <filesystem>
#include <set>

#include "core/error.hpp"
#include "core/gcode/profile.hpp"
#include "daemon/common/file_io.hpp"

namespace lamina {

namespace {

namespace fs = std::filesystem;

bool is_path(const std::string& name_or_path) {
    return name_or_path.find('/') != std::string::npos ||
           (name_or_path.size() > 5 && name_or_path.substr(name_or_path.size() - 5) == ".json");
}

std::string installed_dir() {
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return "";
    return (exe.parent_path().parent_path() / "share" / "lamina").lexically_normal().string();
}

std::string source_tree_dir() {
    // This file is compiled from <source>/daemon/common/profile_loader.cpp.
    return (fs::path(__FILE__).parent_path().parent_path().parent_path() / "config").lexically_normal().string();
}

std::string known_names(const std::string& kind) {
    std::set<std::string> names;
    for (const std::string& dir : profile_search_dirs()) {
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(fs::path(dir) / kind, ec)) {
            if (entry.path().extension() == ".json") names.insert(entry.path().stem().string());
        }
    }
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    return list.empty() ? "none" : list;
}

}  // namespace

std::vector<std::string> profile_search_dirs() {
    std::vector<std::string> dirs;
    if (const char* env = std::getenv("LAMINA_CONFIG_DIR"); env != nullptr && *env != '\0') dirs.push_back(env);
    if (std::string dir = installed_dir(); !dir.empty()) dirs.push_back(dir);
    dirs.push_back(source_tree_dir());
    return dirs;
}

std::string find_profile_file(const std::string& kind, const std::string& name_or_path) {
    if (is_path(name_or_path)) return name_or_path;
    const std::string singular = kind == "printers" ? "printer" : "material";
    if (name_or_path.empty()) throw InputError(singular + " profile name is empty");
    std::string searched;
    for (const std::string& dir : profile_search_dirs()) {
        const fs::path candidate = fs::path(dir) / kind / (name_or_path + ".json");
        std::error_code ec;
        if (fs::is_regular_file(candidate, ec)) return candidate.string();
        searched += (searched.empty() ? "" : ", ") + (fs::path(dir) / kind).string();
    }
    throw InputError(singular + " profile '" + name_or_path + "' not found (searched " + searched +
                     "); known " + kind + ": " + known_names(kind));
}

PrintSettings load_print_settings(const std::string& printer_name_or_path,
                                  const std::string& material_name_or_path,
                                  const std::map<std::string, std::string>& overrides) {
    const std::string printer_file =
        find_profile_file("printers", printer_name_or_path.empty() ? kDefaultPrinterProfile : printer_name_or_path);
    const std::string material_file = find_profile_file(
        "materials", material_name_or_path.empty() ? kDefaultMaterialProfile : material_name_or_path);
    const PrinterProfile printer = parse_printer_profile(read_file(printer_file), printer_file);
    const MaterialProfile material = parse_material_profile(read_file(material_file), material_file);
    return merge_settings(printer, material, overrides);
}

}  // namespace lamina
