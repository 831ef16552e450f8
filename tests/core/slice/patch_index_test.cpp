// The patch index: tiny patches meet the subdivision criteria, the lazy sweep
// makes exactly the tiny patches of a full subdivision that are near the plane
// and never misses one whose true z-range comes within τ of it (property test
// over random heights against brute force), and it holds only the band.
#include "core/slice/patch_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <tuple>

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

// A tiny patch's identity: its body, face and part of the face's domain.
using PatchKey = std::tuple<int, int, double, double, double, double>;
PatchKey key(const TinyPatch& p) {
    return {p.body, p.face, p.patch.domain.u0, p.patch.domain.u1, p.patch.domain.v0, p.patch.domain.v1};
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
    EXPECT_EQ(index.tiny_patch_count(), index.all_tiny_patches().size());
    for (const TinyPatch& patch : index.all_tiny_patches()) {
        EXPECT_LE(flatness_deviation(patch.patch), settings.tolerance_mm / 4);
        EXPECT_LE(patch.bounds.max.z - patch.bounds.min.z, settings.layer_height_mm + 1e-12);
    }
}

TEST(PatchIndex, CountingStopsAtTheLimitReportsGive) {
    PatchIndex index = PatchIndex::build(test_model(), SliceSettings{0.1, 0.2});
    const std::size_t all = index.tiny_patch_count();
    ASSERT_GT(all, 10u);
    EXPECT_EQ(index.tiny_patch_count(10), 10u);
    EXPECT_EQ(index.tiny_patch_count(all + 1), all);
}

TEST(PatchIndex, BoundsCoverTheWholeModel) {
    PatchIndex index = PatchIndex::build(test_model(), SliceSettings{0.1, 0.2});
    EXPECT_NEAR(index.bounds().min.z, 0, 1e-9);
    EXPECT_NEAR(index.bounds().max.z, 40, 1e-9);
    EXPECT_LE(index.bounds().min.x, -80 + 1e-9);
}

TEST(PatchIndex, BoundsAreTheUnionOfEveryTinyPatchsControlBox) {
    PatchIndex index = PatchIndex::build(test_model(), SliceSettings{0.02, 0.2});
    Box3 expected;
    for (const TinyPatch& patch : index.all_tiny_patches()) expected.add(patch.bounds);
    for (int axis = 0; axis < 3; ++axis) {
        auto get = [axis](Vec3 v) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; };
        EXPECT_NEAR(get(index.bounds().min), get(expected.min), 1e-12) << "axis " << axis;
        EXPECT_NEAR(get(index.bounds().max), get(expected.max), 1e-12) << "axis " << axis;
    }
}

TEST(PatchIndex, ASweepHoldsOnlyTheBandNotTheWholeModel) {
    Model tall;
    tall.bodies.push_back(make_cylinder({0, 0, 0}, {0, 0, 160}, 10));
    PatchIndex index = PatchIndex::build(tall, SliceSettings{0.02, 0.2});
    PatchIndex::Sweep sweep(index);
    std::size_t most = 0;
    for (double z = 0.1; z < 160; z += 0.2) {
        sweep.advance_to(z);
        most = std::max(most, sweep.held_pieces());
    }
    EXPECT_LT(most * 20, index.tiny_patch_count())
        << "held at most " << most << " of " << index.tiny_patch_count() << " tiny patches";
}

TEST(PatchIndex, NeverMissesAPatchNearTheRandomPlane) {
    SliceSettings settings{0.1, 0.2};
    PatchIndex index = PatchIndex::build(test_model(), settings);
    const std::vector<TinyPatch> all = index.all_tiny_patches();
    std::vector<std::pair<double, double>> ranges;
    for (const TinyPatch& patch : all) ranges.push_back(sampled_z_range(patch));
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
        std::set<PatchKey> found;
        for (const TinyPatch& patch : index.patches_near(z)) found.insert(key(patch));
        std::set<PatchKey> swept;
        for (const TinyPatch* patch : sweep.advance_to(z)) swept.insert(key(*patch));
        EXPECT_EQ(found, swept) << "sweep and query agree at z=" << z;
        for (std::size_t i = 0; i < all.size(); ++i) {
            const TinyPatch& patch = all[i];
            bool truly_near = ranges[i].first <= z + tau && ranges[i].second >= z - tau;
            if (truly_near) {
                EXPECT_TRUE(found.count(key(patch))) << "missed patch " << i << " at z=" << z;
            }
            bool bounds_near = patch.bounds.min.z <= z + tau && patch.bounds.max.z >= z - tau;
            EXPECT_EQ(found.count(key(patch)) == 1, bounds_near) << "only patches near z, at z=" << z;
        }
    }
}

TEST(PatchIndex, SweepRestartsWhenThePlaneMovesDown) {
    PatchIndex index = PatchIndex::build(test_model(), SliceSettings{0.1, 0.2});
    PatchIndex::Sweep sweep(index);
    sweep.advance_to(30);
    std::set<PatchKey> low;
    for (const TinyPatch* patch : sweep.advance_to(1)) low.insert(key(*patch));
    std::set<PatchKey> expected;
    for (const TinyPatch& patch : index.patches_near(1)) expected.insert(key(patch));
    EXPECT_EQ(low, expected);
    EXPECT_FALSE(low.empty());
}

TEST(PatchIndex, RefusesANonPositiveToleranceOrLayerHeight) {
    EXPECT_THROW(PatchIndex::build(test_model(), SliceSettings{0, 0.2}), InputError);
    EXPECT_THROW(PatchIndex::build(test_model(), SliceSettings{0.02, -1}), InputError);
}

}  // namespace
}  // namespace lamina
