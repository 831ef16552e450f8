// Specification of `lamina slice`, run as a user runs it (FORMATS.md): --at
// slices exactly at a height (the sphere's top pole gives a point touch with
// the material below in the --contours file), --from/--to limit the layer
// sequence, --svg writes one picture per layer (with the named cells for
// --svg-cells), every run ends with one summary line on stderr, and bad input
// or usage exits 2 with one line naming what was wrong.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "tests/daemon/cli/support/run_lamina.hpp"

namespace lamina {
namespace {

using test::quoted;
using test::run_lamina;

std::string example_path(const std::string& name) {
    return std::string(LAMINA_SOURCE_DIR) + "/examples/models/" + name + ".json";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::size_t line_count(const std::string& text) {
    std::size_t n = 0;
    for (char c : text) n += c == '\n' ? 1 : 0;
    return n;
}

TEST(CommandSlice, AtTheSpheresTopPoleWritesAPointTouchWithMaterialBelow) {
    test::TemporaryDirectory dir;
    const std::string contours = (dir.path() / "layers.json").string();
    const test::RunResult r =
        run_lamina("slice " + quoted(example_path("sphere")) + " --at 40 --at 20 --contours " + quoted(contours));
    ASSERT_EQ(r.exit_status, 0) << r.err;
    const nlohmann::json doc = nlohmann::json::parse(test::read_text_file(contours));
    EXPECT_EQ(doc["format"], "lamina-layers");
    EXPECT_EQ(doc["tolerance"], 0.02);
    ASSERT_EQ(doc["layers"].size(), 2u);
    const nlohmann::json& pole = doc["layers"][0];
    EXPECT_EQ(pole["z"], 40.0);
    EXPECT_TRUE(pole["regions"].empty());
    ASSERT_EQ(pole["touches"].size(), 1u);
    EXPECT_EQ(pole["touches"][0]["type"], "point");
    EXPECT_EQ(pole["touches"][0]["side"], "below");
    const double x = pole["touches"][0]["points"][0][0], y = pole["touches"][0]["points"][0][1];
    EXPECT_LT(std::hypot(x, y), 0.02);
    EXPECT_EQ(doc["layers"][1]["regions"].size(), 1u);  // the equator
}

TEST(CommandSlice, PrintsOneSummaryLineOnStderr) {
    const test::RunResult r = run_lamina("slice " + quoted(example_path("sphere")) + " --at 40 --at 20");
    ASSERT_EQ(r.exit_status, 0) << r.err;
    EXPECT_EQ(line_count(r.err), 1u) << r.err;
    EXPECT_TRUE(contains(r.err, "2 layers, 1 regions, 1 touches, 0 warnings, ")) << r.err;
    EXPECT_EQ(r.out, "");
}

TEST(CommandSlice, SvgWritesOnePicturePerLayerOfTheRange) {
    test::TemporaryDirectory dir;
    const std::filesystem::path pictures = dir.path() / "svg";
    const std::string contours = (dir.path() / "layers.json").string();
    const test::RunResult r = run_lamina("slice " + quoted(example_path("torus")) + " --tolerance 0.1 --from 4 --to 5 --svg " +
                                         quoted(pictures.string()) + " --contours " + quoted(contours));
    ASSERT_EQ(r.exit_status, 0) << r.err;
    // z = (i + ½)·0.2 in [4, 5]: 4.1, 4.3, 4.5, 4.7, 4.9.
    const nlohmann::json doc = nlohmann::json::parse(test::read_text_file(contours));
    ASSERT_EQ(doc["layers"].size(), 5u);
    EXPECT_NEAR(doc["layers"][0]["z"].get<double>(), 4.1, 1e-9);
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(pictures)) {
        ++files;
        EXPECT_EQ(entry.path().extension(), ".svg");
        const std::string svg = test::read_text_file(entry.path());
        EXPECT_TRUE(contains(svg, "<svg")) << entry.path();
        EXPECT_TRUE(contains(svg, "data-holes=\"1\"")) << entry.path() << ": the torus' layers are annuli";
    }
    EXPECT_EQ(files, 5u);
    EXPECT_TRUE(std::filesystem::exists(pictures / "layer_0000_z4.1000.svg"));
    EXPECT_TRUE(contains(r.err, "5 layers, 5 regions, 0 touches")) << r.err;
}

TEST(CommandSlice, SvgCellsDrawsTheNamedCellsAndLabelsTouches) {
    test::TemporaryDirectory dir;
    const std::filesystem::path pictures = dir.path() / "cells";
    const test::RunResult r = run_lamina("slice " + quoted(example_path("sphere")) + " --tolerance 0.1 --at 0 --svg " +
                                         quoted(pictures.string()) + " --svg-cells");
    ASSERT_EQ(r.exit_status, 0) << r.err;
    const std::string svg = test::read_text_file(pictures / "layer_0000_z0.0000.svg");
    EXPECT_TRUE(contains(svg, "class=\"cell ")) << "no cells drawn";
    EXPECT_TRUE(contains(svg, "point touch (material above)"));
}

TEST(CommandSlice, ARangeOutsideTheModelGivesNoLayersButSucceeds) {
    const test::RunResult r = run_lamina("slice " + quoted(example_path("box")) + " --from 50 --to 60");
    EXPECT_EQ(r.exit_status, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "0 layers, 0 regions")) << r.err;
}

// An ASCII STL of the box [0, x] × [0, y] × [0, z], faces wound outward.
std::string box_stl(double x, double y, double z) {
    const double c[8][3] = {{0, 0, 0}, {x, 0, 0}, {x, y, 0}, {0, y, 0}, {0, 0, z}, {x, 0, z}, {x, y, z}, {0, y, z}};
    const int faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                              {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
    std::string out = "solid box\n";
    for (const auto& f : faces) {
        out += " facet normal 0 0 0\n  outer loop\n";
        for (int v : f)
            out += "   vertex " + std::to_string(c[v][0]) + " " + std::to_string(c[v][1]) + " " +
                   std::to_string(c[v][2]) + "\n";
        out += "  endloop\n endfacet\n";
    }
    return out + "endsolid box\n";
}

// A part drawn in other units (occt_bearing.iges is 0.031 mm tall): no layer
// cuts it. Slicing says so; printing it is refused, naming its height.
TEST(CommandSlice, AModelThinnerThanHalfALayerIsNamedNotSilentlyEmpty) {
    test::TemporaryDirectory dir;
    const std::string thin = dir.write("thin.stl", box_stl(0.1, 0.12, 0.03));
    const test::RunResult r = run_lamina("slice " + quoted(thin));
    EXPECT_EQ(r.exit_status, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "warning: the model is 0.03 mm tall, less than half a layer (0.2 mm): no layer cuts it"))
        << r.err;
    EXPECT_TRUE(contains(r.err, "0 layers, 0 regions, 0 touches, 1 warnings")) << r.err;
    const test::RunResult print = run_lamina("slice " + quoted(thin) + " -o " + quoted((dir.path() / "thin.gcode").string()));
    EXPECT_EQ(print.exit_status, 2) << print.err;
    EXPECT_TRUE(contains(print.err, "model is 0.03 mm tall, less than half a layer (0.2 mm)")) << print.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "thin.gcode"));
}

