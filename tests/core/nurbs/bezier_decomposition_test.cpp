// Specification of core/nurbs/bezier_decomposition: one rational Bezier patch
// per knot span rectangle, together reproducing the surface exactly.
#include "core/nurbs/bezier_decomposition.hpp"

#include <gtest/gtest.h>

#include "core/nurbs/bezier_eval.hpp"
#include "core/nurbs/builders.hpp"
#include "core/nurbs/surface_eval.hpp"
#include "tests/core/nurbs/support/builder_cases.hpp"
#include "tests/core/nurbs/support/random.hpp"
#include "tests/core/nurbs/support/sample_surfaces.hpp"
#include "tests/core/nurbs/support/surface_size.hpp"

namespace lamina {
namespace {

// Max distance between each patch at random local (s, t) and the surface at
// the same point mapped through the patch's domain.
double max_deviation(const NurbsSurface& surface, const std::vector<BezierPatch>& patches,
                     test::SeededRandom& random) {
    double worst = 0;
    for (const BezierPatch& patch : patches) {
        for (int k = 0; k < 200; ++k) {
            const double s = random.unit();
            const double t = random.unit();
            const Vec3 local = evaluate_point(patch, s, t);
            const Vec3 global = evaluate_point(surface, patch.domain.u_at(s), patch.domain.v_at(t));
            worst = std::max(worst, distance(local, global));
        }
    }
    return worst;
}

TEST(BezierDecomposition, PatchesReproduceGeneralSurfaces) {
    test::SeededRandom random(81);
    for (int trial = 0; trial < 24; ++trial) {
        const int p = 1 + trial % 4;
        const int q = 1 + (trial / 4) % 3;
        const NurbsSurface s = test::random_surface(random, p, q, p + 2 + trial % 3, q + 3);
        const auto patches = decompose_to_bezier(s);
        EXPECT_LE(max_deviation(s, patches, random), 1e-12 * test::control_diagonal(s))
            << "trial " << trial;
        for (const BezierPatch& patch : patches) {
            EXPECT_EQ(patch.degree_u, p);
            EXPECT_EQ(patch.degree_v, q);
            ASSERT_EQ(patch.control_points.size(), static_cast<std::size_t>((p + 1) * (q + 1)));
            for (const Vec4& cp : patch.control_points) EXPECT_GT(cp.w, 0);
        }
    }
}

TEST(BezierDecomposition, OnePatchPerNonEmptySpanRectangleInRowMajorOrder) {
    test::SeededRandom random(82);
    const NurbsSurface s = test::random_surface(random, 3, 2, 7, 5);
    // knots_u: 3 interior knots, two equal → 2 distinct → 3 spans; knots_v: 2 interior,
    // equal → 1 distinct → 2 spans.
    const auto patches = decompose_to_bezier(s);
    ASSERT_EQ(patches.size(), 6u);
    EXPECT_EQ(patches[0].domain.u0, 0.0);
    EXPECT_EQ(patches[0].domain.v0, 0.0);
    EXPECT_EQ(patches[1].domain.u0, 0.0);
    EXPECT_EQ(patches[1].domain.v0, patches[0].domain.v1);
    EXPECT_EQ(patches[2].domain.u0, patches[0].domain.u1);
    EXPECT_EQ(patches.back().domain.u1, 1.0);
    EXPECT_EQ(patches.back().domain.v1, 1.0);
    for (const BezierPatch& patch : patches) {
        EXPECT_LT(patch.domain.u0, patch.domain.u1);
        EXPECT_LT(patch.domain.v0, patch.domain.v1);
    }
}

TEST(BezierDecomposition, CornersOfAdjacentPatchesCoincide) {
    const NurbsSurface torus = make_torus({0, 0, 0}, 3, 1).faces[0].surface;
    const auto patches = decompose_to_bezier(torus);
    ASSERT_EQ(patches.size(), 16u);
    for (std::size_t a = 0; a < 4; ++a) {
        for (std::size_t b = 0; b + 1 < 4; ++b) {
            const BezierPatch& left = patches[a * 4 + b];
            const BezierPatch& right = patches[a * 4 + b + 1];
            for (int i = 0; i <= 2; ++i) EXPECT_EQ(left.cp(i, 2), right.cp(i, 0));
        }
    }
}

TEST(BezierDecomposition, EveryBuilderFaceDecomposesExactly) {
    test::SeededRandom random(83);
    for (const test::SolidCase& solid : test::builder_cases()) {
        for (std::size_t f = 0; f < solid.body.faces.size(); ++f) {
            const NurbsSurface& s = solid.body.faces[f].surface;
            const auto patches = decompose_to_bezier(s);
            EXPECT_LE(max_deviation(s, patches, random), 1e-12 * test::control_diagonal(s))
                << solid.label << " face " << f;
            // And the patches lie on the analytic solid.
            for (const BezierPatch& patch : patches) {
                const Vec3 p = evaluate_point(patch, random.unit(), random.unit());
                EXPECT_LE(solid.off_shape(static_cast<int>(f), p), 1e-9 * solid.size);
            }
        }
    }
}

TEST(BezierDecomposition, SingleSpanSurfaceIsItsOwnPatch) {
    const NurbsSurface box_face = make_box({0, 0, 0}, {1, 2, 3}).faces[0].surface;
    const auto patches = decompose_to_bezier(box_face);
    ASSERT_EQ(patches.size(), 1u);
    for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_EQ(patches[0].control_points[k], box_face.control_points[k].homogeneous());
    }
}

}  // namespace
}  // namespace lamina
