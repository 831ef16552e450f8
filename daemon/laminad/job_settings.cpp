// See job_settings.hpp.
#include "daemon/laminad/job_settings.hpp"

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "core/error.hpp"
#include "core/gcode/profile.hpp"
#include "daemon/common/file_io.hpp"

namespace lamina {

namespace fs = std::filesystem;

std::string find_profile(const std::string& kind, const std::string& name_or_path) {
    if (name_or_path.find('/') != std::string::npos ||
        (name_or_path.size() > 5 && name_or_path.ends_with(".json"))) {
        if (!fs::exists(name_or_path)) throw InputError(kind + " profile '" + name_or_path + "': no such file");
        return name_or_path;
    }
    std::vector<std::string> folders;
    if (const char* dir = std::getenv("LAMINA_CONFIG_DIR")) folders.emplace_back(dir);
    folders.emplace_back(LAMINA_INSTALLED_PROFILES);
    folders.emplace_back(LAMINA_SOURCE_PROFILES);
    for (const auto& folder : folders) {
        fs::path candidate = fs::path(folder) / kind / (name_or_path + ".json");
        std::error_code ec;
        if (fs::is_regular_file(candidate, ec)) return candidate.string();
    }
    std::string where;
    for (const auto& folder : folders) where += (where.empty() ? "" : ", ") + (fs::path(folder) / kind).string();
    throw InputError(kind + " profile '" + name_or_path + "' not found (looked in " + where + ")");
}

PrintSettings load_job_settings(const std::string& printer, const std::string& material,
                                const std::map<std::string, std::string>& overrides) {
    std::string printer_path = find_profile("printers", printer);
    std::string material_path = find_profile("materials", material);
    PrinterProfile p = parse_printer_profile(read_file(printer_path), printer_path);
    MaterialProfile m = parse_material_profile(read_file(material_path), material_path);
    PrintSettings settings = merge_settings(p, m, overrides);
    check_settings(settings);
    return settings;
}

double take_tolerance(std::map<std::string, std::string>& overrides, double fallback) {
    double tolerance = fallback;
    for (const char* key : {"tolerance", "tolerance_mm"}) {
        auto it = overrides.find(key);
        if (it == overrides.end()) continue;
        char* end = nullptr;
        tolerance = std::strtod(it->second.c_str(), &end);
        if (end == it->second.c_str() || *end != '\0' || !(tolerance >= 0.001 && tolerance <= 1))
            throw InputError(std::string("settings.") + key + ": '" + it->second + "' is not a tolerance in [0.001, 1] mm");
        overrides.erase(it);
    }
    return tolerance;
}

}  // namespace lamina
