// Trim loops on the face's own (u, v) border: OpenCASCADE's pcurves of one
// wire meet only within the edges' tolerance, so an edge that runs along the
// border of the face's parameter box may lie a hair inside it (linkrods'
// fillet under its bar: 7e-9 inside v_min). Its points are put exactly on
// the border, where the slicer's border row of samples lies; left a hair
// inside, that row fell outside the trim. Here: the unit square of the plane
// z = 0 (u = x, v = y) whose bottom edge carries a pcurve 1e-8 above v = 0
// while the left edge's pcurve ends at v = 0.
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_Line.hxx>
#include <Geom_Plane.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <gp_Ax3.hxx>
#include <gtest/gtest.h>

#include "core/nurbs/surface_eval.hpp"
#include "core/slice/trim_region.hpp"
#include "daemon/cad_import/face_conversion.hpp"

namespace lamina {
namespace {

constexpr double kOffset = 1e-8;  // the bottom edge's pcurve above v = 0

TopoDS_Face square_with_a_loose_bottom_pcurve() {
    const Handle(Geom_Plane) plane = new Geom_Plane(gp_Ax3(gp::XOY()));
    BRepBuilderAPI_MakePolygon polygon(gp_Pnt(0, 0, 0), gp_Pnt(1, 0, 0), gp_Pnt(1, 1, 0), gp_Pnt(0, 1, 0), true);
    TopoDS_Face face = BRepBuilderAPI_MakeFace(plane, polygon.Wire()).Face();
    for (TopExp_Explorer e(face, TopAbs_EDGE); e.More(); e.Next()) {
        const TopoDS_Edge edge = TopoDS::Edge(e.Current());
        double first = 0, last = 0;
        const Handle(Geom2d_Curve) pcurve = BRep_Tool::CurveOnSurface(edge, face, first, last);
        const gp_Pnt2d a = pcurve->Value(first), b = pcurve->Value(last);
        if (std::abs(a.Y()) > 1e-12 || std::abs(b.Y()) > 1e-12) continue;  // not the bottom edge
        // The same line, lifted by kOffset, with the same parameters.
        const gp_Dir2d along(b.X() - a.X(), b.Y() - a.Y());
        const double length = a.Distance(b) / (last - first);
        const gp_Pnt2d origin(a.X() - along.X() * length * first, kOffset);
        Handle(Geom2d_Line) lifted = new Geom2d_Line(origin, along);
        BRep_Builder().UpdateEdge(edge, lifted, face, BRep_Tool::Tolerance(edge));
    }
    return face;
}

TEST(FaceConversion, TrimPointsAHairInsideTheParameterBoxLieOnItsBorder) {
    const TopoDS_Face face = square_with_a_loose_bottom_pcurve();
    const Face converted = cad::convert_face(face, 0.002, "square");
    ASSERT_EQ(converted.trim.size(), 1u);
    const double v_min = converted.surface.v_min();
    int on_bottom = 0;
    for (const Vec2& p : converted.trim.front()) {
        EXPECT_FALSE(p.y > v_min && p.y < v_min + 1e-6) << "a trim point " << p.y - v_min << " above v_min";
        on_bottom += p.y == v_min;
    }
    EXPECT_GE(on_bottom, 2) << "the bottom edge's ends on v_min";
    // The slicer's border row: points of the face's bottom edge are kept.
    for (double u : {0.1, 0.5, 0.9}) {
        const Vec2 uv{converted.surface.u_min() + (converted.surface.u_max() - converted.surface.u_min()) * u, v_min};
        EXPECT_TRUE(inside_trim(converted.trim, uv)) << "(" << uv.x << ", " << uv.y << ")";
        EXPECT_NEAR(evaluate_point(converted.surface, uv.x, uv.y).y, 0.0, 1e-12);
    }
}

}  // namespace
}  // namespace lamina
