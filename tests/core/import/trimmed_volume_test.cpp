// The volume bounded by trimmed faces: exact solids give their exact volume,
// and a face trimmed to the wrong part of its surface gives a different one.
#include "core/import/trimmed_volume.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "core/nurbs/builders.hpp"

namespace lamina {
namespace {

using std::numbers::pi;

TEST(TrimmedVolume, ExactSolidsGiveTheirVolume) {
    EXPECT_NEAR(trimmed_body_volume(make_sphere({0, 0, 20}, 20)), 4.0 / 3 * pi * 8000, 0.002 * 4.0 / 3 * pi * 8000);
    EXPECT_NEAR(trimmed_body_volume(make_box({-20, -15, 0}, {20, 15, 20})), 24000, 1e-6 * 24000);
    EXPECT_NEAR(trimmed_body_volume(make_torus({0, 0, 5}, 20, 5)), 2 * pi * pi * 20 * 25, 0.002 * 2 * pi * pi * 500);
    EXPECT_NEAR(trimmed_body_volume(make_cylinder({-30, 0, 10}, {30, 0, 10}, 10)), pi * 6000, 0.002 * pi * 6000);
}

TEST(TrimmedVolume, HollowSphereSubtractsItsVoid) {
    const double expected = 4.0 / 3 * pi * (8000 - 3375);
    EXPECT_NEAR(trimmed_body_volume(make_hollow_sphere({0, 0, 20}, 20, 15)), expected, 0.003 * expected);
}

TEST(TrimmedVolume, TrimmingAwayHalfAFaceChangesTheVolume) {
    Body box = make_box({0, 0, 0}, {10, 10, 10});
    const double whole = trimmed_body_volume(box);
    // Keep only half of every face's domain: no longer a closed solid, and
    // the divergence sum no longer equals the box's volume.
    for (Face& f : box.faces) {
        const NurbsSurface& s = f.surface;
        const double um = (s.u_min() + s.u_max()) / 2;
        f.trim = {{{s.u_min(), s.v_min()}, {um, s.v_min()}, {um, s.v_max()}, {s.u_min(), s.v_max()}}};
    }
    EXPECT_NEAR(whole, 1000, 1e-9);
    EXPECT_GT(std::abs(trimmed_body_volume(box) - whole), 100);
}

}  // namespace
}  // namespace lamina
