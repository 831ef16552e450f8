// The special cases of the seed paper as a specification (issue 3): every
// test solid sliced exactly at each of its touch heights, 1 µm (1e-3 mm) below
// and above them, and at ordinary heights, at τ = 0.1, 0.02 and 0.005 mm, each
// layer compared with the exact analytic section (exact_sections.hpp): the
// number of regions and of holes in each, the touch features (type, side,
// position within τ), the planar flag, symmetric Hausdorff distance ≤ τ, area
// within the τ-band, outer rings counter-clockwise and holes clockwise; and,
// for the solid rotated about z and translated, the same answers.
//
// Three instantiations keep the run time in hand: Tolerances (τ 0.1 and 0.02),
// FineTolerance (τ 0.005: the touch heights of the curved solids, their thin
// side, and one ordinary height each) and Moved (τ 0.02; planar cases at 0.1).
// Layers on or next to a large planar face cost area/τ² and run at τ = 0.1
// (one small planar face also at 0.02).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <tuple>

#include "core/slice/layer_slicer.hpp"
#include "core/slice/patch_index.hpp"
#include "tests/core/slice/support/case_text.hpp"
#include "tests/core/slice/support/exact_sections.hpp"
#include "tests/core/slice/support/section_metrics.hpp"
#include "tests/core/slice/support/test_solids.hpp"

