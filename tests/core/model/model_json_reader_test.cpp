// Specification of the strict `lamina-nurbs` reader: valid files load (units
// converted to mm), and every class of malformed input is refused with a
// message naming the source, the body (index and name), the face and the field.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/model/model_json.hpp"

namespace lamina {
namespace {

using Json = nlohmann::json;

// body 0 'plate': one bilinear face; body 1 'dome': a bilinear face and a
// rational degree 2 × 1 face. Most tests break body 1's face 1.
Json valid_model() {
    return Json::parse(R"({
      "format": "lamina-nurbs", "version": 1, "units": "mm",
      "bodies": [
        {"name": "plate", "faces": [
          {"degree": [1, 1], "knots": [[0, 0, 1, 1], [0, 0, 1, 1]],
           "control_points": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]], "reversed": true}]},
        {"name": "dome", "faces": [
          {"degree": [1, 1], "knots": [[0, 0, 1, 1], [0, 0, 1, 1]],
           "control_points": [[[0, 0, 0, 1], [0, 1, 0, 1]], [[1, 0, 0, 1], [1, 1, 0, 1]]]},
          {"degree": [2, 1], "knots": [[0, 0, 0, 1, 1, 1], [0, 0, 2, 2]],
           "control_points": [[[1, 0, 0, 1], [1, 0, 1, 1]],
                              [[1, 1, 0, 0.7071067811865476], [1, 1, 1, 0.7071067811865476]],
                              [[0, 1, 0, 1], [0, 1, 1, 1]]],
           "trim": [[[0, 0], [1, 0], [1, 2], [0, 2]]],
           "reversed": false}]}]})");
}

Json& broken_face(Json& model) {
    return model["bodies"][1]["faces"][1];
}

