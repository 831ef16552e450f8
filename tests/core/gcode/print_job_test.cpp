// The streaming job: a window of layers, order and grid checks, refusal of
// what does not fit before any G-code, first-layer and end-of-job behaviour.
#include "core/gcode/print_job.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "tests/core/gcode/support/analytic_solids.hpp"
#include "tests/core/gcode/support/gcode_interpreter.hpp"
#include "tests/core/gcode/support/test_profiles.hpp"

namespace lamina {
namespace {

using testing::Solid;

const Box3 kBox = testing::bounds_of(Solid::box);

Layer box_layer(int i, double h = 0.2) { return testing::section(Solid::box, (i + 0.5) * h); }

int layer_comments(const std::vector<std::string>& lines) {
    int n = 0;
    for (const std::string& l : lines) n += l.rfind(";LAYER:", 0) == 0 ? 1 : 0;
    return n;
}

TEST(PrintJob, LayersComeOutOnceTheSkinWindowAboveThemIsIn) {
    PrintSettings s = testing::shipped_settings("generic-i3", "pla");
    PrintJob job(s, kBox);
    ASSERT_EQ(job.layers_needed_ahead(), s.top_layers);
    EXPECT_GT(job.start_gcode().size(), 5u);
    for (int i = 0; i < s.top_layers; ++i) EXPECT_EQ(layer_comments(job.push_layer(box_layer(i))), 0) << i;
    for (int i = s.top_layers; i < 20; ++i) EXPECT_EQ(layer_comments(job.push_layer(box_layer(i))), 1) << i;
    EXPECT_EQ(layer_comments(job.finish()), s.top_layers);
}

TEST(PrintJob, ModelThatDoesNotFitIsRefusedBeforeAnyGcode) {
    PrintSettings s = testing::shipped_settings("ender3", "pla");
    try {
        PrintJob job(s, {{0, 0, 0}, {230, 10, 10}});
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("model bounds 230 x 10 x 10 mm"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("build volume 220 x 220 x 250 mm"), std::string::npos) << e.what();
    }
}

TEST(PrintJob, LayerOutOfOrderOrOffTheGridIsRefused) {
    PrintSettings s = testing::shipped_settings("generic-i3", "pla");
    PrintJob job(s, kBox);
    job.push_layer(box_layer(0));
    EXPECT_THROW(job.push_layer(box_layer(2)), InputError);
    EXPECT_THROW(job.push_layer(testing::section(Solid::box, 0.37)), InputError);
    EXPECT_THROW(job.push_layer(testing::section(Solid::box, 25.1)), InputError);
    EXPECT_NO_THROW(job.push_layer(box_layer(1)));
}

TEST(PrintJob, TouchFeaturesAloneAddNoExtrusion) {
    PrintSettings s = testing::shipped_settings("generic-i3", "pla");
    PrintJob job(s, {{-20, -20, 0}, {20, 20, 0.6}});
    std::vector<std::string> lines = job.start_gcode();
    for (int i = 0; i < 3; ++i) {
        Layer layer;
        layer.z = (i + 0.5) * 0.2;
        layer.touches.push_back({TouchType::curve, MaterialSide::above, {{-20, 0}, {0, 20}, {20, 0}}});
        layer.touches.push_back({TouchType::point, MaterialSide::below, {{0, 0}}});
        auto out = job.push_layer(layer);
        lines.insert(lines.end(), out.begin(), out.end());
    }
    auto out = job.finish();
    lines.insert(lines.end(), out.begin(), out.end());
    testing::Program p = testing::interpret(lines);
    ASSERT_TRUE(p.errors.empty()) << p.errors.front();
    EXPECT_EQ(p.layer_count, 3);
    for (const testing::Move& m : p.moves) EXPECT_FALSE(m.e_delta > 0 && m.from.xy() != m.to.xy()) << m.line;
}

TEST(PrintJob, FirstLayerIsSlowWithSkirtAndLaterLayersGetFanAndPrintTemperature) {
    PrintSettings s = testing::shipped_settings("generic-i3", "pla");
    PrintJob job(s, kBox);
    std::vector<std::string> lines = job.start_gcode();
    for (int i = 0; i < 10; ++i) {
        auto out = job.push_layer(box_layer(i));
        lines.insert(lines.end(), out.begin(), out.end());
    }
    auto out = job.finish();
    lines.insert(lines.end(), out.begin(), out.end());
    testing::Program p = testing::interpret(lines);
    bool skirt = false;
    for (const testing::Move& m : p.moves) {
        if (m.layer == 0 && m.e_delta > 0 && m.from.xy() != m.to.xy()) {
            EXPECT_LE(m.feed_mm_min, s.first_layer_speed_mm_s * 60 + 1e-9);
            skirt = skirt || m.type == "SKIRT";
        }
    }
    EXPECT_TRUE(skirt);
    auto index_of = [&](const std::string& text) {
        return std::find(lines.begin(), lines.end(), text) - lines.begin();
    };
    EXPECT_LT(index_of(";LAYER:1"), index_of("M106 S255"));
    EXPECT_LT(index_of(";LAYER:1"), index_of("M104 S205"));
    EXPECT_LT(index_of("M109 S210"), index_of(";LAYER:0"));
    EXPECT_EQ(lines.back(), "M73 P100");
}

TEST(PrintJob, EndParksAboveThePrintWithinTheVolume) {
    PrintSettings s = testing::shipped_settings("generic-i3", "pla");
    PrintJob job(s, {{-5, -5, 0}, {5, 5, 205}});
    std::vector<std::string> lines = job.start_gcode();
    for (int i = 0; i < job.layer_count(); ++i) {
        auto out = job.push_layer(testing::section(Solid::box, (i + 0.5) * 0.2));
        lines.insert(lines.end(), out.begin(), out.end());
    }
    auto out = job.finish();
    lines.insert(lines.end(), out.begin(), out.end());
    testing::Program p = testing::interpret(lines);
    double highest = 0;
    for (const testing::Move& m : p.moves) highest = std::max(highest, m.to.z);
    EXPECT_DOUBLE_EQ(highest, 210);  // 205 + 10 lift, capped at max_z
}

}  // namespace
}  // namespace lamina
