// Profile parsing and the merge of settings layers (see profile.hpp).
#include "core/gcode/profile.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/gcode/gcode_template.hpp"
#include "core/gcode/number_format.hpp"
#include "core/gcode/setting_keys.hpp"

namespace lamina {

namespace {

using nlohmann::json;

struct ProfileKind {
    const char* label;  // "printer" or "material"
    SettingSource source;
    std::vector<std::string> required;
};

const ProfileKind kPrinter{"printer", from_printer,
                           {"bed_x_mm", "bed_y_mm", "max_z_mm", "nozzle_diameter_mm",
                            "filament_diameter_mm", "start_gcode", "end_gcode"}};
const ProfileKind kMaterial{"material", from_material,
                            {"hotend_temp_c", "first_layer_hotend_temp_c", "bed_temp_c",
                             "first_layer_bed_temp_c"}};

std::string json_type(const json& value) { return value.type_name(); }

std::vector<std::string> string_lines(const json& value, const std::string& where) {
    if (!value.is_array()) throw InputError(where + " expects an array of strings, got " + json_type(value));
    std::vector<std::string> lines;
    for (std::size_t i = 0; i < value.size(); ++i) {
        if (!value[i].is_string()) {
            throw InputError(where + "[" + std::to_string(i) + "] expects a string, got " + json_type(value[i]));
        }
        lines.push_back(value[i].get<std::string>());
    }
    check_template(lines, where);
    return lines;
}

void set_from_json(const SettingKey& key, const json& value, PrintSettings& s, const std::string& where) {
    if (auto d = std::get_if<double PrintSettings::*>(&key.field)) {
        if (!value.is_number()) throw InputError(where + " expects a number, got " + json_type(value));
        double v = value.get<double>();
        check_setting_range(key, v, where);
        s.*(*d) = v;
    } else if (auto i = std::get_if<int PrintSettings::*>(&key.field)) {
        if (!value.is_number_integer()) throw InputError(where + " expects an integer, got " + json_type(value));
        auto v = value.get<long long>();
        check_setting_range(key, static_cast<double>(v), where);
        s.*(*i) = static_cast<int>(v);
    } else if (auto b = std::get_if<bool PrintSettings::*>(&key.field)) {
        if (!value.is_boolean()) throw InputError(where + " expects true or false, got " + json_type(value));
        s.*(*b) = value.get<bool>();
    } else if (std::holds_alternative<std::string PrintSettings::*>(key.field)) {
        if (!value.is_string()) throw InputError(where + " expects a string, got " + json_type(value));
        set_setting_from_text(key, value.get<std::string>(), s, where);
    } else {
        s.*std::get<std::vector<std::string> PrintSettings::*>(key.field) = string_lines(value, where);
    }
}

ProfileValues parse_values(std::string_view text, const std::string& source, const ProfileKind& kind,
                           std::string& name) {
    const std::string prefix = std::string(kind.label) + " profile '" + source + "'";
    json document;
    try {
        document = json::parse(text);
    } catch (const json::parse_error& e) {
        throw InputError(prefix + ": not valid JSON: " + e.what());
    }
    if (!document.is_object()) throw InputError(prefix + ": expected a JSON object, got " + json_type(document));
    if (!document.contains("name") || !document["name"].is_string() ||
        document["name"].get<std::string>().empty()) {
        throw InputError(prefix + ": key 'name' (a non-empty string) is required");
    }
    name = document["name"].get<std::string>();
    ProfileValues result;
    for (const auto& [key_name, value] : document.items()) {
        if (key_name == "name" || key_name == "description" || key_name == "$schema") continue;
        const std::string where = prefix + ": key '" + key_name + "'";
        const SettingKey* key = find_setting_key(key_name);
        if (key == nullptr) throw InputError(where + " is not a known setting");
        if ((key->sources & kind.source) == 0) {
            throw InputError(where + " cannot be set in a " + kind.label + " profile");
        }
        set_from_json(*key, value, result.values, where);
        result.given.push_back(key_name);
    }
    for (const std::string& required : kind.required) {
        if (std::find(result.given.begin(), result.given.end(), required) == result.given.end()) {
            throw InputError(prefix + ": key '" + required + "' is required");
        }
    }
    return result;
}

void apply(const ProfileValues& layer, PrintSettings& settings) {
    for (const std::string& name : layer.given) copy_setting(*find_setting_key(name), layer.values, settings);
}

void require(bool ok, const std::string& message) {
    if (!ok) throw InputError("settings: " + message);
}

}  // namespace

PrinterProfile parse_printer_profile(std::string_view json_text, const std::string& source) {
    PrinterProfile profile;
    profile.source = source;
    profile.settings = parse_values(json_text, source, kPrinter, profile.name);
    return profile;
}

MaterialProfile parse_material_profile(std::string_view json_text, const std::string& source) {
    MaterialProfile profile;
    profile.source = source;
    profile.settings = parse_values(json_text, source, kMaterial, profile.name);
    return profile;
}

std::map<std::string, std::string> parse_overrides(const std::vector<std::string>& assignments) {
    std::map<std::string, std::string> overrides;
    for (const std::string& text : assignments) {
        const std::size_t eq = text.find('=');
        if (eq == std::string::npos || eq == 0) {
            throw InputError("override '" + text + "': expected key=value");
        }
        std::string key = text.substr(0, eq);
        if (!overrides.emplace(key, text.substr(eq + 1)).second) {
            throw InputError("override '" + text + "': " + key + " is given twice");
        }
    }
    return overrides;
}

PrintSettings merge_settings(const PrinterProfile& printer, const MaterialProfile& material,
                             const std::map<std::string, std::string>& overrides) {
    PrintSettings settings;
    apply(printer.settings, settings);
    apply(material.settings, settings);
    settings.printer_name = printer.name;
    settings.material_name = material.name;
    for (const auto& [name, value] : overrides) {
        const std::string what = "override '" + name + "=" + value + "'";
        const SettingKey* key = find_setting_key(name);
        if (key == nullptr) throw InputError(what + ": " + name + " is not a known setting");
        if ((key->sources & from_job) == 0) {
            throw InputError(what + ": " + name + " can only be set in a profile");
        }
        set_setting_from_text(*key, value, settings, what);
    }
    check_settings(settings);
    return settings;
}

void check_settings(const PrintSettings& s) {
    const double nozzle = s.nozzle_diameter_mm;
    require(s.line_width_mm >= 0.6 * nozzle && s.line_width_mm <= 2.5 * nozzle,
            "line_width_mm " + format_number(s.line_width_mm, 3) +
                " must be 0.6 to 2.5 times nozzle_diameter_mm " + format_number(nozzle, 3));
    require(s.layer_height_mm <= 0.8 * s.line_width_mm,
            "layer_height_mm must not exceed 0.8 × line_width_mm");
    require(s.park_x_mm <= s.bed_x_mm && s.park_y_mm <= s.bed_y_mm,
            "park_x_mm/park_y_mm must lie on the bed");
}

}  // namespace lamina
