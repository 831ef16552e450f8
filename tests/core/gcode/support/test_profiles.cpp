// Reading shipped profiles for tests (see test_profiles.hpp).
#include "tests/core/gcode/support/test_profiles.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/gcode/profile.hpp"

namespace lamina::testing {

std::string read_config_file(const std::string& relative_path) {
    const std::string path = std::string(LAMINA_SOURCE_DIR) + "/config/" + relative_path;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

PrintSettings shipped_settings(const std::string& printer, const std::string& material,
                               const std::map<std::string, std::string>& overrides) {
    const std::string printer_file = "printers/" + printer + ".json";
    const std::string material_file = "materials/" + material + ".json";
    return merge_settings(parse_printer_profile(read_config_file(printer_file), printer_file),
                          parse_material_profile(read_config_file(material_file), material_file),
                          overrides);
}

}  // namespace lamina::testing
