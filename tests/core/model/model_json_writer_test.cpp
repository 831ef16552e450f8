// Specification of the `lamina-nurbs` writer: what it writes parses back
// bit-identical (awkward doubles, −0.0, trims, names that need escaping), the
// shared models survive parse → write → parse unchanged, the layout puts one
// control-point row on a line, and values it cannot write are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/error.hpp"
#include "core/model/model_json.hpp"
#include "tests/core/model/support/model_compare.hpp"

namespace lamina {
namespace {

// A model whose numbers have no short decimal form, or are easy to lose.
Model awkward_model() {
    NurbsSurface s;
    s.degree_u = 2;
    s.degree_v = 1;
    s.knots_u = {0, 0, 0, 1.0 / 3, 1, 1, 1};
    s.knots_v = {-0.0, -0.0, 0.1, 0.1};
    s.rows = 4;
    s.cols = 2;
    const double values[] = {0.1,   1.0 / 3,          -0.0,     5e-324,
                             1e300, std::numbers::pi, -2.5e-10, 123456789.123456789};
    for (int k = 0; k < 8; ++k) {
        const double a = values[k];
        const double b = values[(k + 3) % 8];
        s.control_points.push_back({{a, b, -a}, std::nextafter(1.0, 2.0) * (k + 1) / 7});
    }
    Face face{s,
              {{{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.1}, {1.0 / 3, 0.05}},
               {{0.2, 0.01}, {0.3, 0.02}, {0.25, 0.03}}},
              true};
    Model model;
    model.bodies.push_back({"a \"quoted\" name \\ with ü", {face, face}});
    model.bodies.push_back({"second", {face}});
    return model;
}

std::string read_shared(const std::string& name) {
    std::ifstream in(std::string(LAMINA_SHARED_DIR) + "/models/" + name + ".json");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST(ModelJsonWriter, RoundTripIsBitIdentical) {
    const Model original = awkward_model();
    const Model again = parse_model_json(write_model_json(original), "written");
    EXPECT_EQ(test::first_difference(original, again), "");
}

TEST(ModelJsonWriter, KeepsNegativeZeroNegative) {
    const Model again = parse_model_json(write_model_json(awkward_model()), "written");
    EXPECT_TRUE(std::signbit(again.bodies[0].faces[0].surface.knots_v[0]));
    EXPECT_TRUE(std::signbit(again.bodies[0].faces[0].surface.cp(1, 0).point.x));
}

TEST(ModelJsonWriter, WritingTwiceGivesTheSameText) {
    const std::string once = write_model_json(awkward_model());
    EXPECT_EQ(write_model_json(parse_model_json(once, "written")), once);
}

TEST(ModelJsonWriter, EverySharedModelSurvivesParseWriteParse) {
    int files = 0;
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(LAMINA_SHARED_DIR) + "/models")) {
        if (entry.path().extension() != ".json") continue;
        const std::string name = entry.path().stem().string();
        const Model first = parse_model_json(read_shared(name), name);
        const Model second = parse_model_json(write_model_json(first), name);
        EXPECT_EQ(test::first_difference(first, second), "") << name;
        ++files;
    }
    EXPECT_GE(files, 7) << "box, cone, cylinder, sphere, step, torus, two_spheres at least";
}

TEST(ModelJsonWriter, PutsOneControlPointRowOnALine) {
    const Model model = parse_model_json(read_shared("sphere"), "sphere");
    const std::string text = write_model_json(model);
    std::istringstream lines(text);
    int row_lines = 0;
    for (std::string line; std::getline(lines, line);) {
        if (line.find("[[") != std::string::npos && line.find("knots") == std::string::npos) {
            ++row_lines;
            EXPECT_EQ(std::count(line.begin(), line.end(), ']'), 9 + 1) << line;
        }
    }
    EXPECT_EQ(row_lines, model.bodies[0].faces[0].surface.rows);
}

TEST(ModelJsonWriter, RefusesNaNAndInfinityNamingTheFace) {
    Model model = awkward_model();
    model.bodies[1].faces[0].surface.cp(2, 1).weight = std::numeric_limits<double>::quiet_NaN();
    try {
        write_model_json(model);
        FAIL() << "a NaN weight was written";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("body 1 'second' face 0 control point w"),
                  std::string::npos)
            << e.what();
    }
    model = awkward_model();
    model.bodies[0].faces[1].surface.knots_u[3] = std::numeric_limits<double>::infinity();
    EXPECT_THROW(write_model_json(model), InputError);
}

}  // namespace
}  // namespace lamina
