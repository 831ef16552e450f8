// Inside-out bodies: a closed body whose every normal points into the
// material is turned (and named in a warning); bodies that are right, and
// open bodies whose bounded volume means nothing, are left as they are.
#include "core/import/body_orientation.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/import/trimmed_volume.hpp"
#include "core/nurbs/builders.hpp"
#include "core/model/model_checks.hpp"
#include "core/nurbs/transform.hpp"

namespace lamina {
namespace {

Body inside_out(Body body) {
    for (Face& face : body.faces) face.reversed = !face.reversed;
    return body;
}

std::vector<bool> reversed_flags(const Body& body) {
    std::vector<bool> flags;
    for (const Face& face : body.faces) flags.push_back(face.reversed);
    return flags;
}

TEST(BodyOrientation, BodiesThatAreRightAreLeftAlone) {
    Model model;
    model.bodies = {make_sphere({0, 0, 20}, 20), make_torus({0, 0, 5}, 20, 5), make_box({-20, -15, 0}, {20, 15, 20}),
                    make_hollow_sphere({0, 0, 20}, 20, 15), make_cone({0, 0, 0}, 20, 30)};
    const Model before = model;
    EXPECT_TRUE(turn_inverted_bodies_outward(model).empty());
    for (std::size_t b = 0; b < model.bodies.size(); ++b)
        EXPECT_EQ(reversed_flags(model.bodies[b]), reversed_flags(before.bodies[b])) << model.bodies[b].name;
}

TEST(BodyOrientation, AnInsideOutBodyIsTurnedAndNamed) {
    const Body right = make_torus({0, 0, 5}, 20, 5, "ring");
    Model model;
    model.bodies = {make_sphere({0, 0, 20}, 20), inside_out(right)};
    const std::vector<std::string> warnings = turn_inverted_bodies_outward(model);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("body 1 'ring' is inside out"), std::string::npos) << warnings[0];
    EXPECT_EQ(reversed_flags(model.bodies[1]), reversed_flags(right));
    EXPECT_GT(trimmed_body_volume(model.bodies[1]), 0);
}

TEST(BodyOrientation, AHollowBodyInsideOutAsAWholeIsTurned) {
    const Body right = make_hollow_sphere({0, 0, 20}, 20, 15);
    Model model;
    model.bodies = {inside_out(right)};
    EXPECT_EQ(turn_inverted_bodies_outward(model).size(), 1u);
    EXPECT_EQ(reversed_flags(model.bodies[0]), reversed_flags(right));
}

TEST(BodyOrientation, ABodyFarOutOnTheBedIsJudgedLikeOneAtTheOrigin) {
    const Body right = translated(make_cylinder({-30, 0, 10}, {30, 0, 10}, 10), {250, -180, 40});
    Model model;
    model.bodies = {right, inside_out(right)};
    EXPECT_EQ(turn_inverted_bodies_outward(model).size(), 1u);
    EXPECT_EQ(reversed_flags(model.bodies[0]), reversed_flags(right));
    EXPECT_EQ(reversed_flags(model.bodies[1]), reversed_flags(right));
}

TEST(BodyOrientation, AnOpenBodyIsNotTurnedWhateverItsNormals) {
    // A box without its top: its divergence "volume" depends on where the
    // origin is, so its sign says nothing about the normals.
    Body open = make_box({0, 0, 0}, {10, 10, 10});
    const auto top = std::find_if(open.faces.begin(), open.faces.end(), [](const Face& f) {
        return body_bounds(Body{"", {f}}).min.z > 9.999;
    });
    ASSERT_NE(top, open.faces.end());
    open.faces.erase(top);
    for (const Body& candidate : {open, inside_out(open)}) {
        Model model;
        model.bodies = {candidate};
        EXPECT_TRUE(turn_inverted_bodies_outward(model).empty());
        EXPECT_EQ(reversed_flags(model.bodies[0]), reversed_flags(candidate));
    }
}

}  // namespace
}  // namespace lamina
