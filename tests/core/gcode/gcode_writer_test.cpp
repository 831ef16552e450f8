// The writer's moves, read back by the independent interpreter: E from the
// geometric formula, absolute and relative E, retraction and z-hop around
// long travels only.
#include "core/gcode/gcode_writer.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "tests/core/gcode/support/gcode_interpreter.hpp"

namespace lamina {
namespace {

PrintSettings writer_settings(bool relative_e) {
    PrintSettings s;
    s.relative_e = relative_e;
    s.line_width_mm = 0.5;
    s.filament_diameter_mm = 1.75;
    s.flow = 0.9;
    s.retract_length_mm = 1;
    s.retract_min_travel_mm = 2;
    return s;
}

testing::Program run(GcodeWriter& writer) { return testing::interpret(writer.take_lines()); }

TEST(GcodeWriter, FilamentIsLengthTimesWidthTimesHeightOverFilamentAreaTimesFlow) {
    for (bool relative : {false, true}) {
        GcodeWriter writer(writer_settings(relative), {100, 100});
        writer.set_e_mode();
        writer.move_to_z(0.3);
        writer.extrude({toolpath::PathRole::infill, {{0, 0}, {10, 0}, {10, 5}}, false}, 40, 0.3);
        testing::Program p = run(writer);
        ASSERT_TRUE(p.errors.empty());
        const double area = std::numbers::pi * 1.75 * 1.75 / 4;
        double e = 0;
        for (const testing::Move& m : p.moves) e += m.e_delta;
        EXPECT_NEAR(e, 15 * 0.5 * 0.3 / area * 0.9, 1e-4) << (relative ? "relative" : "absolute");
        EXPECT_EQ(p.moves.back().to.x, 110);  // the placement offset is applied
        EXPECT_EQ(p.moves.back().to.y, 105);
    }
}

TEST(GcodeWriter, LongTravelIsRetractedAndHoppedShortTravelIsNot) {
    PrintSettings s = writer_settings(false);
    s.z_hop_mm = 0.4;
    GcodeWriter writer(s, {50, 50});
    writer.set_e_mode();
    writer.move_to_z(0.2);
    writer.extrude({toolpath::PathRole::infill, {{0, 0}, {5, 0}}, false}, 40, 0.2);
    writer.extrude({toolpath::PathRole::infill, {{5, 1}, {0, 1}}, false}, 40, 0.2);    // 1 mm away
    writer.extrude({toolpath::PathRole::infill, {{0, 20}, {5, 20}}, false}, 40, 0.2);  // 19 mm away
    std::vector<std::string> lines = writer.take_lines();
    testing::Program p = testing::interpret(lines);
    int retracts = 0, hops = 0;
    for (const testing::Move& m : p.moves) {
        if (m.e_delta < 0) ++retracts;
        if (m.to.z > m.from.z + 1e-9 && m.from.z > 0.1) ++hops;
    }
    EXPECT_EQ(retracts, 2);  // the first travel from the origin and the 19 mm one
    EXPECT_EQ(hops, 2);
    for (const std::string& line : lines) EXPECT_EQ(line.find(".000"), std::string::npos) << line;
}

TEST(GcodeWriter, PathOffTheBedIsAnError) {
    GcodeWriter writer(writer_settings(false), {0, 0});
    EXPECT_THROW(writer.extrude({toolpath::PathRole::infill, {{-1, 0}, {5, 0}}, false}, 40, 0.2), std::exception);
}

TEST(GcodeWriter, FeedRateIsCappedByThePrinterAndOnlyWrittenWhenItChanges) {
    PrintSettings s = writer_settings(true);
    s.max_feedrate_x_mm_s = 50;
    GcodeWriter writer(s, {50, 50});
    writer.set_e_mode();
    writer.extrude({toolpath::PathRole::infill, {{0, 0}, {5, 0}, {5, 5}}, false}, 80, 0.2);
    std::vector<std::string> lines = writer.take_lines();
    EXPECT_EQ(lines[lines.size() - 2].substr(lines[lines.size() - 2].size() - 6), " F3000");
    EXPECT_EQ(lines.back().find('F'), std::string::npos);
}

}  // namespace
}  // namespace lamina
