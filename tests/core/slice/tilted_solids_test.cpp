// The slicer on solids in tilted placements (tilted_solids.hpp), against their
// exact sections: every special height of each solid (touches, pinches, a
// cap's chord vanishing, a corner or a parametric pole in the plane) exactly,
// 1e-3 mm below and above, and ordinary heights, at τ = 0.02 and for a few
// of the hardest at τ = 0.005. Each layer must have the exact number of
// regions and holes, the touch features (type, side, position within τ),
// symmetric Hausdorff distance ≤ τ, area within the τ-band, outer rings
// counter-clockwise and holes clockwise (compare_layer of section_metrics).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>

#include "core/slice/layer_slicer.hpp"
#include "core/slice/patch_index.hpp"
#include "tests/core/slice/support/case_text.hpp"
#include "tests/core/slice/support/section_metrics.hpp"
#include "tests/core/slice/support/tilted_solids.hpp"

namespace lamina::testing {
namespace {

constexpr double kLayerHeight = 0.2;
constexpr double kNear = 1e-3;

struct TiltedCase {
    TiltedKind solid;
    double z = 0;
    std::string what;  // which height this is
    double tolerance = 0.02;
};

std::string case_name(const ::testing::TestParamInfo<TiltedCase>& info) {
    return tilted_name(info.param.solid) + "_z" + name_number(info.param.z) + "_tol" +
           name_number(info.param.tolerance);
}

void PrintTo(const TiltedCase& c, std::ostream* os) {
    *os << tilted_name(c.solid) << " z=" << c.z << " (" << c.what << ") tau=" << c.tolerance;
}

const PatchIndex& index_for(TiltedKind solid, double tolerance) {
    static std::map<std::pair<int, double>, std::unique_ptr<PatchIndex>> cache;
    auto& slot = cache[{static_cast<int>(solid), tolerance}];
    if (!slot)
        slot = std::make_unique<PatchIndex>(
            PatchIndex::build(tilted_model(solid), SliceSettings{tolerance, kLayerHeight}));
    return *slot;
}

void expect_exact(const TiltedCase& c) {
    const Layer layer = slice_layer(index_for(c.solid, c.tolerance), c.z, SliceSettings{c.tolerance, kLayerHeight});
    const ExactSection exact = tilted_section(c.solid, c.z);
    const std::vector<std::string> problems = compare_layer(layer, exact, c.tolerance);
    if (std::getenv("LAMINA_SHOW_LAYERS") != nullptr)
        std::printf("  expected: %s\n  got:      %s\n", describe(exact, c.tolerance).c_str(), describe(layer).c_str());
    if (problems.empty()) return;
    std::string message = tilted_name(c.solid) + " z=" + number_text(c.z, "%.9g") + " (" + c.what + "), τ=" + number_text(c.tolerance) + ":";
    for (const std::string& p : problems) message += "\n  - " + p;
    message += "\n  expected: " + describe(exact, c.tolerance) + "\n  got:      " + describe(layer);
    ADD_FAILURE() << message;
}

class TiltedSolids : public ::testing::TestWithParam<TiltedCase> {};

TEST_P(TiltedSolids, LayerMatchesTheExactSection) { expect_exact(GetParam()); }

std::vector<TiltedCase> coarse_cases() {
    constexpr double kTolerance = 0.02;
    std::vector<TiltedCase> out;
    for (TiltedKind solid : all_tilted_solids()) {
        for (const SpecialHeight& h : tilted_special_heights(solid)) {
            out.push_back({solid, h.z, h.what, kTolerance});
            if (!h.nearby) continue;
            out.push_back({solid, h.z - kNear, "1e-3 below: " + h.what, kTolerance});
            out.push_back({solid, h.z + kNear, "1e-3 above: " + h.what, kTolerance});
        }
        for (double z : tilted_ordinary_heights(solid)) out.push_back({solid, z, "ordinary height", kTolerance});
    }
    return out;
}

// τ = 0.005 at the hardest heights: point touches on a rim, the pinches, the
// line touch of the cone and the thin layers just inside them.
std::vector<TiltedCase> fine_cases() {
    constexpr double kTolerance = 0.005;
    std::vector<TiltedCase> out;
    auto add = [&](TiltedKind solid, std::size_t special, double dz) {
        const SpecialHeight h = tilted_special_heights(solid).at(special);
        out.push_back({solid, h.z + dz, (dz == 0 ? "" : dz < 0 ? "1e-3 below: " : "1e-3 above: ") + h.what, kTolerance});
    };
    add(TiltedKind::cylinder_tilted, 0, 0);
    add(TiltedKind::cylinder_tilted, 0, kNear);
    add(TiltedKind::cylinder_tilted, 3, 0);
    add(TiltedKind::torus_upright, 2, 0);
    add(TiltedKind::torus_upright, 2, -kNear);
    add(TiltedKind::torus_upright, 3, -kNear);
    add(TiltedKind::torus_tilted, 1, 0);
    add(TiltedKind::cone_on_side, 0, 0);
    add(TiltedKind::cone_on_side, 0, kNear);
    add(TiltedKind::sphere_tilted, 0, kNear);
    add(TiltedKind::box_on_edge, 0, kNear);
    add(TiltedKind::box_on_vertex, 0, kNear);
    add(TiltedKind::box_on_vertex, 7, 0);
    return out;
}

INSTANTIATE_TEST_SUITE_P(Tolerance002, TiltedSolids, ::testing::ValuesIn(coarse_cases()), case_name);
INSTANTIATE_TEST_SUITE_P(Tolerance0005, TiltedSolids, ::testing::ValuesIn(fine_cases()), case_name);

}  // namespace
}  // namespace lamina::testing
