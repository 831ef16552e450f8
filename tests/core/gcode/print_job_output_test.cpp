// What a printer relies on in the G-code of a whole job, checked by the
// independent interpreter (support/gcode_interpreter.hpp) against the exact
// sections of every example solid (support/analytic_solids.hpp), with both
// shipped printer profiles: generic-i3 (absolute E, rectilinear infill) and
// ender3 (relative E, z-hop, grid infill).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <ostream>

#include "core/gcode/print_job.hpp"
#include "tests/core/gcode/support/analytic_solids.hpp"
#include "tests/core/gcode/support/coverage.hpp"
#include "tests/core/gcode/support/gcode_interpreter.hpp"
#include "tests/core/gcode/support/test_profiles.hpp"

namespace lamina {
namespace {

using testing::Move;
using testing::Solid;

struct Case {
    Solid solid;
    std::string printer;
    std::string material;
};

// How GoogleTest (and so CTest's test list) shows a case.
void PrintTo(const Case& c, std::ostream* os) {
    *os << testing::name_of(c.solid) << " " << c.printer << " " << c.material;
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
    return testing::name_of(info.param.solid) + "_" + (info.param.printer == "ender3" ? "ender3" : "generic_i3");
}

struct Job {
    PrintSettings settings;
    std::size_t line_count = 0;
    std::vector<std::string> framing_errors;
    testing::Program program;
    Vec2 offset;  // machine = model + offset (computed here, not taken from the job)
    int layers = 0;
    double zmin = 0;
    double model_z(int layer) const { return zmin + (layer + 0.5) * settings.layer_height_mm; }
};

Job run_job(const Case& c) {
    Job job;
    job.settings = testing::shipped_settings(c.printer, c.material);
    const Box3 bounds = testing::bounds_of(c.solid);
    const double h = job.settings.layer_height_mm;
    job.zmin = bounds.min.z;
    job.layers = static_cast<int>(std::ceil((bounds.max.z - bounds.min.z) / h - 1e-9));
    job.offset = {job.settings.bed_x_mm / 2 - (bounds.min.x + bounds.max.x) / 2,
                  job.settings.bed_y_mm / 2 - (bounds.min.y + bounds.max.y) / 2};
    PrintJob print(job.settings, bounds);
    std::vector<std::string> lines;
    auto add = [&](std::vector<std::string> more) { lines.insert(lines.end(), more.begin(), more.end()); };
    add(print.start_gcode());
    for (int i = 0; i < job.layers; ++i) add(print.push_layer(testing::section(c.solid, job.model_z(i))));
    add(print.finish());
    job.program = testing::interpret(lines);
    job.line_count = lines.size();
    for (const std::string& line : lines) {
        if (std::string why = testing::framing_violation(line); !why.empty()) job.framing_errors.push_back(line + ": " + why);
    }
    return job;
}

const Job& job_for(const Case& c) {
    static std::map<std::string, Job> cache;
    const std::string key = testing::name_of(c.solid) + "/" + c.printer + "/" + c.material;
    auto it = cache.find(key);
    if (it == cache.end()) it = cache.emplace(key, run_job(c)).first;
    return it->second;
}

double xy_length(const Move& m) { return distance(m.from.xy(), m.to.xy()); }
bool extrudes(const Move& m) { return m.e_delta > 0 && xy_length(m) > 0; }
bool is_wall(const Move& m) { return m.type == "WALL-OUTER" || m.type == "WALL-INNER"; }

double filament_per_mm(const PrintSettings& s) {
    const double d = s.filament_diameter_mm;
    return s.line_width_mm * s.layer_height_mm / (std::numbers::pi * d * d / 4) * s.flow;
}

std::vector<testing::Segment> layer_segments(const Job& job, int layer, bool infill_only) {
    std::vector<testing::Segment> segments;
    for (const Move& m : job.program.moves) {
        if (m.layer != layer || !extrudes(m) || m.type == "SKIRT") continue;
        if (infill_only && m.type != "FILL") continue;
        segments.push_back({m.from.xy() - job.offset, m.to.xy() - job.offset});
    }
    return segments;
}

// The bounding box of the exact section at a layer, from its outlines.
Box2 layer_box(const Job& j, Solid solid, int layer) {
    Box2 box;
    for (const Region& region : testing::section(solid, j.model_z(layer)).regions) {
        for (Vec2 p : region.outer) box.add(p);
    }
    return box;
}

void every_line_passes_the_framing_rules_and_is_understood(const Case&, const Job& j) {
    ASSERT_GT(j.line_count, 100u);
    EXPECT_TRUE(j.framing_errors.empty()) << j.framing_errors.front();
    EXPECT_TRUE(j.program.errors.empty()) << j.program.errors.front();
    EXPECT_EQ(j.program.layer_count, j.layers);
}

void extrusion_stays_inside_the_exact_section_grown_by_one_line_width(const Case& c, const Job& j) {
    const double w = j.settings.line_width_mm;
    std::size_t checked = 0;
    for (const Move& m : j.program.moves) {
        if (!extrudes(m) || m.type == "SKIRT") continue;
        ASSERT_GE(m.layer, 0) << "extrusion before the first layer, line " << m.line;
        const double z = j.model_z(m.layer);
        const int steps = std::max(1, static_cast<int>(std::ceil(xy_length(m) / 0.05)));
        for (int k = 0; k <= steps; ++k) {
            Vec2 p = m.from.xy() + (m.to.xy() - m.from.xy()) * (static_cast<double>(k) / steps) - j.offset;
            double d = testing::signed_distance(c.solid, z, p);
            ASSERT_LE(d, w + 1e-3) << "line " << m.line << " layer " << m.layer << " at (" << p.x << ", " << p.y << ")";
            ++checked;
        }
    }
    EXPECT_GT(checked, 1000u);
}

void everything_stays_inside_the_build_volume(const Case&, const Job& j) {
    for (const Move& m : j.program.moves) {
        for (Vec3 p : {m.from, m.to}) {
            ASSERT_TRUE(p.x >= 0 && p.x <= j.settings.bed_x_mm && p.y >= 0 && p.y <= j.settings.bed_y_mm &&
                        p.z >= 0 && p.z <= j.settings.max_z_mm)
                << "line " << m.line << " (" << p.x << ", " << p.y << ", " << p.z << ")";
        }
    }
}

void z_steps_exactly_by_the_layer_height(const Case&, const Job& j) {
    const double h = j.settings.layer_height_mm;
    int last_layer = -1;
    for (const Move& m : j.program.moves) {
        if (m.layer < 0) continue;
        ASSERT_GE(m.layer, last_layer) << "layers out of order at line " << m.line;
        last_layer = m.layer;
        if (extrudes(m)) {
            ASSERT_NEAR(m.from.z, (m.layer + 1) * h, 1e-9) << "line " << m.line;
            ASSERT_NEAR(m.to.z, (m.layer + 1) * h, 1e-9) << "line " << m.line;
        }
    }
    EXPECT_EQ(last_layer, j.layers - 1);
}

void filament_matches_length_times_width_times_height_over_filament_area(const Case&, const Job& j) {
    const double per_mm = filament_per_mm(j.settings);
    double total_expected = 0, total_seen = 0;
    for (const Move& m : j.program.moves) {
        if (!extrudes(m)) continue;
        const double expected = xy_length(m) * per_mm;
        ASSERT_NEAR(m.e_delta, expected, 0.01 * expected + 2e-5) << "line " << m.line;
        total_expected += expected;
        total_seen += m.e_delta;
    }
    EXPECT_NEAR(total_seen, total_expected, 1e-3 * total_expected);
}

void travel_never_extrudes_and_long_travels_are_retracted(const Case&, const Job& j) {
    const double r = j.settings.retract_length_mm;
    bool retracted = false;
    std::size_t retractions = 0;
    for (const Move& m : j.program.moves) {
        if (m.layer < 0) continue;
        const double length = xy_length(m);
        if (m.rapid) {
            ASSERT_EQ(m.e_delta, 0) << "G0 with E at line " << m.line;
        }
        if (length == 0 && m.e_delta < 0) {
            ASSERT_FALSE(retracted) << "retracted twice at line " << m.line;
            ASSERT_NEAR(m.e_delta, -r, 1e-5);
            retracted = true;
            ++retractions;
        } else if (length == 0 && m.e_delta > 0) {
            ASSERT_TRUE(retracted) << "unretract without retract at line " << m.line;
            ASSERT_NEAR(m.e_delta, r, 1e-5);
            retracted = false;
        } else if (length > 0 && m.e_delta == 0) {
            if (length > j.settings.retract_min_travel_mm + 1e-6) {
                ASSERT_TRUE(retracted) << "travel of " << length << " mm not retracted, line " << m.line;
            }
        } else if (length > 0) {
            ASSERT_GT(m.e_delta, 0) << "move with negative E at line " << m.line;
            ASSERT_FALSE(retracted) << "extrusion while retracted at line " << m.line;
        }
    }
    EXPECT_GT(retractions, 0u);
}

void walls_are_closed_loops(const Case&, const Job& j) {
    std::size_t loops = 0;
    const Move* first = nullptr;
    const Move* last = nullptr;
    auto close_chain = [&] {
        if (first != nullptr) {
            EXPECT_LT(distance(first->from.xy(), last->to.xy()), 1e-3)
                << "wall from line " << first->line << " to " << last->line << " is open";
            ++loops;
        }
        first = last = nullptr;
    };
    for (const Move& m : j.program.moves) {
        if (extrudes(m) && is_wall(m) && (last == nullptr || (m.type == last->type && m.layer == last->layer))) {
            if (first == nullptr) first = &m;
            last = &m;
        } else if (extrudes(m) || xy_length(m) > 0 || m.from.z != m.to.z) {
            close_chain();
            if (extrudes(m) && is_wall(m)) first = last = &m;
        }
    }
    close_chain();
    EXPECT_GE(loops, static_cast<std::size_t>(j.layers));
}

// Layer i must be solid wherever one of its k neighbours below or above has
// no material (or lies beyond the model).
bool in_skin_zone(const Job& j, Solid solid, int layer, Vec2 p) {
    if (testing::signed_distance(solid, j.model_z(layer), p) > 0) return false;
    for (int d = 1; d <= j.settings.top_layers; ++d) {
        int n = layer + d;
        if (n >= j.layers || testing::signed_distance(solid, j.model_z(n), p) > 0) return true;
    }
    for (int d = 1; d <= j.settings.bottom_layers; ++d) {
        int n = layer - d;
        if (n < 0 || testing::signed_distance(solid, j.model_z(n), p) > 0) return true;
    }
    return false;
}

void top_and_bottom_skins_are_solid(const Case& c, const Job& j) {
    const Solid solid = c.solid;
    const double w = j.settings.line_width_mm;
    std::size_t layers_checked = 0;
    for (int layer = 0; layer < j.layers; ++layer) {
        if (testing::inscribed_radius(solid, j.model_z(layer)) < 2 * w) continue;  // no room for a line
        testing::Coverage skin = testing::measure_coverage(
            layer_segments(j, layer, false), w / 2 + 0.005, layer_box(j, solid, layer), 0.1,
            [&](Vec2 p) { return in_skin_zone(j, solid, layer, p); });
        if (skin.wanted < 100) continue;  // under 1 mm² of skin
        ++layers_checked;
        EXPECT_GE(skin.fraction(), 0.95) << "layer " << layer << ": " << skin.covered << " of " << skin.wanted;
    }
    EXPECT_GE(layers_checked, static_cast<std::size_t>(j.settings.top_layers + j.settings.bottom_layers));
}

void infill_coverage_matches_the_density(const Case& c, const Job& j) {
    const Solid solid = c.solid;
    const double w = j.settings.line_width_mm;
    const double margin = (j.settings.wall_count + 1) * w;
    const double d = j.settings.infill_density_percent / 100;
    const double expected = j.settings.infill_pattern == "grid" ? 1 - (1 - d / 2) * (1 - d / 2) : d;
    testing::Coverage total;
    for (int layer = j.settings.bottom_layers; layer < j.layers - j.settings.top_layers; layer += 4) {
        auto deep_inside_all = [&](Vec2 p) {
            for (int n = layer - j.settings.bottom_layers; n <= layer + j.settings.top_layers; ++n) {
                if (testing::signed_distance(solid, j.model_z(n), p) > -margin) return false;
            }
            return true;
        };
        total += testing::measure_coverage(layer_segments(j, layer, true), w / 2,
                                           layer_box(j, solid, layer), 0.1, deep_inside_all);
    }
    ASSERT_GT(total.wanted, 5000u) << "too little sparse infill area to measure";
    EXPECT_NEAR(total.fraction(), expected, 0.03);
}

// Every rule above, run on one job: CTest runs each test in a process of its
// own, so one test per solid and profile makes each job once (nine tests per
// case made it nine times); a failure names its rule.
struct Rule {
    const char* name;
    void (*check)(const Case&, const Job&);
};
const Rule rules[] = {
    {"EveryLinePassesTheFramingRulesAndIsUnderstood", &every_line_passes_the_framing_rules_and_is_understood},
    {"ExtrusionStaysInsideTheExactSectionGrownByOneLineWidth", &extrusion_stays_inside_the_exact_section_grown_by_one_line_width},
    {"EverythingStaysInsideTheBuildVolume", &everything_stays_inside_the_build_volume},
    {"ZStepsExactlyByTheLayerHeight", &z_steps_exactly_by_the_layer_height},
    {"FilamentMatchesLengthTimesWidthTimesHeightOverFilamentArea", &filament_matches_length_times_width_times_height_over_filament_area},
    {"TravelNeverExtrudesAndLongTravelsAreRetracted", &travel_never_extrudes_and_long_travels_are_retracted},
    {"WallsAreClosedLoops", &walls_are_closed_loops},
    {"TopAndBottomSkinsAreSolid", &top_and_bottom_skins_are_solid},
    {"InfillCoverageMatchesTheDensity", &infill_coverage_matches_the_density},
};

class PrintJobOutput : public ::testing::TestWithParam<Case> {};

TEST_P(PrintJobOutput, KeepsEveryRuleAPrinterReliesOn) {
    const Job& j = job_for(GetParam());
    for (const Rule& rule : rules) {
        SCOPED_TRACE(rule.name);
        rule.check(GetParam(), j);
    }
}

std::vector<Case> all_cases() {
    std::vector<Case> cases;
    for (Solid s : testing::all_solids()) {
        cases.push_back({s, "generic-i3", "pla"});
        cases.push_back({s, "ender3", "petg"});
    }
    return cases;
}

INSTANTIATE_TEST_SUITE_P(ExampleSolids, PrintJobOutput, ::testing::ValuesIn(all_cases()), case_name);

}  // namespace
}  // namespace lamina
