// The table of setting keys: for every key a profile file or a job override
// may name, the PrintSettings field it sets, its type, its allowed range or
// choices, and which sources may set it. Profiles, overrides and the schema
// test all go through this one table, so a key is spelled in one place.
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/gcode/print_settings.hpp"

namespace lamina {

enum SettingSource : unsigned {
    from_printer = 1u << 0,
    from_material = 1u << 1,
    from_job = 1u << 2,
};

using SettingField =
    std::variant<double PrintSettings::*, int PrintSettings::*, bool PrintSettings::*,
                 std::string PrintSettings::*, std::vector<std::string> PrintSettings::*>;

struct SettingKey {
    const char* name;
    SettingField field;
    double min = 0;  // numbers: inclusive range
    double max = 0;
    unsigned sources = 0;
    std::vector<std::string> choices = {};  // strings: allowed values (empty: any)
};

const std::vector<SettingKey>& setting_keys();

// nullptr when no such key.
const SettingKey* find_setting_key(std::string_view name);

// Copies the field named by `key` from `from` into `to`.
void copy_setting(const SettingKey& key, const PrintSettings& from, PrintSettings& to);

// Sets the field from its text form ("0.25", "3", "true", "grid"), checking
// type and range; throws InputError naming `what` (e.g. "override 'x=y'").
void set_setting_from_text(const SettingKey& key, std::string_view text, PrintSettings& settings,
                           const std::string& what);

// Checks a number against the key's range; throws InputError naming `what`.
void check_setting_range(const SettingKey& key, double value, const std::string& what);

}  // namespace lamina
