// Finding and reading printer and material profiles at the edge of the
// program, for `lamina slice -o` and the daemon. A name ("ender3") is looked
// up as <dir>/printers/<name>.json (materials/<name>.json) in, in order:
// $LAMINA_CONFIG_DIR, the installed share/lamina beside the executable
// (<prefix>/share/lamina), and the source tree's config/; anything with a '/'
// or ending in ".json" is a file path. An empty name means the default
// (printer generic-i3, material pla). Errors are InputError naming the
// profile and the places searched.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/gcode/print_settings.hpp"

namespace lamina {

inline constexpr const char* kDefaultPrinterProfile = "generic-i3";
inline constexpr const char* kDefaultMaterialProfile = "pla";

PrintSettings load_print_settings(const std::string& printer_name_or_path,
                                  const std::string& material_name_or_path,
                                  const std::map<std::string, std::string>& overrides);

// The configuration directories searched for profile names, in order.
std::vector<std::string> profile_search_dirs();

// The file a profile name or path stands for; `kind` is "printers" or "materials".
std::string find_profile_file(const std::string& kind, const std::string& name_or_path);

}  // namespace lamina
