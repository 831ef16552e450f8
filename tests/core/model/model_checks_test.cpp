// Specification of the model checks: control-net bounds contain (and for the
// examples equal) the solid, and the warnings name what is suspicious —
// degenerate nets, trim loops outside the domain or turning the wrong way,
// bodies overlapping by bounds — and stay quiet for clean models.
#include <gtest/gtest.h>

#include "core/model/examples.hpp"
#include "core/model/model_checks.hpp"

namespace lamina {
namespace {

Face flat_face(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
    NurbsSurface s;
    s.knots_u = {0, 0, 1, 1};
    s.knots_v = {0, 0, 1, 1};
    s.rows = 2;
    s.cols = 2;
    s.control_points = {{a}, {b}, {c}, {d}};
    return Face{s, {}, false};
}

bool mentions(const std::vector<ModelWarning>& warnings, const std::string& text) {
    for (const ModelWarning& w : warnings) {
        if (w.message.find(text) != std::string::npos) return true;
    }
    return false;
}

TEST(ModelChecks, BoundsOfTheExamplesAreExact) {
    const Box3 sphere = model_bounds(example_model("sphere"));
    EXPECT_EQ(sphere.min, (Vec3{-20, -20, 0}));
    EXPECT_EQ(sphere.max, (Vec3{20, 20, 40}));
    const Box3 cylinder = model_bounds(example_model("cylinder"));
    EXPECT_EQ(cylinder.min, (Vec3{-30, -10, 0}));
    EXPECT_EQ(cylinder.max, (Vec3{30, 10, 20}));
    const Model stepped = example_model("stepped");
    EXPECT_EQ(body_bounds(stepped.bodies[1]).min, (Vec3{-10, -10, 10}));
    EXPECT_EQ(body_bounds(stepped.bodies[1]).max, (Vec3{10, 10, 20}));
}

TEST(ModelChecks, CleanExamplesHaveNoWarnings) {
    for (const char* name : {"sphere", "torus", "cone", "cylinder", "box", "stepped",
                             "stepped_one_body", "hollow_sphere"})
        EXPECT_TRUE(model_warnings(example_model(name)).empty())
            << name << ": " << model_warnings(example_model(name))[0].message;
}

TEST(ModelChecks, TouchingBodiesDoNotOverlapButOverlappingSpheresDo) {
    EXPECT_TRUE(model_warnings(example_model("stepped")).empty());
    const std::vector<ModelWarning> warnings = model_warnings(example_model("two_spheres"));
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].message,
              "bodies 0 'left' and 1 'right' overlap (by bounds): they print as their union");
    EXPECT_EQ(warnings[0].body, -1);
}

TEST(ModelChecks, WarnsAboutAFaceWhoseNetIsALine) {
    Model model = example_model("box");
    model.bodies[0].faces.push_back(flat_face({0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}));
    const std::vector<ModelWarning> warnings = model_warnings(model);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].body, 0);
    EXPECT_EQ(warnings[0].face, 6);
    EXPECT_TRUE(mentions(warnings, "body 0 'box' face 6: the control net is degenerate"));
}

TEST(ModelChecks, APoleRowIsNotDegenerate) {
    // The sphere's net has two rows collapsed to its poles: normal input.
    EXPECT_TRUE(model_warnings(example_model("sphere")).empty());
}

TEST(ModelChecks, WarnsAboutTrimLoopsOutsideTheDomainOrTurningTheWrongWay) {
    Model model = example_model("box");
    Face& face = model.bodies[0].faces[2];
    face.trim = {{{0, 0}, {0, 1}, {1, 1}, {1, 0}},       // outer loop clockwise
                 {{0.2, 0.2}, {0.4, 0.2}, {0.4, 0.4}},   // hole counter-clockwise
                 {{0.5, 0.5}, {0.5, 1.5}, {0.6, 0.5}}};  // leaves the domain, clockwise
    const std::vector<ModelWarning> warnings = model_warnings(model);
    EXPECT_TRUE(
        mentions(warnings, "body 0 'box' face 2: trim loop 0 (the outer loop) runs clockwise"));
    EXPECT_TRUE(mentions(warnings, "face 2: trim loop 1 (a hole) runs counter-clockwise"));
    EXPECT_TRUE(mentions(warnings, "face 2: trim loop 2 leaves the face's (u, v) domain"));
    EXPECT_EQ(warnings.size(), 3u);
}

}  // namespace
}  // namespace lamina