TEST(CommandSlice, ABadModelExitsTwoWithOneLineNamingIt) {
    test::TemporaryDirectory dir;
    const std::string broken = dir.write("broken.json", R"({"format": "lamina-nurbs", "version": 1, "bodies": [)");
    const test::RunResult r = run_lamina("slice " + quoted(broken));
    EXPECT_EQ(r.exit_status, 2);
    EXPECT_EQ(line_count(r.err), 1u) << r.err;
    EXPECT_TRUE(contains(r.err, "broken.json")) << r.err;
    const test::RunResult missing = run_lamina("slice " + quoted((dir.path() / "nothing.json").string()));
    EXPECT_EQ(missing.exit_status, 2);
    EXPECT_TRUE(contains(missing.err, "nothing.json")) << missing.err;
}

TEST(CommandSlice, BadUsageExitsTwoNamingTheOption) {
    const std::string model = quoted(example_path("sphere"));
    const test::RunResult tolerance = run_lamina("slice " + model + " --tolerance 1");
    EXPECT_EQ(tolerance.exit_status, 2);
    EXPECT_TRUE(contains(tolerance.err, "--tolerance: 1 mm is outside 0.005 ... 0.2 mm")) << tolerance.err;
    const test::RunResult height = run_lamina("slice " + model + " --layer-height 0");
    EXPECT_EQ(height.exit_status, 2);
    EXPECT_TRUE(contains(height.err, "--layer-height: 0 mm is outside 0.04 ... 1.2 mm")) << height.err;
    const test::RunResult thin = run_lamina("slice " + model + " --layer-height 0.00001");
    EXPECT_EQ(thin.exit_status, 2);
    EXPECT_TRUE(contains(thin.err, "--layer-height: 1e-05 mm is outside 0.04 ... 1.2 mm")) << thin.err;
    const test::RunResult range = run_lamina("slice " + model + " --from 5 --to 1");
    EXPECT_EQ(range.exit_status, 2);
    EXPECT_TRUE(contains(range.err, "--from 5 is above --to 1")) << range.err;
    const test::RunResult cells = run_lamina("slice " + model + " --svg-cells");
    EXPECT_EQ(cells.exit_status, 2);
    EXPECT_TRUE(contains(cells.err, "--svg-cells needs --svg DIR")) << cells.err;
    const test::RunResult unknown = run_lamina("slice " + model + " --tolerence 0.1");
    EXPECT_EQ(unknown.exit_status, 2);
    EXPECT_TRUE(contains(unknown.err, "unknown option --tolerence")) << unknown.err;
    const test::RunResult none = run_lamina("slice");
    EXPECT_EQ(none.exit_status, 2);
    EXPECT_TRUE(contains(none.err, "expected one MODEL file, got 0")) << none.err;
}

}  // namespace
}  // namespace lamina
