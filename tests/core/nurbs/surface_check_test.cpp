// Specification of core/nurbs/surface_check: a whole surface is accepted only
// if every part is valid, and the message names the part that is not.
#include "core/nurbs/surface_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/nurbs/builders.hpp"

namespace lamina {
namespace {

std::string error_of(const NurbsSurface& surface) {
    try {
        validate_surface(surface, "body 'b' face 2");
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

const NurbsSurface kTorus = make_torus({0, 0, 0}, 3, 1).faces[0].surface;

TEST(SurfaceCheck, EveryBuilderFaceIsValid) {
    for (const Body& body :
         {make_sphere({0, 0, 0}, 1), make_cone({0, 0, 0}, 1, 2),
          make_cylinder({0, 0, 0}, {1, 1, 1}, 1), make_box({0, 0, 0}, {1, 1, 1})}) {
        for (const Face& face : body.faces) EXPECT_EQ(error_of(face.surface), "");
    }
    EXPECT_EQ(error_of(kTorus), "");
}

TEST(SurfaceCheck, BadKnotVectorNamesWhichOne) {
    NurbsSurface s = kTorus;
    s.knots_v[4] = 0.1;  // below knots_v[3] = 0.25
    EXPECT_EQ(error_of(s).rfind("body 'b' face 2 knots_v[4]: ", 0), 0u) << error_of(s);
}

TEST(SurfaceCheck, ControlPointCountMustMatchTheGrid) {
    NurbsSurface s = kTorus;
    s.control_points.pop_back();
    EXPECT_EQ(error_of(s).rfind("body 'b' face 2 control_points: has 80 points but 9 x 9", 0), 0u)
        << error_of(s);
}

TEST(SurfaceCheck, NonPositiveWeightNamesTheControlPoint) {
    NurbsSurface s = kTorus;
    s.cp(3, 1).weight = 0;
    EXPECT_EQ(error_of(s),
              "body 'b' face 2 control_points[3][1].weight: must be a positive number, got 0");
    s.cp(3, 1).weight = -0.5;
    EXPECT_NE(error_of(s).find("got -0.5"), std::string::npos);
}

TEST(SurfaceCheck, NonFiniteCoordinateNamesTheControlPoint) {
    NurbsSurface s = kTorus;
    s.cp(8, 0).point.y = INFINITY;
    EXPECT_EQ(error_of(s),
              "body 'b' face 2 control_points[8][0]: coordinates must be finite numbers");
}

TEST(SurfaceCheck, ShapeCheckRefusesSizesThatDoNotFitTogether) {
    EXPECT_NO_THROW(check_surface_shape(kTorus));
    NurbsSurface s = kTorus;
    s.rows = 10;
    EXPECT_THROW(check_surface_shape(s), InputError);
    s = kTorus;
    s.degree_u = 0;
    EXPECT_THROW(check_surface_shape(s), InputError);
    s = kTorus;
    s.knots_v.pop_back();
    EXPECT_THROW(check_surface_shape(s), InputError);
}

}  // namespace
}  // namespace lamina
