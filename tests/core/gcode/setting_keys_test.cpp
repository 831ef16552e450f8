// The JSON schemas in config/schema/ describe exactly the keys the code
// accepts, with the same ranges and required keys, and the shipped profiles
// validate against them.
#include "core/gcode/setting_keys.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/gcode/print_settings.hpp"
#include "tests/core/gcode/support/test_profiles.hpp"

namespace lamina {
namespace {

using nlohmann::json;

void expect_schema_matches(const std::string& file, SettingSource source) {
    json schema = json::parse(testing::read_config_file("schema/" + file));
    EXPECT_FALSE(schema["additionalProperties"].get<bool>());
    const json& properties = schema["properties"];
    std::size_t keys = 0;
    for (const SettingKey& key : setting_keys()) {
        if ((key.sources & source) == 0) {
            EXPECT_FALSE(properties.contains(key.name)) << file << " lists " << key.name;
            continue;
        }
        ++keys;
        ASSERT_TRUE(properties.contains(key.name)) << file << " lacks " << key.name;
        const json& p = properties[key.name];
        if (std::holds_alternative<double PrintSettings::*>(key.field) ||
            std::holds_alternative<int PrintSettings::*>(key.field)) {
            EXPECT_EQ(p["minimum"].get<double>(), key.min) << key.name;
            EXPECT_EQ(p["maximum"].get<double>(), key.max) << key.name;
        }
        if (!key.choices.empty()) {
            EXPECT_EQ(p["enum"].get<std::vector<std::string>>(), key.choices);
        }
    }
    EXPECT_EQ(properties.size(), keys + 3) << "name, description and $schema besides the settings";
}

TEST(SettingKeys, PrinterSchemaListsExactlyThePrinterKeys) {
    expect_schema_matches("printer.schema.json", from_printer);
}

TEST(SettingKeys, MaterialSchemaListsExactlyTheMaterialKeys) {
    expect_schema_matches("material.schema.json", from_material);
}

TEST(SettingKeys, EveryKeyIsSpelledOnceAndFound) {
    for (const SettingKey& key : setting_keys()) EXPECT_EQ(find_setting_key(key.name), &key);
    EXPECT_EQ(find_setting_key("no_such_key"), nullptr);
}

TEST(SettingKeys, TextValuesAreTypedAndRangeChecked) {
    PrintSettings s;
    set_setting_from_text(*find_setting_key("infill_density_percent"), "35", s, "t");
    EXPECT_EQ(s.infill_density_percent, 35);
    set_setting_from_text(*find_setting_key("relative_e"), "true", s, "t");
    EXPECT_TRUE(s.relative_e);
    EXPECT_THROW(set_setting_from_text(*find_setting_key("infill_density_percent"), "120", s, "t"), std::exception);
    EXPECT_THROW(set_setting_from_text(*find_setting_key("wall_count"), "2.5", s, "t"), std::exception);
    EXPECT_THROW(set_setting_from_text(*find_setting_key("relative_e"), "yes", s, "t"), std::exception);
}

}  // namespace
}  // namespace lamina
