// Start/end templates: placeholders become setting values; an unknown one is
// an error naming the template line.
#include "core/gcode/gcode_template.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace lamina {
namespace {

TEST(GcodeTemplate, PlaceholdersAreReplacedBySettingValues) {
    PrintSettings s;
    s.first_layer_hotend_temp_c = 215;
    s.bed_temp_c = 60;
    s.bed_x_mm = 250;
    s.max_z_mm = 210;
    s.travel_speed_mm_s = 150;
    auto out = expand_template({"M109 S{first_layer_hotend_temp}", "M140 S{bed_temp}",
                                "G0 X{bed_x} Z{park_z} F{travel_feed}"},
                               s, 42.5, "start_gcode");
    EXPECT_EQ(out, (std::vector<std::string>{"M109 S215", "M140 S60", "G0 X250 Z42.5 F9000"}));
}

TEST(GcodeTemplate, UnknownPlaceholderIsNamedWithItsLine) {
    try {
        check_template({"G28", "M104 S{hotend}"}, "printer 'x.json' start_gcode");
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "printer 'x.json' start_gcode line 2: unknown placeholder {hotend} in 'M104 S{hotend}'");
    }
}

TEST(GcodeTemplate, UnbalancedBracesAreErrors) {
    EXPECT_THROW(check_template({"M104 S{hotend_temp"}, "t"), InputError);
    EXPECT_THROW(check_template({"M104 S}"}, "t"), InputError);
    EXPECT_NO_THROW(check_template({"M104 S{hotend_temp}"}, "t"));
}

TEST(GcodeTemplate, EveryDocumentedPlaceholderExists) {
    for (const char* name : {"hotend_temp", "bed_temp", "bed_x", "bed_y", "max_z", "park_x", "park_y", "park_z"}) {
        EXPECT_NO_THROW(check_template({std::string("M117 {") + name + "}"}, "t")) << name;
    }
}

}  // namespace
}  // namespace lamina
