// The shipped profiles (config/printers, config/materials in the source tree)
// read for tests, merged with optional overrides.
#pragma once

#include <map>
#include <string>

#include "core/gcode/print_settings.hpp"

namespace lamina::testing {

std::string read_config_file(const std::string& relative_path);  // e.g. "printers/ender3.json"

PrintSettings shipped_settings(const std::string& printer, const std::string& material,
                               const std::map<std::string, std::string>& overrides = {});

}  // namespace lamina::testing
