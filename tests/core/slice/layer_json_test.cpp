// The lamina-layers file (FORMATS.md "Slice output"): what a script reading
// `lamina slice --contours` relies on — the documented header, regions with
// holes and the planar flag, touches with their side, exact round trips, and
// errors that name the JSON path of what is wrong.
#include "core/slice/layer_json.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace lamina {
namespace {

Layer sample_layer() {
    Layer layer;
    layer.z = 10.1;
    Region square;
    square.outer = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    square.holes = {{{2, 2}, {2, 4}, {4, 4}, {4, 2}}};
    square.planar = true;
    layer.regions.push_back(square);
    layer.touches.push_back({TouchType::point, MaterialSide::below, {{0.1, -0.2}}});
    layer.touches.push_back({TouchType::line, MaterialSide::above, {{-30, 0}, {30, 0}}});
    layer.touches.push_back({TouchType::curve, MaterialSide::above, {{1, 0}, {0, 1}, {-1, 0}, {0, -1}}});
    layer.warnings.push_back("body 'x' is not closed at z=10.1: open contour");
    return layer;
}

void expect_same(const Layer& a, const Layer& b) {
    EXPECT_EQ(a.z, b.z);
    ASSERT_EQ(a.regions.size(), b.regions.size());
    for (std::size_t i = 0; i < a.regions.size(); ++i) {
        EXPECT_EQ(a.regions[i].outer, b.regions[i].outer);
        EXPECT_EQ(a.regions[i].holes, b.regions[i].holes);
        EXPECT_EQ(a.regions[i].planar, b.regions[i].planar);
    }
    ASSERT_EQ(a.touches.size(), b.touches.size());
    for (std::size_t i = 0; i < a.touches.size(); ++i) {
        EXPECT_EQ(a.touches[i].type, b.touches[i].type);
        EXPECT_EQ(a.touches[i].side, b.touches[i].side);
        EXPECT_EQ(a.touches[i].points, b.touches[i].points);
    }
    EXPECT_EQ(a.warnings, b.warnings);
}

TEST(LayerJson, WritesTheDocumentedHeaderAndFields) {
    const nlohmann::json doc = nlohmann::json::parse(write_layers_json({sample_layer()}, 0.02));
    EXPECT_EQ(doc["format"], "lamina-layers");
    EXPECT_EQ(doc["version"], 1);
    EXPECT_EQ(doc["units"], "mm");
    EXPECT_EQ(doc["tolerance"], 0.02);
    const nlohmann::json& layer = doc["layers"][0];
    EXPECT_EQ(layer["z"], 10.1);
    EXPECT_EQ(layer["regions"][0]["outer"][1], nlohmann::json::array({10.0, 0.0}));
    EXPECT_EQ(layer["regions"][0]["holes"][0].size(), 4u);
    EXPECT_EQ(layer["regions"][0]["planar"], true);
    EXPECT_EQ(layer["touches"][0]["type"], "point");
    EXPECT_EQ(layer["touches"][0]["side"], "below");
    EXPECT_EQ(layer["touches"][1]["type"], "line");
    EXPECT_EQ(layer["touches"][1]["side"], "above");
    EXPECT_EQ(layer["touches"][1]["points"].size(), 2u);
    EXPECT_EQ(layer["touches"][2]["type"], "curve");
}

TEST(LayerJson, AnEmptyLayerIsStillListedWithEmptyArrays) {
    Layer empty;
    empty.z = 45.1;
    const nlohmann::json doc = nlohmann::json::parse(write_layers_json({empty}, 0.1));
    ASSERT_EQ(doc["layers"].size(), 1u);
    EXPECT_EQ(doc["layers"][0]["z"], 45.1);
    EXPECT_TRUE(doc["layers"][0]["regions"].is_array());
    EXPECT_TRUE(doc["layers"][0]["regions"].empty());
    EXPECT_TRUE(doc["layers"][0]["touches"].empty());
    EXPECT_FALSE(doc["layers"][0].contains("warnings"));
}

TEST(LayerJson, RoundTripGivesBackExactlyTheSameNumbers) {
    Layer layer = sample_layer();
    layer.regions[0].outer[2] = {0.1 + 0.2, 1.0 / 3.0};  // not exactly representable in short decimals
    Layer second;
    second.z = 0.30000000000000004;
    const LayersDocument back = parse_layers_document(write_layers_json({layer, second}, 0.005));
    EXPECT_EQ(back.tolerance, 0.005);
    ASSERT_EQ(back.layers.size(), 2u);
    expect_same(back.layers[0], layer);
    expect_same(back.layers[1], second);
}

TEST(LayerJson, OneLayerPerLineSoFilesStayReadable) {
    const std::string text = write_layers_json({sample_layer(), Layer{}, Layer{}}, 0.02);
    std::size_t lines = 0;
    for (char c : text) lines += c == '\n' ? 1 : 0;
    EXPECT_EQ(lines, 11u);  // "{", 4 header keys, "layers": [, 3 layers, "]", "}"
}

void expect_error(const std::string& text, const std::string& fragment) {
    try {
        parse_layers_json(text);
        FAIL() << "expected an InputError mentioning '" << fragment << "' for " << text;
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

TEST(LayerJson, ErrorsNameTheJsonPathOfWhatIsWrong) {
    const std::string head = R"({"format":"lamina-layers","version":1,"units":"mm","tolerance":0.02,"layers":)";
    expect_error("{", "not valid JSON");
    expect_error(R"({"format":"lamina-nurbs","version":1,"tolerance":0.02,"layers":[]})", "format");
    expect_error(R"({"format":"lamina-layers","version":2,"tolerance":0.02,"layers":[]})", "version 1");
    expect_error(R"({"format":"lamina-layers","version":1,"layers":[]})", "missing \"tolerance\"");
    expect_error(head + R"([{"regions":[],"touches":[]}]})", "layers[0]: missing \"z\"");
    expect_error(head + R"([{"z":1,"regions":[{"outer":[[0,0],[1,0],[1]]}],"touches":[]}]})",
                 "layers[0].regions[0].outer[2]: expected [x, y]");
    expect_error(head + R"([{"z":1,"regions":[{"outer":[[0,0],[1,0]]}],"touches":[]}]})",
                 "layers[0].regions[0].outer: a ring needs at least 3 points");
    expect_error(head + R"([{"z":1,"regions":[],"touches":[{"type":"dot","side":"below","points":[[0,0]]}]}]})",
                 "layers[0].touches[0].type: 'dot'");
    expect_error(head + R"([{"z":1,"regions":[],"touches":[{"type":"point","side":"left","points":[[0,0]]}]}]})",
                 "layers[0].touches[0].side: 'left'");
    expect_error(head + R"([{"z":1,"regions":[],"touches":[{"type":"line","side":"above","points":[[0,0]]}]}]})",
                 "layers[0].touches[0].points: a line touch has exactly 2 points");
    expect_error(head + R"([{"z":"high","regions":[],"touches":[]}]})", "layers[0].z: expected a number");
}

}  // namespace
}  // namespace lamina
