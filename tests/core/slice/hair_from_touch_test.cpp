// The plane a hair (1e-7 to 1e-5 mm) inside a touch: the section is a region
// or hole far smaller than a cell, seen by no grid point of the sampler, and
// the layer must still be the exact one within τ — the touch feature (or the
// tiny region), never nothing, never a filled disc. Against the exact sections
// of exact_sections.hpp (solids upright) and tilted_solids.hpp (poles off the
// vertical). The heights of special_cases_test (exactly at a touch, 1e-3 away)
// never came this close: at 1e-7 above the bed the torus lying flat had its
// whole disc r = 20 filled (its inner loop counter-clockwise), the tilted
// sphere and torus lost their point touches at 1e-7 (τ = 0.02) and 1e-5
// (τ = 0.1), and the hollow sphere the touches of its void's poles.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <map>
#include <memory>

#include "core/slice/layer_slicer.hpp"
#include "core/slice/patch_index.hpp"
#include "tests/core/slice/support/case_text.hpp"
#include "tests/core/slice/support/section_metrics.hpp"
#include "tests/core/slice/support/test_solids.hpp"
#include "tests/core/slice/support/tilted_solids.hpp"

namespace lamina::testing {
namespace {

constexpr double kLayerHeight = 0.2;

struct HairCase {
    std::string solid;
    double z = 0;
    double tolerance = 0.02;
};

Model model_of(const std::string& solid) {
    for (SolidKind k : all_solids())
        if (solid_name(k) == solid) return solid_model(k);
    for (TiltedKind k : all_tilted_solids())
        if (tilted_name(k) == solid) return tilted_model(k);
    throw std::invalid_argument("no solid " + solid);
}

ExactSection section_of(const std::string& solid, double z) {
    for (SolidKind k : all_solids())
        if (solid_name(k) == solid) return exact_section(k, z);
    for (TiltedKind k : all_tilted_solids())
        if (tilted_name(k) == solid) return tilted_section(k, z);
    throw std::invalid_argument("no solid " + solid);
}

const PatchIndex& index_for(const std::string& solid, double tolerance) {
    static std::map<std::pair<std::string, double>, std::unique_ptr<PatchIndex>> cache;
    auto& slot = cache[{solid, tolerance}];
    if (!slot) slot = std::make_unique<PatchIndex>(PatchIndex::build(model_of(solid), SliceSettings{tolerance, kLayerHeight}));
    return *slot;
}

void expect_exact(const HairCase& c) {
    const Layer layer = slice_layer(index_for(c.solid, c.tolerance), c.z, SliceSettings{c.tolerance, kLayerHeight});
    const std::vector<std::string> problems = compare_layer(layer, section_of(c.solid, c.z), c.tolerance);
    std::string message;
    for (const std::string& p : problems) message += "\n  - " + p;
    EXPECT_TRUE(problems.empty()) << c.solid << " z=" << number_text(c.z, "%.10g") << " τ=" << c.tolerance << ":" << message;
}

double lowest(TiltedKind k) { return tilted_special_heights(k).front().z; }
double highest(TiltedKind k) { return tilted_special_heights(k).back().z; }

TEST(HairFromTouch, TorusLyingFlatJustAboveTheBedIsAThinAnnulusNotADisc) {
    // material_side's probe a step τ off a nearly horizontal crossing landed
    // on the bottom circle (the patch border), whose normal says nothing.
    for (double z : {1e-7, 1e-6}) expect_exact({"torus", z, 0.02});
    expect_exact({"torus", 1e-7, 0.1});
}

TEST(HairFromTouch, TorusLyingFlatJustBelowItsTopIsAThinAnnulusNotADisc) {
    for (double z : {10 - 1e-7, 10 - 1e-6}) expect_exact({"torus", z, 0.02});
}

TEST(HairFromTouch, TiltedSphereKeepsItsPointTouchesJustInside) {
    // tangent_points kept only extrema within 1e-9 of the plane: one 1e-7
    // through it, between grid points, left every cell WEAK and no touch.
    const TiltedKind k = TiltedKind::sphere_tilted;
    expect_exact({"sphere_tilted", lowest(k) + 1e-7, 0.02});
    expect_exact({"sphere_tilted", highest(k) - 1e-7, 0.02});
    expect_exact({"sphere_tilted", lowest(k) + 1e-5, 0.1});
    expect_exact({"sphere_tilted", highest(k) - 1e-5, 0.1});
}

TEST(HairFromTouch, TiltedTorusKeepsItsPointTouchesJustInside) {
    const TiltedKind k = TiltedKind::torus_tilted;
    expect_exact({"torus_tilted", lowest(k) + 1e-7, 0.02});
    expect_exact({"torus_tilted", highest(k) - 1e-7, 0.02});
    expect_exact({"torus_tilted", lowest(k) + 1e-5, 0.1});
}

TEST(HairFromTouch, UprightSolidsKeepTheirPointTouchesJustInside) {
    expect_exact({"sphere", 1e-7, 0.02});
    expect_exact({"sphere", 40 - 1e-7, 0.02});
    expect_exact({"hollow_sphere", 40 - 1e-7, 0.02});
}

TEST(HairFromTouch, VoidPolesOfAHollowSphereKeepTheirPointTouchesJustInside) {
    // The void's hole, r = 1.7e-3, is bridged by the union as thinner than
    // τ/10; its contour was a crossing to the cells, so no touch replaced it.
    expect_exact({"hollow_sphere", 5 + 1e-7, 0.02});
    expect_exact({"hollow_sphere", 35 - 1e-7, 0.02});
}

// 1e-7 below the cone's apex its section, a disc r = 7e-8, is dropped by the
// union, and the apex's four cells (the apex is a grid corner) are STRONG with
// no WEAK cell around — all the cone within τ of the plane lies in them — and
// samples strictly on both sides (the apex 1e-7 above, the rest below). They
// were taken for a perpendicular wall and no point touch was reported; the
// speck's loop in them makes them a touch.
TEST(HairFromTouch, ConeApexKeepsItsPointTouchJustInside) { expect_exact({"cone", 30 - 1e-7, 0.02}); }

}  // namespace
}  // namespace lamina::testing
