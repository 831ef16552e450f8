// The real slicer's layers of the example models, through PrintJob, as the
// daemon and `lamina slice -o` run them: the G-code is understood by the
// independent interpreter, obeys the framing rules, steps Z by the layer
// height, extrudes by the formula and only inside the exact solid's section
// grown by one line width.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <ostream>

#include "core/gcode/print_job.hpp"
#include "core/model/examples.hpp"
#include "core/slice/layer_slicer.hpp"
#include "core/slice/patch_index.hpp"
#include "tests/core/gcode/support/analytic_solids.hpp"
#include "tests/core/gcode/support/gcode_interpreter.hpp"
#include "tests/core/gcode/support/test_profiles.hpp"

namespace lamina {
namespace {

using testing::Solid;

struct ExampleCase {
    std::string model;
    Solid solid;
    std::string printer;  // the two shipped printers take turns
    std::string material;
};

// How GoogleTest (and so CTest's test list) shows a case.
void PrintTo(const ExampleCase& c, std::ostream* os) { *os << c.model << " " << c.printer << " " << c.material; }

class PrintJobFromSlicer : public ::testing::TestWithParam<ExampleCase> {};

TEST_P(PrintJobFromSlicer, GcodeIsValidAndExtrudesOnlyInsideTheSolid) {
    const PrintSettings settings =
        testing::shipped_settings(GetParam().printer, GetParam().material, {{"layer_height_mm", "0.3"}});
    SliceSettings slice;
    slice.layer_height_mm = settings.layer_height_mm;
    const Model model = example_model(GetParam().model);
    const PatchIndex index = PatchIndex::build(model, slice);
    const std::vector<double> heights = layer_heights(index.bounds(), slice);
    PrintJob job(settings, index.bounds());
    std::vector<std::string> lines = job.start_gcode();
    LayerSlicer slicer(index, slice);
    for (double z : heights) {
        auto out = job.push_layer(slicer.slice(z));
        lines.insert(lines.end(), out.begin(), out.end());
    }
    auto out = job.finish();
    lines.insert(lines.end(), out.begin(), out.end());

    const testing::Program program = testing::interpret(lines);
    ASSERT_TRUE(program.errors.empty()) << program.errors.front();
    EXPECT_EQ(program.layer_count, static_cast<int>(heights.size()));
    const Box3 b = index.bounds();
    const Vec2 offset{settings.bed_x_mm / 2 - (b.min.x + b.max.x) / 2, settings.bed_y_mm / 2 - (b.min.y + b.max.y) / 2};
    const double d = settings.filament_diameter_mm;
    const double per_mm = settings.line_width_mm * settings.layer_height_mm / (std::numbers::pi * d * d / 4) * settings.flow;
    std::size_t extruding = 0;
    for (const testing::Move& m : program.moves) {
        const double length = distance(m.from.xy(), m.to.xy());
        if (m.e_delta <= 0 || length == 0) continue;
        ++extruding;
        ASSERT_NEAR(m.to.z, (m.layer + 1) * settings.layer_height_mm, 1e-9) << "line " << m.line;
        ASSERT_NEAR(m.e_delta, length * per_mm, 0.01 * length * per_mm + 2e-5) << "line " << m.line;
        if (m.type == "SKIRT") continue;
        const double z = heights[static_cast<std::size_t>(m.layer)];
        for (Vec2 p : {m.from.xy() - offset, m.to.xy() - offset}) {
            ASSERT_LE(testing::signed_distance(GetParam().solid, z, p), settings.line_width_mm + 0.05)
                << GetParam().model << " line " << m.line << " layer " << m.layer;
        }
    }
    EXPECT_GT(extruding, 100u);
}

INSTANTIATE_TEST_SUITE_P(ExampleModels, PrintJobFromSlicer,
                         ::testing::Values(ExampleCase{"sphere", Solid::sphere, "generic-i3", "pla"},
                                           ExampleCase{"box", Solid::box, "ender3", "petg"},
                                           ExampleCase{"torus", Solid::torus, "generic-i3", "pla"},
                                           ExampleCase{"cone", Solid::cone, "ender3", "petg"},
                                           ExampleCase{"cylinder", Solid::cylinder, "generic-i3", "petg"},
                                           ExampleCase{"stepped", Solid::stepped, "ender3", "pla"},
                                           ExampleCase{"two_spheres", Solid::two_spheres, "ender3", "pla"},
                                           ExampleCase{"hollow_sphere", Solid::hollow_sphere, "generic-i3", "petg"}),
                         [](const ::testing::TestParamInfo<ExampleCase>& param_info) { return param_info.param.model; });

}  // namespace
}  // namespace lamina
