// Tessellation within a chord tolerance: the triangles stay within the
// tolerance of the exact surface and wind outward.
#include "core/mesh/tessellation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/nurbs/builders.hpp"

namespace lamina {
namespace {

double signed_volume(const Tessellation& t) {
    double v = 0;
    for (const Triangle& tri : t.triangles) v += dot(tri.a, cross(tri.b, tri.c)) / 6;
    return v;
}

TEST(Tessellation, SphereTrianglesStayWithinTheChordTolerance) {
    const Vec3 centre{0, 0, 20};
    for (double t : {0.5, 0.1, 0.02}) {
        SCOPED_TRACE(t);
        const Tessellation mesh = tessellate(make_sphere(centre, 20), t);
        double worst = 0;
        for (const Triangle& tri : mesh.triangles) {
            for (Vec3 p : {tri.a, tri.b, tri.c}) EXPECT_NEAR(distance(p, centre), 20, 1e-9);
            for (Vec3 p : {(tri.a + tri.b + tri.c) / 3, (tri.a + tri.b) / 2})
                worst = std::max(worst, 20 - distance(p, centre));
        }
        EXPECT_LE(worst, t * 1.05);
        const double exact = 4.0 / 3 * std::numbers::pi * 8000;
        EXPECT_GT(signed_volume(mesh), 0);
        EXPECT_LT(signed_volume(mesh), exact);
        EXPECT_GT(signed_volume(mesh), exact * (1 - 3 * t / 20));
    }
}

TEST(Tessellation, ReversedFacesWindOutward) {
    // Every builder solid, whatever the orientation of its faces, must come
    // out with a positive volume.
    for (const Body& body : {make_box({0, 0, 0}, {40, 30, 20}), make_torus({0, 0, 5}, 20, 5),
                             make_cone({0, 0, 0}, 20, 30), make_cylinder({-30, 0, 10}, {30, 0, 10}, 10)}) {
        SCOPED_TRACE(body.name);
        EXPECT_GT(signed_volume(tessellate(body, 0.05)), 0);
    }
}

TEST(Tessellation, ToleranceMustBePositive) {
    Model m;
    m.bodies.push_back(make_box({0, 0, 0}, {1, 1, 1}));
    EXPECT_THROW(tessellate(m, 0), InputError);
}

}  // namespace
}  // namespace lamina
