// The per-layer SVG picture: a person debugging a layer opens it in a
// browser, so it must be well-formed XML, show every region (holes open),
// label every touch feature with the side the material is on, give z and τ
// in its title, frame the geometry, and draw the named cells with a legend.
#include "core/slice/layer_svg.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <vector>

namespace lamina {
namespace {

// A small well-formedness check: every tag closes in order, attributes are
// quoted, text holds no raw '<' or unescaped '&'.
std::string xml_problem(const std::string& svg) {
    std::vector<std::string> open;
    std::size_t i = svg.rfind("?>", 100);
    i = i == std::string::npos ? 0 : i + 2;
    while (i < svg.size()) {
        const std::size_t lt = svg.find('<', i);
        const std::string text = svg.substr(i, (lt == std::string::npos ? svg.size() : lt) - i);
        for (std::size_t a = text.find('&'); a != std::string::npos; a = text.find('&', a + 1))
            if (!std::regex_search(text.substr(a, 8), std::regex("^&(amp|lt|gt|quot|apos);")))
                return "unescaped & in text near '" + text.substr(a, 20) + "'";
        if (lt == std::string::npos) break;
        const std::size_t gt = svg.find('>', lt);
        if (gt == std::string::npos) return "unterminated tag";
        const std::string tag = svg.substr(lt + 1, gt - lt - 1);
        if (tag.find('<') != std::string::npos) return "'<' inside a tag: " + tag;
        if (tag[0] == '/') {
            const std::string name = tag.substr(1);
            if (open.empty() || open.back() != name) return "closing </" + name + "> does not match";
            open.pop_back();
        } else {
            const std::string name = tag.substr(0, tag.find_first_of(" \n/"));
            const std::regex attribute(R"re(\s+[a-zA-Z_:][-a-zA-Z0-9_:.]*="[^"]*")re");
            std::string rest = tag.substr(name.size());
            if (!rest.empty() && rest.back() == '/') rest.pop_back();
            if (!std::regex_replace(rest, attribute, "").empty()) return "badly formed attributes in <" + tag + ">";
            if (tag.back() != '/') open.push_back(name);
        }
        i = gt + 1;
    }
    return open.empty() ? std::string() : "unclosed <" + open.back() + ">";
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

Layer annulus_with_touches() {
    Layer layer;
    layer.z = 12.5;
    Region ring;
    ring.outer = {{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};
    ring.holes = {{{-5, -5}, {-5, 5}, {5, 5}, {5, -5}}};
    Region planar;
    planar.outer = {{20, 0}, {30, 0}, {30, 5}, {20, 5}};
    planar.planar = true;
    layer.regions = {ring, planar};
    layer.touches.push_back({TouchType::point, MaterialSide::below, {{0, 0}}});
    layer.touches.push_back({TouchType::line, MaterialSide::above, {{-10, 20}, {10, 20}}});
    layer.touches.push_back({TouchType::curve, MaterialSide::above, {{40, 0}, {41, 1}, {40, 2}, {39, 1}}});
    return layer;
}

TEST(LayerSvg, IsWellFormedXml) {
    SvgOptions options;
    options.title = "a <model> & more";
    options.tolerance_mm = 0.02;
    const std::string svg = layer_to_svg(annulus_with_touches(), options);
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_EQ(xml_problem(svg), "");
    EXPECT_NE(svg.find("a &lt;model&gt; &amp; more"), std::string::npos);
}

TEST(LayerSvg, EveryRegionIsFilledWithItsHolesOpen) {
    const std::string svg = layer_to_svg(annulus_with_touches(), {});
    EXPECT_EQ(count(svg, "class=\"region"), 2u);
    EXPECT_EQ(count(svg, "data-holes=\"1\""), 1u);
    EXPECT_EQ(count(svg, "class=\"hole\""), 1u);
    EXPECT_EQ(count(svg, "class=\"outer\""), 2u);
    EXPECT_NE(svg.find("fill-rule=\"evenodd\""), std::string::npos);
    EXPECT_EQ(count(svg, "class=\"region planar\""), 1u);
    EXPECT_NE(svg.find("url(#planar-hatch)"), std::string::npos);
    // y is flipped: the hole's corner (−5, 5) is drawn at (−5, −5).
    EXPECT_NE(svg.find("M-5,5 L-5,-5 L5,-5 L5,5 Z"), std::string::npos);
}

TEST(LayerSvg, TouchesAreDrawnAndLabelledWithTheMaterialSide) {
    const std::string svg = layer_to_svg(annulus_with_touches(), {});
    EXPECT_NE(svg.find(">point touch (material below)</text>"), std::string::npos);
    EXPECT_NE(svg.find(">line touch (material above)</text>"), std::string::npos);
    EXPECT_NE(svg.find(">curve touch (material above)</text>"), std::string::npos);
    EXPECT_EQ(count(svg, "class=\"touch point below\""), 2u);  // ring marker and cross hairs
    EXPECT_EQ(count(svg, "<polyline class=\"touch line above\""), 1u);
    EXPECT_EQ(count(svg, "<polyline class=\"touch curve above\""), 1u);
}

TEST(LayerSvg, TitleGivesZAndTolerance) {
    SvgOptions options;
    options.title = "sphere.json";
    options.tolerance_mm = 0.005;
    const std::string svg = layer_to_svg(annulus_with_touches(), options);
    EXPECT_NE(svg.find("<title>sphere.json: z = 12.5 mm, \xCF\x84 = 0.005 mm</title>"), std::string::npos);
}

TEST(LayerSvg, ViewBoxFramesTheGeometry) {
    const std::string svg = layer_to_svg(annulus_with_touches(), {});
    std::smatch m;
    ASSERT_TRUE(std::regex_search(svg, m, std::regex(R"re(viewBox="([-0-9.]+) ([-0-9.]+) ([0-9.]+) ([0-9.]+)")re")));
    const double left = std::stod(m[1]), top = std::stod(m[2]), width = std::stod(m[3]), height = std::stod(m[4]);
    // Geometry spans x in [−10, 41], y in [−10, 20] (drawn at −y).
    EXPECT_LE(left, -10);
    EXPECT_GE(left + width, 41);
    EXPECT_LE(top, -20);
    EXPECT_GE(top + height, 10);
    EXPECT_LT(width, 51 * 3);  // scaled to the layer, not to a bed
}

TEST(LayerSvg, CellsAreColouredPerStateWithALegend) {
    SliceDiagnostics cells;
    cells.cell_size = 0.5;
    cells.origin = {-2, -2};
    for (int ix = 0; ix < 1000; ++ix) cells.cells.push_back({ix, 0, CellState::planar});  // one run
    cells.cells.push_back({0, 1, CellState::boundary});
    cells.cells.push_back({1, 1, CellState::weak_above});
    cells.cells.push_back({3, 1, CellState::weak_above});  // not adjacent: a second run
    const std::string svg = layer_to_svg(annulus_with_touches(), {}, &cells);
    EXPECT_EQ(xml_problem(svg), "");
    EXPECT_EQ(count(svg, "class=\"cell planar\""), 1u);
    EXPECT_EQ(count(svg, "class=\"cell weak_above\""), 2u);
    EXPECT_EQ(count(svg, "class=\"cell boundary\""), 1u);
    EXPECT_NE(svg.find("width=\"500\" height=\"0.5\""), std::string::npos);
    EXPECT_NE(svg.find("cell: planar (1000)"), std::string::npos);
    EXPECT_NE(svg.find("cell: weak_above (2)"), std::string::npos);
    EXPECT_NE(svg.find(std::string("fill=\"") + cell_colour(CellState::boundary) + "\""), std::string::npos);

    SvgOptions without;
    without.show_cells = false;
    EXPECT_EQ(count(layer_to_svg(annulus_with_touches(), without, &cells), "class=\"cell "), 0u);
}

TEST(LayerSvg, EveryCellStateHasItsOwnColour) {
    const CellState all[] = {CellState::empty, CellState::weak_below, CellState::weak_above,
                             CellState::strong, CellState::boundary, CellState::interior_boundary,
                             CellState::planar, CellState::repaired_exterior, CellState::exterior};
    for (CellState a : all)
        for (CellState b : all)
            if (a != b) {
                EXPECT_STRNE(cell_colour(a), cell_colour(b)) << to_string(a) << " vs " << to_string(b);
            }
}

TEST(LayerSvg, AnEmptyLayerStillGivesAPictureWithItsWarnings) {
    Layer empty;
    empty.z = 3;
    empty.warnings = {"body 'lid' is not closed at z=3: open contour"};
    const std::string svg = layer_to_svg(empty, {});
    EXPECT_EQ(xml_problem(svg), "");
    EXPECT_NE(svg.find("warning: body 'lid' is not closed at z=3: open contour"), std::string::npos);
    EXPECT_EQ(count(svg, "class=\"region"), 0u);
}

}  // namespace
}  // namespace lamina