namespace lamina::testing {
namespace {

constexpr double kLayerHeight = 0.2;
constexpr double kNear = 1e-3;  // "just below / just above" a special height
const Placement kMoved{0.6, {7.25, -3.5, 2.75}};

enum class HeightKind { exact, below, above, ordinary };

struct SliceCase {
    SolidKind solid;
    double z = 0;  // in the solid's own frame
    HeightKind kind = HeightKind::ordinary;
    double tolerance = 0.02;
    bool moved = false;
};

const char* kind_name(HeightKind k) {
    switch (k) {
        case HeightKind::exact: return "exactly at a special height";
        case HeightKind::below: return "1e-3 below a special height";
        case HeightKind::above: return "1e-3 above a special height";
        case HeightKind::ordinary: return "at an ordinary height";
    }
    return "";
}

std::string case_name(const ::testing::TestParamInfo<SliceCase>& info) {
    const SliceCase& c = info.param;
    static const char* kinds[] = {"exact", "below", "above", "ordinary"};
    return solid_name(c.solid) + "_z" + name_number(c.z) + "_" + kinds[static_cast<int>(c.kind)] + "_tol" +
           name_number(c.tolerance) + (c.moved ? "_moved" : "");
}

void PrintTo(const SliceCase& c, std::ostream* os) {
    *os << solid_name(c.solid) << " z=" << c.z << " tau=" << c.tolerance << (c.moved ? " moved" : "");
}

// Index builds are the expensive part: one per solid, placement and τ.
const PatchIndex& index_for(SolidKind solid, bool moved, double tolerance) {
    static std::map<std::tuple<int, bool, double>, std::unique_ptr<PatchIndex>> cache;
    auto& slot = cache[{static_cast<int>(solid), moved, tolerance}];
    if (!slot) {
        const Model model = solid_model(solid, moved ? kMoved : Placement{});
        slot = std::make_unique<PatchIndex>(PatchIndex::build(model, SliceSettings{tolerance, kLayerHeight}));
    }
    return *slot;
}

Layer slice(SolidKind solid, bool moved, double z, double tolerance) {
    return slice_layer(index_for(solid, moved, tolerance), z, SliceSettings{tolerance, kLayerHeight});
}

class SpecialCases : public ::testing::TestWithParam<SliceCase> {};

TEST_P(SpecialCases, LayerMatchesTheExactSection) {
    const SliceCase& c = GetParam();
    const Placement placement = c.moved ? kMoved : Placement{};
    const double z = c.z + placement.offset.z;
    const Layer layer = slice(c.solid, c.moved, z, c.tolerance);
    const ExactSection exact = exact_section(c.solid, z, placement);
    const std::vector<std::string> problems = compare_layer(layer, exact, c.tolerance);
    if (std::getenv("LAMINA_SHOW_LAYERS") != nullptr)  // for a person checking the checker
        std::printf("  expected: %s\n  got:      %s\n", describe(exact, c.tolerance).c_str(), describe(layer).c_str());
    if (problems.empty()) return;
    std::string message = solid_name(c.solid) + " " + placement.describe() + ", z=" + number_text(z, "%.9g") + " (" +
                          kind_name(c.kind) + "), τ=" + number_text(c.tolerance) + ":";
    for (const std::string& p : problems) message += "\n  - " + p;
    message += "\n  expected: " + describe(exact, c.tolerance) + "\n  got:      " + describe(layer);
    ADD_FAILURE() << message;
}

// Metamorphic: the moved solid's layer has the same topology and area as the
// solid's layer in place (independently of the oracle).
TEST_P(SpecialCases, MovedSolidGivesTheSameAnswerAsInPlace) {
    const SliceCase& c = GetParam();
    if (!c.moved) GTEST_SKIP() << "only for the moved solids";
    const Layer moved = slice(c.solid, true, c.z + kMoved.offset.z, c.tolerance);
    const Layer here = slice(c.solid, false, c.z, c.tolerance);
    const std::string where = solid_name(c.solid) + " z=" + number_text(c.z, "%.9g") + " τ=" + number_text(c.tolerance) +
                              ", in place vs " + kMoved.describe() + ": ";
    auto holes = [](const Layer& l) {
        std::vector<std::size_t> out;
        for (const Region& r : l.regions) out.push_back(r.holes.size());
        std::sort(out.begin(), out.end());
        return out;
    };
    auto touches = [](const Layer& l) {
        std::vector<std::pair<int, int>> out;
        for (const Touch& t : l.touches) out.push_back({static_cast<int>(t.type), static_cast<int>(t.side)});
        std::sort(out.begin(), out.end());
        return out;
    };
    EXPECT_EQ(here.regions.size(), moved.regions.size())
        << where << "region counts differ\n  in place: " << describe(here) << "\n  moved:    " << describe(moved);
    EXPECT_EQ(holes(here), holes(moved)) << where << "holes per region differ";
    EXPECT_EQ(touches(here), touches(moved))
        << where << "touch features differ\n  in place: " << describe(here) << "\n  moved:    " << describe(moved);
    double area_here = 0, area_moved = 0, perimeter = 0;
    for (const Region& r : here.regions) {
        area_here += region_area(r);
        for (std::size_t k = 0; k < r.outer.size(); ++k) perimeter += distance(r.outer[k], r.outer[(k + 1) % r.outer.size()]);
        for (const Ring& h : r.holes)
            for (std::size_t k = 0; k < h.size(); ++k) perimeter += distance(h[k], h[(k + 1) % h.size()]);
    }
    for (const Region& r : moved.regions) area_moved += region_area(r);
    EXPECT_LE(std::abs(area_here - area_moved), perimeter * 2 * c.tolerance + 1e-9)
        << where << "areas " << area_here << " and " << area_moved << " differ by more than the τ-band";
}

// ---- the cases -------------------------------------------------------------

bool near_planar(SolidKind solid, double z) {
    return is_planar_height(solid, z) || is_planar_height(solid, z - kNear) || is_planar_height(solid, z + kNear);
}

// The side of a special height that has material (where a thin region or hole is).
bool has_material(SolidKind solid, double z) { return !exact_section(solid, z).regions.empty(); }

std::vector<SliceCase> heights_for(SolidKind solid, double tolerance, bool moved) {
    std::vector<SliceCase> out;
    for (double t : special_heights(solid)) {
        const bool planar = is_planar_height(solid, t);
        const bool small_planar_face = solid == SolidKind::stepped_one_body && t == 20;
        if (planar && tolerance < 0.1 && !(small_planar_face && tolerance >= 0.02 && !moved)) continue;
        out.push_back({solid, t, HeightKind::exact, tolerance, moved});
        for (auto [dz, kind] : {std::pair{-kNear, HeightKind::below}, std::pair{kNear, HeightKind::above}}) {
            if (moved && !has_material(solid, t + dz)) continue;  // the moved set keeps the thin side
            out.push_back({solid, t + dz, kind, tolerance, moved});
        }
    }
    const std::vector<double> ordinary = ordinary_heights(solid);
    for (std::size_t k = 0; k < (moved ? 1 : ordinary.size()); ++k)
        out.push_back({solid, ordinary[k], HeightKind::ordinary, tolerance, moved});
    return out;
}

std::vector<SliceCase> tolerance_cases() {
    std::vector<SliceCase> out;
    for (SolidKind solid : all_solids())
        for (double tolerance : {0.1, 0.02})
            for (const SliceCase& c : heights_for(solid, tolerance, false)) out.push_back(c);
    return out;
}

// τ = 0.005: the curved solids' touch heights and their thin side (a touch
// layer at a line or curve touch samples a band of area ~ length·√(8rτ), so
// those only exactly at the touch), and one ordinary height of every solid.
std::vector<SliceCase> fine_cases() {
    constexpr double kFine = 0.005;
    std::vector<SliceCase> out;
    for (SolidKind solid : all_solids()) {
        const bool band_touch = solid == SolidKind::torus || solid == SolidKind::cylinder;
        for (double t : special_heights(solid)) {
            if (near_planar(solid, t)) continue;
            out.push_back({solid, t, HeightKind::exact, kFine, false});
            if (band_touch) continue;
            for (auto [dz, kind] : {std::pair{-kNear, HeightKind::below}, std::pair{kNear, HeightKind::above}})
                if (has_material(solid, t + dz)) out.push_back({solid, t + dz, kind, kFine, false});
        }
        out.push_back({solid, ordinary_heights(solid).front(), HeightKind::ordinary, kFine, false});
    }
    return out;
}

std::vector<SliceCase> moved_cases() {
    std::vector<SliceCase> out;
    for (SolidKind solid : all_solids()) {
        for (const SliceCase& c : heights_for(solid, 0.02, true)) out.push_back(c);
        for (double t : special_heights(solid))
            if (is_planar_height(solid, t)) out.push_back({solid, t, HeightKind::exact, 0.1, true});
    }
    return out;
}

INSTANTIATE_TEST_SUITE_P(Tolerances, SpecialCases, ::testing::ValuesIn(tolerance_cases()), case_name);
INSTANTIATE_TEST_SUITE_P(FineTolerance, SpecialCases, ::testing::ValuesIn(fine_cases()), case_name);
INSTANTIATE_TEST_SUITE_P(Moved, SpecialCases, ::testing::ValuesIn(moved_cases()), case_name);

}  // namespace
}  // namespace lamina::testing
