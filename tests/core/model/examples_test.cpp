// Specification of the example models: each one is the exact solid PEERS.md
// describes (every face on the analytic surface, outward normals out of the
// solid, bounds exact), examples/models/*.json are exactly what the builders
// write today, and the builders agree with the independently generated
// ../shared/models/*.json (same solids at 3/4 of the size).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/model/examples.hpp"
#include "core/model/model_json.hpp"
#include "core/nurbs/transform.hpp"
#include "tests/core/model/support/model_compare.hpp"
#include "tests/core/model/support/solid_distance.hpp"

namespace lamina {
namespace {

using test::ImplicitSolid;

struct ExpectedBody {
    std::string name;
    ImplicitSolid solid;
    Box3 bounds;
};

Box3 box(Vec3 min, Vec3 max) {
    return Box3{min, max};
}

// The solids of examples.hpp, scaled by `s` (1: PEERS.md; 0.75: ../shared/models).
std::vector<ExpectedBody> expected_bodies(const std::string& name, double s) {
    using namespace test;
    if (name == "sphere")
        return {{"sphere", sphere_solid(Vec3{0, 0, 20} * s, 20 * s),
                 box(Vec3{-20, -20, 0} * s, Vec3{20, 20, 40} * s)}};
    if (name == "torus")
        return {{"torus", torus_solid(Vec3{0, 0, 5} * s, 20 * s, 5 * s),
                 box(Vec3{-25, -25, 0} * s, Vec3{25, 25, 10} * s)}};
    if (name == "cone")
        return {{"cone", cone_solid({}, 20 * s, 30 * s),
                 box(Vec3{-20, -20, 0} * s, Vec3{20, 20, 30} * s)}};
    if (name == "cylinder")
        return {{"cylinder", cylinder_x_solid(-30 * s, 30 * s, 0, 10 * s, 10 * s),
                 box(Vec3{-30, -10, 0} * s, Vec3{30, 10, 20} * s)}};
    if (name == "box")
        return {{"box", box_solid(Vec3{-20, -15, 0} * s, Vec3{20, 15, 20} * s),
                 box(Vec3{-20, -15, 0} * s, Vec3{20, 15, 20} * s)}};
    if (name == "stepped")
        return {{"base", box_solid(Vec3{-20, -20, 0} * s, Vec3{20, 20, 10} * s),
                 box(Vec3{-20, -20, 0} * s, Vec3{20, 20, 10} * s)},
                {"top", box_solid(Vec3{-10, -10, 10} * s, Vec3{10, 10, 20} * s),
                 box(Vec3{-10, -10, 10} * s, Vec3{10, 10, 20} * s)}};
    if (name == "stepped_one_body")
        return {{"stepped",
                 union_solid(box_solid(Vec3{-20, -20, 0} * s, Vec3{20, 20, 10} * s),
                             box_solid(Vec3{-10, -10, 10} * s, Vec3{10, 10, 20} * s)),
                 box(Vec3{-20, -20, 0} * s, Vec3{20, 20, 20} * s)}};
    if (name == "two_spheres")
        return {{"left", sphere_solid(Vec3{-10, 0, 15} * s, 15 * s),
                 box(Vec3{-25, -15, 0} * s, Vec3{5, 15, 30} * s)},
                {"right", sphere_solid(Vec3{10, 0, 15} * s, 15 * s),
                 box(Vec3{-5, -15, 0} * s, Vec3{25, 15, 30} * s)}};
    if (name == "hollow_sphere")
        return {{"hollow_sphere", shell_solid(Vec3{0, 0, 20} * s, 20 * s, 15 * s),
                 box(Vec3{-20, -20, 0} * s, Vec3{20, 20, 40} * s)}};
    ADD_FAILURE() << "no expectation for example " << name;
    return {};
}

// Every face of `body` on the solid's boundary, normals out, bounds exact.
void expect_body_is(const Body& body, const ExpectedBody& expected, const std::string& label) {
    const double size =
        std::max({expected.bounds.size().x, expected.bounds.size().y, expected.bounds.size().z});
    const test::SurfaceCheck check = test::check_body_on_solid(body, expected.solid, 1e-4 * size);
    EXPECT_GT(check.samples, 0) << label;
    EXPECT_LE(check.max_residual, 1e-9 * size) << label;
    EXPECT_EQ(check.wrong_normals, 0) << label << ": first at " << check.first_wrong;
    const Box3 sampled = test::sampled_bounds(body);
    for (auto [got, want] :
         {std::pair{sampled.min, expected.bounds.min}, {sampled.max, expected.bounds.max}}) {
        EXPECT_NEAR(got.x, want.x, 1e-9 * size) << label;
        EXPECT_NEAR(got.y, want.y, 1e-9 * size) << label;
        EXPECT_NEAR(got.z, want.z, 1e-9 * size) << label;
    }
}

std::string read_text(const std::string& path) {
    std::ifstream in(path);
    EXPECT_TRUE(in) << "cannot open " << path;
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST(ExampleModels, NamesAreTheAgreedOnes) {
    EXPECT_EQ(example_model_names(),
              (std::vector<std::string>{"sphere", "torus", "cone", "cylinder", "box", "stepped",
                                        "stepped_one_body", "two_spheres", "hollow_sphere"}));
}

TEST(ExampleModels, EachIsTheExactSolidOfPeersMd) {
    for (const std::string& name : example_model_names()) {
        const Model model = example_model(name);
        const std::vector<ExpectedBody> expected = expected_bodies(name, 1);
        EXPECT_EQ(model.units, "mm");
        ASSERT_EQ(model.bodies.size(), expected.size()) << name;
        for (std::size_t b = 0; b < expected.size(); ++b) {
            EXPECT_EQ(model.bodies[b].name, expected[b].name) << name;
            expect_body_is(model.bodies[b], expected[b], name + " body " + std::to_string(b));
        }
    }
}

TEST(ExampleModels, UnknownNameIsRefusedListingTheKnownOnes) {
    try {
        example_model("teapot");
        FAIL() << "an unknown example was built";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("unknown example 'teapot'"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("sphere, torus, cone"), std::string::npos) << e.what();
    }
}

TEST(ExampleModels, RoundTripThroughJsonIsBitIdentical) {
    for (const std::string& name : example_model_names()) {
        const Model model = example_model(name);
        EXPECT_EQ(test::first_difference(model, parse_model_json(write_model_json(model), name)),
                  "")
            << name;
    }
}

// examples/models/NAME.json were written by `lamina example NAME -o FILE`;
// if a builder changes, regenerate them with that command (the test says which).
TEST(ExampleModels, CommittedFilesAreWhatTheBuildersWriteToday) {
    for (const std::string& name : example_model_names()) {
        const std::string path =
            std::string(LAMINA_SOURCE_DIR) + "/examples/models/" + name + ".json";
        EXPECT_TRUE(read_text(path) == write_model_json(example_model(name)))
            << path << " is stale: regenerate it with `lamina example " << name << " -o " << path
            << "`";
    }
}

// ../shared/models/*.json come from an independent generator at 3/4 of the
// PEERS.md sizes; the builders' solids scaled to those sizes must be the same.
TEST(ExampleModels, BuildersAgreeWithTheSharedModels) {
    const std::vector<std::pair<std::string, std::string>> pairs = {
        {"sphere", "sphere"},          {"torus", "torus"}, {"cone", "cone"},
        {"cylinder", "cylinder"},      {"box", "box"},     {"step", "stepped"},
        {"two_spheres", "two_spheres"}};
    const double s = 0.75;
    for (const auto& [file, example] : pairs) {
        const std::string path = std::string(LAMINA_SHARED_DIR) + "/models/" + file + ".json";
        Model shared = parse_model_json(read_text(path), path);
        if (file == "torus") {
            // Known defect of the shared file: its face says "reversed": false,
            // but Su × Sv points into the tube (at the outer equator (18.75, 0,
            // 3.75): Su = +z, Sv = +y, Su × Sv = −x). The check below would
            // find every normal wrong; with the flag corrected it must find none.
            ASSERT_FALSE(shared.bodies[0].faces[0].reversed)
                << "torus.json was fixed: drop this branch";
            shared.bodies[0].faces[0].reversed = true;
        }
        const Model built = scaled(example_model(example), s);
        const std::vector<ExpectedBody> expected = expected_bodies(example, s);
        ASSERT_EQ(shared.bodies.size(), expected.size()) << file;
        ASSERT_EQ(built.bodies.size(), expected.size()) << file;
        for (std::size_t b = 0; b < expected.size(); ++b) {
            expect_body_is(shared.bodies[b], expected[b],
                           "shared " + file + " body " + std::to_string(b));
            expect_body_is(built.bodies[b], expected[b],
                           "built " + example + " body " + std::to_string(b));
        }
    }
}

}  // namespace
}  // namespace lamina
