// Specification of `lamina inspect`, run as a user runs it: exit 0 with the
// report for a good model, exit 2 with one line on stderr naming the body,
// face and field for a broken one, and exit 2 for bad usage.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/daemon/cli/support/run_lamina.hpp"

namespace lamina {
namespace {

using test::quoted;
using test::run_lamina;

std::string example_path(const std::string& name) {
    return std::string(LAMINA_SOURCE_DIR) + "/examples/models/" + name + ".json";
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(CommandInspect, ReportsBodiesFacesAndPatchCountsAndExitsZero) {
    const test::RunResult r = run_lamina("inspect " + quoted(example_path("sphere")));
    EXPECT_EQ(r.exit_status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_TRUE(contains(r.out, "1 body, 1 face")) << r.out;
    EXPECT_TRUE(
        contains(r.out, "body 0 'sphere': 1 face, bounds x [-20, 20]  y [-20, 20]  z [0, 40]"))
        << r.out;
    EXPECT_TRUE(contains(
        r.out, "face 0: degree 2x2, control net 9x5, 8 Bezier patches, not reversed, untrimmed"))
        << r.out;
    EXPECT_TRUE(contains(r.out, "Bezier patches: 8\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "tiny patches at tolerance 0.02 mm, layer height 0.2 mm: "))
        << r.out;
    EXPECT_TRUE(contains(r.out, "warnings: none")) << r.out;
}

TEST(CommandInspect, WarnsThatOverlappingBodiesPrintAsTheirUnion) {
    const test::RunResult r = run_lamina("inspect " + quoted(example_path("two_spheres")));
    EXPECT_EQ(r.exit_status, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "warning: bodies 0 'left' and 1 'right' overlap (by bounds)"))
        << r.out;
}

TEST(CommandInspect, JsonReportCountsMoreTinyPatchesAtAFinerTolerance) {
    const auto report = [](const std::string& tolerance) {
        const test::RunResult r = run_lamina("inspect " + quoted(example_path("torus")) +
                                             " --json --tolerance " + tolerance);
        EXPECT_EQ(r.exit_status, 0) << r.err;
        return nlohmann::json::parse(r.out);
    };
    const nlohmann::json coarse = report("0.02");
    const nlohmann::json fine = report("0.005");
    EXPECT_EQ(coarse["bodies"].size(), 1u);
    EXPECT_EQ(coarse["bodies"][0]["faces"][0]["control_net"], nlohmann::json({9, 9}));
    EXPECT_EQ(coarse["bezier_patches"], 16);
    EXPECT_EQ(coarse["tolerance"], 0.02);
    EXPECT_GE(coarse["tiny_patches"].get<int>(), 16);
    EXPECT_GT(fine["tiny_patches"].get<int>(), coarse["tiny_patches"].get<int>());
    EXPECT_EQ(coarse["bounds"]["max"], nlohmann::json({25.0, 25.0, 10.0}));
}

TEST(CommandInspect, BrokenModelExitsTwoNamingBodyFaceAndField) {
    const test::TemporaryDirectory dir;
    std::string text = test::read_text_file(example_path("sphere"));
    const std::string weight = ", 0.7071067811865476]";
    ASSERT_NE(text.find(weight), std::string::npos);
    text.replace(text.find(weight), weight.size(), ", -1.0]");
    const std::string path = dir.write("broken.json", text);
    const test::RunResult r = run_lamina("inspect " + quoted(path));
    EXPECT_EQ(r.exit_status, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err,
              "lamina inspect: " + path +
                  ": body 0 'sphere' face 0 control_points[0][1][3] (w): weight -1 must be > 0\n");
}

TEST(CommandInspect, TruncatedModelExitsTwo) {
    const test::TemporaryDirectory dir;
    const std::string text = test::read_text_file(example_path("box"));
    const std::string path = dir.write("cut.json", text.substr(0, text.size() / 3));
    const test::RunResult r = run_lamina("inspect " + quoted(path));
    EXPECT_EQ(r.exit_status, 2);
    EXPECT_TRUE(contains(r.err, path + ": not valid JSON (the file is truncated)")) << r.err;
}

TEST(CommandInspect, MissingFileExitsTwo) {
    const test::RunResult r = run_lamina("inspect /nonexistent/model.json");
    EXPECT_EQ(r.exit_status, 2);
    EXPECT_TRUE(contains(r.err, "cannot read '/nonexistent/model.json'")) << r.err;
}

TEST(CommandInspect, BadUsageExitsTwo) {
    EXPECT_EQ(run_lamina("inspect").exit_status, 2);
    const test::RunResult negative =
        run_lamina("inspect " + quoted(example_path("box")) + " --layer-height 0");
    EXPECT_EQ(negative.exit_status, 2);
    EXPECT_TRUE(contains(negative.err, "--layer-height must be greater than 0")) << negative.err;
    EXPECT_EQ(run_lamina("inspect " + quoted(example_path("box")) + " --tolerance abc").exit_status,
              2);
}

}  // namespace
}  // namespace lamina
