// Printer and material profiles (JSON, config/printers/*.json and
// config/materials/*.json, schema in config/schema/) and the merge of the
// settings layers: built-in defaults ← printer ← material ← job overrides.
// Every key is checked against the key table (core/gcode/setting_keys.hpp):
// an unknown key, a wrong type or a value out of range is an InputError that
// names the source and the key.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/gcode/print_settings.hpp"

namespace lamina {

// The keys one profile file sets, on top of the defaults.
struct ProfileValues {
    PrintSettings values;              // defaults, with the given keys replaced
    std::vector<std::string> given;    // the keys the file set
};

struct PrinterProfile {
    std::string name;
    std::string source;  // file name or "built-in", for messages
    ProfileValues settings;
};

struct MaterialProfile {
    std::string name;
    std::string source;
    ProfileValues settings;
};

PrinterProfile parse_printer_profile(std::string_view json, const std::string& source);
MaterialProfile parse_material_profile(std::string_view json, const std::string& source);

PrintSettings merge_settings(const PrinterProfile& printer, const MaterialProfile& material,
                             const std::map<std::string, std::string>& overrides);

// "key=value" strings (from --set) into an override map; a string without '='
// or with an empty key, or a key given twice, is an InputError.
std::map<std::string, std::string> parse_overrides(const std::vector<std::string>& assignments);

// Cross-field checks of a merged result (line width against the nozzle, layer
// height against the line width, park position on the bed, …).
void check_settings(const PrintSettings& settings);

}  // namespace lamina
