// The fast version of the comparison (bench/compare/lib/comparison_run): two
// models (sphere, torus) at two tolerances per method, every touch height,
// 1e-3 mm beside it and the ordinary heights, scored against the exact
// sections. The point-based rows must have no topology errors (and lie
// within τ at ordinary heights); the tessellation baseline, which cannot see
// touch features, must miss the sphere's pole points and the torus's
// contact circles.
#include <gtest/gtest.h>

#include <algorithm>

#include "bench/compare/lib/comparison_run.hpp"

namespace lamina::compare {
namespace {

const RunResult& fast_run() {
    static const RunResult result = [] {
        Plan plan;
        plan.models = {"sphere", "torus"};
        plan.chord_tolerances = {0.5, 0.1};
        plan.point_tolerances = {0.05, 0.02};
        return run_comparison(plan, false);
    }();
    return result;
}

TEST(ComparisonRun, CoversEveryHeightOfBothModelsWithBothMethods) {
    // sphere: 2 touch heights × 3 + 2 ordinary; torus the same: 8 heights each,
    // × (2 chord + 2 point tolerances).
    EXPECT_EQ(fast_run().rows.size(), 2u * 8u * 4u);
    EXPECT_EQ(fast_run().preparations.size(), 2u * 4u);
}

TEST(ComparisonRun, RecordsWhereTheTimeWentForEveryCell) {
    // Per model: its exact sections once; per model × method × tolerance:
    // preparing, slicing and scoring.
    const std::vector<Cost>& costs = fast_run().costs;
    auto entries = [&costs](const std::string& stage) {
        return std::count_if(costs.begin(), costs.end(), [&](const Cost& c) { return c.stage == stage; });
    };
    EXPECT_EQ(entries("exact sections"), 2);
    EXPECT_EQ(entries("prepare"), 2 * 4);
    EXPECT_EQ(entries("slice"), 2 * 4);
    EXPECT_EQ(entries("score"), 2 * 4);
    for (const Cost& c : costs) EXPECT_GE(c.cpu_ms, 0) << c.model << " " << c.stage;
}

TEST(ComparisonRun, PointBasedRowsHaveNoTopologyErrors) {
    for (const Row& row : fast_run().rows) {
        if (row.method != Method::point_based) continue;
        std::string errors;
        for (const std::string& e : row.topology_errors) errors += "\n  " + e;
        EXPECT_TRUE(row.topology_errors.empty())
            << row.model << " z=" << row.z << " τ=" << row.tolerance << ":" << errors;
    }
}

TEST(ComparisonRun, TessellationMissesTheTouchFeatures) {
    for (double t : {0.5, 0.1}) {
        int wrong_touch_layers = 0;
        for (const Row& row : fast_run().rows)
            if (row.method == Method::tessellation && row.tolerance == t && row.kind == HeightKind::touch &&
                !row.topology_errors.empty())
                ++wrong_touch_layers;
        EXPECT_EQ(wrong_touch_layers, 4) << "t=" << t;  // sphere z=0, 40; torus z=0, 10
    }
}

TEST(ComparisonRun, OrdinaryLayersOfBothMethodsHaveTheRightTopology) {
    for (const Row& row : fast_run().rows) {
        if (row.kind != HeightKind::ordinary) continue;
        EXPECT_TRUE(row.topology_errors.empty()) << method_name(row.method) << " " << row.model << " z=" << row.z;
    }
}

TEST(ComparisonRun, PointBasedOrdinaryLayersAreWithinTauOfTheExactCurves) {
    for (const Row& row : fast_run().rows) {
        if (row.kind != HeightKind::ordinary || row.method != Method::point_based) continue;
        EXPECT_GE(row.hausdorff, 0) << row.model << " z=" << row.z;
        EXPECT_LE(row.hausdorff, row.tolerance) << row.model << " z=" << row.z << " τ=" << row.tolerance;
    }
}

}  // namespace
}  // namespace lamina::compare
