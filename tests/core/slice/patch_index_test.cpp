// The patch index: tiny patches meet the subdivision criteria, and the
// z-query never misses a patch whose true z-range comes within τ of the
// plane (property test over random heights against brute force).
#include "core/slice/patch_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "core/error.hpp"
#include "core/nurbs/bezier_eval.hpp"
#include "core/nurbs/builders.hpp"
#include "core/nurbs/patch_bounds.hpp"

namespace lamina {
namespace {

Model test_model() {
    Model model;
    model.bodies.push_back(make_sphere({0, 0, 20}, 20));
    model.bodies.push_back(make_torus({50, 0, 5}, 20, 5));
    model.bodies.push_back(make_box({-80, -10, 0}, {-60, 10, 7.3}));
    return model;
}

// The patch's z-range from a dense grid of true surface points.
std::pair<double, double> sampled_z_range(const TinyPatch& patch) {
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i <= 8; ++i)
        for (int j = 0; j <= 8; ++j) {
            double z = evaluate_point(patch.patch, i / 8.0, j / 8.0).z;
            lo = std::min(lo, z);
            hi = std::max(hi, z);
        }
    return {lo, hi};
}

TEST(PatchIndex, TinyPatchesAreFlatWithinAQuarterToleranceAndNoTallerThanALayer) {
    SliceSettings settings{0.1, 0.2};
    PatchIndex index = PatchIndex::build(test_model(), settings);
    EXPECT_GT(index.bezier_patch_count(), 0u);
    EXPECT_GE(index.tiny_patch_count(), index.bezier_patch_count());
    for (const TinyPatch& patch : index.patches()) {
        EXPECT_LE(flatness_deviation(patch.patch), settings.tolerance_mm / 4);
        EXPECT_LE(patch.bounds.max.z - patch.bounds.min.z, settings.layer_height_mm + 1e-12);
    }
}

TEST(PatchIndex, BoundsCoverTheWholeModel) {
    PatchIndex index = PatchIndex::build(test_model(), SliceSettings{0.1, 0.2});
    EXPECT_NEAR(index.bounds().min.z, 0, 1e-9);
    EXPECT_NEAR(index.bounds().max.z, 40, 1e-9);
    EXPECT_LE(index.bounds().min.x, -80 + 1e-9);
}

TEST(PatchIndex, NeverMissesAPatchNearTheRandomPlane) {
    SliceSettings settings{0.1, 0.2};
    PatchIndex index = PatchIndex::build(test_model(), settings);
    std::vector<std::pair<double, double>> ranges;
    for (const TinyPatch& patch : index.patches()) ranges.push_back(sampled_z_range(patch));
    std::mt19937 random(12345);
    std::uniform_real_distribution<double> height(-1, 41);
    std::vector<double> heights;
    for (int k = 0; k < 150; ++k) heights.push_back(height(random));
    heights.push_back(0);
    heights.push_back(40);
    heights.push_back(7.3);
    std::sort(heights.begin(), heights.end());
    PatchIndex::Sweep sweep(index);
    const double tau = settings.tolerance_mm;
    for (double z : heights) {
        std::vector<const TinyPatch*> near = index.patches_near(z);
        std::set<const TinyPatch*> found(near.begin(), near.end());
        const std::vector<const TinyPatch*>& active = sweep.advance_to(z);
        std::set<const TinyPatch*> swept(active.begin(), active.end());
        EXPECT_EQ(found, swept) << "sweep and query agree at z=" << z;
        for (std::size_t i = 0; i < index.patches().size(); ++i) {
            const TinyPatch* patch = &index.patches()[i];
            bool truly_near = ranges[i].first <= z + tau && ranges[i].second >= z - tau;
            if (truly_near) {
                EXPECT_TRUE(found.count(patch)) << "missed patch " << i << " at z=" << z;
            }
            bool bounds_near = patch->bounds.min.z <= z + tau && patch->bounds.max.z >= z - tau;
            EXPECT_EQ(found.count(patch) == 1, bounds_near) << "only patches near z, at z=" << z;
        }
    }
}

TEST(PatchIndex, SweepRestartsWhenThePlaneMovesDown) {
    PatchIndex index = PatchIndex::build(test_model(), SliceSettings{0.1, 0.2});
    PatchIndex::Sweep sweep(index);
    sweep.advance_to(30);
    const auto& low = sweep.advance_to(1);
    std::vector<const TinyPatch*> expected = index.patches_near(1);
    EXPECT_EQ(std::set<const TinyPatch*>(low.begin(), low.end()),
              std::set<const TinyPatch*>(expected.begin(), expected.end()));
}

TEST(PatchIndex, RefusesANonPositiveToleranceOrLayerHeight) {
    EXPECT_THROW(PatchIndex::build(test_model(), SliceSettings{0, 0.2}), InputError);
    EXPECT_THROW(PatchIndex::build(test_model(), SliceSettings{0.02, -1}), InputError);
}

}  // namespace
}  // namespace lamina