std::string error_of(const std::string& text) {
    try {
        parse_model_json(text, "part.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

::testing::AssertionResult refused_with(const std::string& text,
                                        std::initializer_list<std::string> parts) {
    const std::string message = error_of(text);
    for (const std::string& part : parts) {
        if (message.find(part) == std::string::npos)
            return ::testing::AssertionFailure()
                   << "message '" << message << "' lacks '" << part << "'";
    }
    return ::testing::AssertionSuccess() << message;
}

::testing::AssertionResult refused_with(const Json& model,
                                        std::initializer_list<std::string> parts) {
    return refused_with(model.dump(), parts);
}

TEST(ModelJsonReader, ReadsAValidModelFieldByField) {
    const Model model = parse_model_json(valid_model().dump(), "part.json");
    ASSERT_EQ(model.bodies.size(), 2u);
    EXPECT_EQ(model.units, "mm");
    EXPECT_EQ(model.bodies[0].name, "plate");
    EXPECT_TRUE(model.bodies[0].faces[0].reversed);
    const Face& face = model.bodies[1].faces[1];
    EXPECT_FALSE(face.reversed);
    EXPECT_EQ(face.surface.degree_u, 2);
    EXPECT_EQ(face.surface.degree_v, 1);
    EXPECT_EQ(face.surface.rows, 3);
    EXPECT_EQ(face.surface.cols, 2);
    EXPECT_EQ(face.surface.cp(1, 1).point, (Vec3{1, 1, 1}));
    EXPECT_EQ(face.surface.cp(1, 1).weight, 0.7071067811865476);
    EXPECT_EQ(face.surface.knots_v, (std::vector<double>{0, 0, 2, 2}));
    ASSERT_EQ(face.trim.size(), 1u);
    EXPECT_EQ(face.trim[0][2], (Vec2{1, 2}));
}

TEST(ModelJsonReader, PointWithoutWeightHasWeightOneAndFaceWithoutReversedIsNot) {
    const Model model = parse_model_json(valid_model().dump(), "part.json");
    EXPECT_EQ(model.bodies[0].faces[0].surface.cp(1, 0).weight, 1.0);
    EXPECT_FALSE(model.bodies[1].faces[0].reversed);
    EXPECT_TRUE(model.bodies[1].faces[0].trim.empty());
}

TEST(ModelJsonReader, ConvertsCentimetresMetresAndInchesToMillimetres) {
    for (const auto& [unit, factor] : {std::pair{"cm", 10.0}, {"m", 1000.0}, {"in", 25.4}}) {
        Json j = valid_model();
        j["units"] = unit;
        const Model model = parse_model_json(j.dump(), "part.json");
        EXPECT_EQ(model.units, "mm");
        const Face& face = model.bodies[1].faces[1];
        EXPECT_EQ(face.surface.cp(1, 1).point, (Vec3{factor, factor, factor})) << unit;
        EXPECT_EQ(face.surface.cp(1, 1).weight, 0.7071067811865476) << "weights are not lengths";
        EXPECT_EQ(face.surface.knots_v, (std::vector<double>{0, 0, 2, 2}))
            << "knots are not lengths";
        EXPECT_EQ(face.trim[0][2], (Vec2{1, 2})) << "trim loops are parameters";
    }
}

TEST(ModelJsonReader, RefusesWrongRowCountForKnotsAndDegree) {
    Json j = valid_model();
    broken_face(j)["control_points"].erase(2);
    EXPECT_TRUE(refused_with(j, {"part.json: body 1 'dome' face 1 control_points", "2 rows",
                                 "knots[0] (6 knots) with degree[0] 2 needs 3"}));
}

TEST(ModelJsonReader, RefusesWrongColumnCountForKnotsAndDegree) {
    Json j = valid_model();
    broken_face(j)["knots"][1] = {0, 0, 0.5, 1, 1};
    EXPECT_TRUE(refused_with(j, {"body 1 'dome' face 1 control_points", "2 columns",
                                 "knots[1] (5 knots) with degree[1] 1 needs 3"}));
}

TEST(ModelJsonReader, RefusesRowsOfUnequalLength) {
    Json j = valid_model();
    broken_face(j)["control_points"][1].erase(1);
    EXPECT_TRUE(refused_with(
        j, {"body 1 'dome' face 1 control_points[1]", "has 1 points but row 0 has 2"}));
}

TEST(ModelJsonReader, RefusesTooFewKnotsForTheDegree) {
    Json j = valid_model();
    broken_face(j)["knots"][0] = {0, 0, 1, 1};
    EXPECT_TRUE(refused_with(j, {"body 1 'dome' face 1 knots[0]", "too few for degree 2"}));
}

TEST(ModelJsonReader, RefusesZeroWeight) {
    Json j = valid_model();
    broken_face(j)["control_points"][1][0][3] = 0;
    EXPECT_TRUE(refused_with(
        j, {"body 1 'dome' face 1 control_points[1][0][3] (w)", "weight 0 must be > 0"}));
}

TEST(ModelJsonReader, RefusesNegativeWeight) {
    Json j = valid_model();
    broken_face(j)["control_points"][2][1][3] = -0.5;
    EXPECT_TRUE(refused_with(
        j, {"body 1 'dome' face 1 control_points[2][1][3] (w)", "weight -0.5 must be > 0"}));
}

TEST(ModelJsonReader, RefusesDecreasingKnotVector) {
    Json j = valid_model();
    broken_face(j)["knots"][0] = {0, 0, 0, 1, 0.5, 1};
    // Not clamped either, but the first fault in reading order is the decrease.
    EXPECT_TRUE(refused_with(j, {"body 1 'dome' face 1 knots[0][4]", "less than"}));
}

TEST(ModelJsonReader, RefusesUnclampedKnotVector) {
    Json j = valid_model();
    broken_face(j)["knots"][1] = {0, 1, 2, 3};
    EXPECT_TRUE(refused_with(j, {"body 1 'dome' face 1 knots[1][1]", "clamped"}));
}

TEST(ModelJsonReader, RefusesEveryMissingFaceField) {
    for (const char* field : {"degree", "knots", "control_points"}) {
        Json j = valid_model();
        broken_face(j).erase(field);
        EXPECT_TRUE(refused_with(j, {std::string("body 1 'dome' face 1 ") + field + ": missing"}));
    }
}

TEST(ModelJsonReader, RefusesMissingBodyAndModelFields) {
    Json nameless = valid_model();
    nameless["bodies"][1].erase("name");
    EXPECT_TRUE(refused_with(nameless, {"part.json: body 1 name: missing"}));
    Json faceless = valid_model();
    faceless["bodies"][1].erase("faces");
    EXPECT_TRUE(refused_with(faceless, {"body 1 'dome' faces: missing"}));
    for (const char* field : {"format", "version", "units", "bodies"}) {
        Json j = valid_model();
        j.erase(field);
        EXPECT_TRUE(refused_with(j, {std::string("part.json: ") + field + ": missing"}));
    }
}

TEST(ModelJsonReader, RefusesNonNumbersWhereNumbersBelong) {
    Json text = valid_model();
    broken_face(text)["control_points"][0][1][2] = "1.0";
    EXPECT_TRUE(refused_with(text, {"body 1 'dome' face 1 control_points[0][1][2] (z)",
                                    "must be a number, not a string"}));
    Json flag = valid_model();
    broken_face(flag)["knots"][1][2] = true;
    EXPECT_TRUE(refused_with(flag, {"body 1 'dome' face 1 knots[1][2]", "not a boolean"}));
    Json null_weight = valid_model();
    broken_face(null_weight)["control_points"][2][0][3] = nullptr;
    EXPECT_TRUE(refused_with(null_weight, {"control_points[2][0][3] (w)", "not null"}));
    Json degree = valid_model();
    broken_face(degree)["degree"][0] = 2.5;
    EXPECT_TRUE(
        refused_with(degree, {"body 1 'dome' face 1 degree[0]", "2.5 is not a whole number"}));
}

TEST(ModelJsonReader, RefusesNaNAndInfinity) {
    // JSON has no NaN: a NaN written into the file is a syntax error with its position.
    std::string nan_text = valid_model().dump();
    nan_text.replace(nan_text.find("0.7071067811865476"), 18, "NaN");
    EXPECT_TRUE(refused_with(nan_text, {"part.json: not valid JSON", "line 1, column"}));
    // A literal beyond the range of a double (it would read as infinity).
    std::string huge_text = valid_model().dump(2);
    huge_text.replace(huge_text.find("0.7071067811865476"), 18, "1e999");
    const std::size_t at = huge_text.find("1e999");
    const auto line =
        1 + std::count(huge_text.begin(), huge_text.begin() + static_cast<long>(at), '\n');
    EXPECT_TRUE(refused_with(huge_text, {"part.json: line " + std::to_string(line) + ", column",
                                         "1e999", "not a finite number"}));
}

TEST(ModelJsonReader, RefusesTruncatedFileNamingThePosition) {
    const std::string text = valid_model().dump(2);
    EXPECT_TRUE(
        refused_with(text.substr(0, text.size() / 2),
                     {"part.json: not valid JSON (the file is truncated)", "line ", "column"}));
}

TEST(ModelJsonReader, RefusesEmptyFileAndEmptyModel) {
    EXPECT_TRUE(refused_with(std::string(" \n"), {"part.json: the file is empty"}));
    Json no_bodies = valid_model();
    no_bodies["bodies"] = Json::array();
    EXPECT_TRUE(refused_with(no_bodies, {"part.json: bodies: is empty"}));
    Json no_faces = valid_model();
    no_faces["bodies"][1]["faces"] = Json::array();
    EXPECT_TRUE(refused_with(no_faces, {"part.json: body 1 'dome' faces: is empty"}));
}

TEST(ModelJsonReader, RefusesWrongFormatVersionAndUnits) {
    Json format = valid_model();
    format["format"] = "lamina-layers";
    EXPECT_TRUE(refused_with(format, {"part.json: format:", "is not \"lamina-nurbs\""}));
    Json version = valid_model();
    version["version"] = 2;
    EXPECT_TRUE(refused_with(version, {"part.json: version: 2 is not supported"}));
    Json units = valid_model();
    units["units"] = "furlong";
    EXPECT_TRUE(refused_with(units, {"part.json: units: \"furlong\" is not one of"}));
    EXPECT_TRUE(refused_with(std::string("[1, 2]"), {"part.json: must be a JSON object"}));
}

TEST(ModelJsonReader, RefusesMalformedTrimLoops) {
    Json short_loop = valid_model();
    broken_face(short_loop)["trim"][0] = {{0, 0}, {1, 0}};
    EXPECT_TRUE(refused_with(
        short_loop, {"body 1 'dome' face 1 trim[0]", "2 points; a loop needs at least 3"}));
    Json text_point = valid_model();
    broken_face(text_point)["trim"][0][2][1] = "2";
    EXPECT_TRUE(
        refused_with(text_point, {"body 1 'dome' face 1 trim[0][2][1] (v)", "must be a number"}));
    Json three_d = valid_model();
    broken_face(three_d)["trim"][0][1] = {1, 0, 0};
    EXPECT_TRUE(refused_with(three_d, {"body 1 'dome' face 1 trim[0][1]", "must be [u, v]"}));
    Json closed_twice = valid_model();
    broken_face(closed_twice)["trim"][0].push_back({0, 0});
    EXPECT_TRUE(refused_with(closed_twice, {"body 1 'dome' face 1 trim[0]", "repeats the first"}));
    Json empty = valid_model();
    broken_face(empty)["trim"] = Json::array();
    EXPECT_TRUE(refused_with(empty, {"body 1 'dome' face 1 trim", "is empty"}));
}

TEST(ModelJsonReader, RefusesUnknownFieldsInsteadOfIgnoringATypo) {
    Json j = valid_model();
    broken_face(j)["revesed"] = true;
    EXPECT_TRUE(refused_with(j, {"body 1 'dome' face 1 revesed: unknown field in a face"}));
    Json top = valid_model();
    top["unit"] = "mm";
    EXPECT_TRUE(refused_with(top, {"part.json: unit: unknown field in the model"}));
}

TEST(ModelJsonReader, RefusesAFieldGivenTwiceInsteadOfPickingOne) {
    std::string text = valid_model().dump();
    text.replace(text.find("\"reversed\":false"), 16, "\"reversed\":false,\"reversed\":true");
    EXPECT_TRUE(
        refused_with(text, {"part.json: the field 'reversed' appears twice in one object"}));
}

TEST(ModelJsonReader, RefusesNonBooleanReversedAndDegreeZero) {
    Json reversed = valid_model();
    broken_face(reversed)["reversed"] = 1;
    EXPECT_TRUE(refused_with(reversed, {"body 1 'dome' face 1 reversed: must be true or false"}));
    Json degree = valid_model();
    broken_face(degree)["degree"] = {0, 1};
    EXPECT_TRUE(refused_with(degree, {"body 1 'dome' face 1 degree[0]: 0 must be between 1 and"}));
}

// The independently generated models of ../shared/models load with the
// structure MODELS.md describes.
TEST(ModelJsonReader, LoadsEverySharedModel) {
    const std::vector<std::pair<std::string, std::vector<std::size_t>>> expected = {
        {"box", {6}},     {"cone", {2}},  {"cylinder", {3}},      {"sphere", {1}},
        {"step", {6, 6}}, {"torus", {1}}, {"two_spheres", {1, 1}}};
    for (const auto& [name, faces_per_body] : expected) {
        const std::string path = std::string(LAMINA_SHARED_DIR) + "/models/" + name + ".json";
        std::ifstream in(path);
        ASSERT_TRUE(in) << path;
        std::stringstream text;
        text << in.rdbuf();
        const Model model = parse_model_json(text.str(), path);
        ASSERT_EQ(model.bodies.size(), faces_per_body.size()) << name;
        for (std::size_t b = 0; b < faces_per_body.size(); ++b)
            EXPECT_EQ(model.bodies[b].faces.size(), faces_per_body[b]) << name << " body " << b;
    }
}

}  // namespace
}  // namespace lamina
