// Profiles: the shipped ones load; every mistake is named by source and key;
// the layers merge as defaults ← printer ← material ← job overrides.
#include "core/gcode/profile.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "tests/core/gcode/support/test_profiles.hpp"

namespace lamina {
namespace {

std::string printer_error(const std::string& json) {
    try {
        parse_printer_profile(json, "p.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

const char* kMinimalPrinter = R"({"name": "p", "bed_x_mm": 200, "bed_y_mm": 180, "max_z_mm": 150,
  "nozzle_diameter_mm": 0.4, "filament_diameter_mm": 2.85, "start_gcode": ["G28"], "end_gcode": ["M84"]})";
const char* kMinimalMaterial = R"({"name": "m", "hotend_temp_c": 200, "first_layer_hotend_temp_c": 205,
  "bed_temp_c": 55, "first_layer_bed_temp_c": 60})";

TEST(Profile, ShippedPrintersHaveTheirBuildVolumes) {
    PrintSettings i3 = testing::shipped_settings("generic-i3", "pla");
    EXPECT_EQ(i3.printer_name, "generic-i3");
    EXPECT_EQ(i3.bed_x_mm, 250);
    EXPECT_EQ(i3.bed_y_mm, 210);
    EXPECT_EQ(i3.max_z_mm, 210);
    PrintSettings ender = testing::shipped_settings("ender3", "petg");
    EXPECT_EQ(ender.bed_x_mm, 220);
    EXPECT_EQ(ender.bed_y_mm, 220);
    EXPECT_EQ(ender.max_z_mm, 250);
    EXPECT_EQ(ender.material_name, "petg");
    EXPECT_EQ(ender.hotend_temp_c, 235);
}

TEST(Profile, UnknownKeyIsRefusedByName) {
    std::string json = kMinimalPrinter;
    json.insert(1, R"("bed_size": 3, )");
    EXPECT_EQ(printer_error(json), "printer profile 'p.json': key 'bed_size' is not a known setting");
}

TEST(Profile, WrongTypeAndOutOfRangeValuesAreNamed) {
    std::string wrong_type = kMinimalPrinter;
    wrong_type.insert(1, R"("wall_count": "two", )");
    EXPECT_EQ(printer_error(wrong_type), "printer profile 'p.json': key 'wall_count' expects an integer, got string");
    std::string out_of_range = kMinimalPrinter;
    out_of_range.insert(1, R"("layer_height_mm": 5, )");
    EXPECT_EQ(printer_error(out_of_range),
              "printer profile 'p.json': key 'layer_height_mm': layer_height_mm must be between 0.04 and 1.2");
}

TEST(Profile, MissingRequiredKeyAndBadJsonAreNamed) {
    EXPECT_EQ(printer_error(R"({"name": "p"})"), "printer profile 'p.json': key 'bed_x_mm' is required");
    EXPECT_NE(printer_error("{not json"), "");
    EXPECT_EQ(printer_error("[]"), "printer profile 'p.json': expected a JSON object, got array");
}

TEST(Profile, TemplateWithUnknownPlaceholderIsRefusedAtLoad) {
    std::string json = kMinimalPrinter;
    json.replace(json.find("[\"G28\"]"), 7, "[\"G28\", \"M104 S{temp}\"]");
    EXPECT_EQ(printer_error(json),
              "printer profile 'p.json': key 'start_gcode' line 2: unknown placeholder {temp} in 'M104 S{temp}'");
}

TEST(Profile, MaterialMayNotSetPrinterGeometry) {
    std::string json = kMinimalMaterial;
    json.insert(1, R"("bed_x_mm": 300, )");
    try {
        parse_material_profile(json, "m.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "material profile 'm.json': key 'bed_x_mm' cannot be set in a material profile");
    }
}

TEST(Profile, LayersMergeDefaultsPrinterMaterialOverrides) {
    std::string printer_json = kMinimalPrinter;
    printer_json.insert(1, R"("retract_length_mm": 2, "retract_speed_mm_s": 40, "wall_count": 3, )");
    std::string material_json = kMinimalMaterial;
    material_json.insert(1, R"("retract_length_mm": 1.5, )");
    PrinterProfile printer = parse_printer_profile(printer_json, "p.json");
    MaterialProfile material = parse_material_profile(material_json, "m.json");
    PrintSettings s = merge_settings(printer, material, {{"wall_count", "4"}});
    EXPECT_EQ(s.infill_density_percent, PrintSettings{}.infill_density_percent);  // default
    EXPECT_EQ(s.filament_diameter_mm, 2.85);                                     // printer
    EXPECT_EQ(s.retract_speed_mm_s, 40);                                         // printer
    EXPECT_EQ(s.retract_length_mm, 1.5);                                         // material over printer
    EXPECT_EQ(s.wall_count, 4);                                                  // override over printer
    EXPECT_EQ(s.first_layer_bed_temp_c, 60);
}

TEST(Profile, OverridesAreValidated) {
    PrinterProfile printer = parse_printer_profile(kMinimalPrinter, "p.json");
    MaterialProfile material = parse_material_profile(kMinimalMaterial, "m.json");
    auto error = [&](std::map<std::string, std::string> overrides) -> std::string {
        try {
            merge_settings(printer, material, overrides);
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_EQ(error({{"wall_cont", "3"}}), "override 'wall_cont=3': wall_cont is not a known setting");
    EXPECT_EQ(error({{"layer_height_mm", "thin"}}), "override 'layer_height_mm=thin': layer_height_mm expects a number, got 'thin'");
    EXPECT_EQ(error({{"infill_pattern", "gyroid"}}),
              "override 'infill_pattern=gyroid': infill_pattern must be one of rectilinear, grid, got 'gyroid'");
    EXPECT_EQ(error({{"start_gcode", "G28"}}), "override 'start_gcode=G28': start_gcode can only be set in a profile");
    EXPECT_EQ(error({{"relative_e", "true"}}), "");
}

TEST(Profile, OverrideStringsNeedKeyEqualsValue) {
    EXPECT_EQ(parse_overrides({"wall_count=3", "infill_pattern=grid"}),
              (std::map<std::string, std::string>{{"wall_count", "3"}, {"infill_pattern", "grid"}}));
    EXPECT_THROW(parse_overrides({"wall_count"}), InputError);
    EXPECT_THROW(parse_overrides({"=3"}), InputError);
    EXPECT_THROW(parse_overrides({"a=1", "a=2"}), InputError);
}

TEST(Profile, CrossFieldChecksNameTheSettings) {
    PrinterProfile printer = parse_printer_profile(kMinimalPrinter, "p.json");
    MaterialProfile material = parse_material_profile(kMinimalMaterial, "m.json");
    EXPECT_THROW(merge_settings(printer, material, {{"line_width_mm", "2"}}), InputError);
    EXPECT_THROW(merge_settings(printer, material, {{"layer_height_mm", "0.4"}}), InputError);
    EXPECT_THROW(merge_settings(printer, material, {{"park_x_mm", "500"}}), InputError);
}

}  // namespace
}  // namespace lamina
