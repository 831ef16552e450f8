// OpenCASCADE face → Lamina Face (see face_conversion.hpp).
//
// Surfaces: planes, cylinders, cones, spheres, tori, revolutions and
// extrusions are first restricted to the face's (u, v) box (they may be
// infinite), then converted exactly by GeomConvert; offset and other surfaces
// that have no exact B-spline form are approximated within the trim chord
// error. Conversion may change the parametrisation (a circle's angle becomes a
// rational parameter), so trim points are mapped through 3D onto the new
// surface whenever the parameters differ (ParameterMap).
#include "daemon/cad_import/face_conversion.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_QuasiUniformDeflection.hxx>
#include <Geom2d_Curve.hxx>
#include <GeomConvert.hxx>
#include <GeomConvert_ApproxSurface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Geom_Surface.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <Precision.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Wire.hxx>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "core/error.hpp"
#include "core/geometry/ring_area.hpp"

namespace lamina::cad {
namespace {

Handle(Geom_BSplineSurface) to_bspline(const Handle(Geom_Surface)& surface, double u0, double u1,
                                       double v0, double v1, double tolerance,
                                       const std::string& where) {
    Handle(Geom_BSplineSurface) bspline = Handle(Geom_BSplineSurface)::DownCast(surface);
    if (!bspline.IsNull()) {
        bspline = Handle(Geom_BSplineSurface)::DownCast(bspline->Copy());
    } else {
        Handle(Geom_Surface) bounded = surface;
        if (!surface->IsKind(STANDARD_TYPE(Geom_RectangularTrimmedSurface)))
            bounded = new Geom_RectangularTrimmedSurface(surface, u0, u1, v0, v1);
        try {
            bspline = GeomConvert::SurfaceToBSplineSurface(bounded);
        } catch (const Standard_Failure&) {
            bspline.Nullify();
        }
        if (bspline.IsNull()) {
            GeomConvert_ApproxSurface approx(bounded, tolerance, GeomAbs_C1, GeomAbs_C1, 9, 9,
                                             200, 0);
            if (!approx.HasResult())
                throw InputError(where + ": its surface cannot be converted to a B-spline");
            bspline = approx.Surface();
        }
    }
    if (bspline->IsUPeriodic()) bspline->SetUNotPeriodic();
    if (bspline->IsVPeriodic()) bspline->SetVNotPeriodic();
    return bspline;
}

std::vector<double> flat_knots(const TColStd_Array1OfReal& knots,
                               const TColStd_Array1OfInteger& multiplicities) {
    std::vector<double> flat;
    for (int i = knots.Lower(); i <= knots.Upper(); ++i)
        for (int m = 0; m < multiplicities(i); ++m) flat.push_back(knots(i));
    return flat;
}

// A border row or column of the control net whose points all lie within a
// hair of each other is a pole or an apex collapsed to one point; the
// conversion leaves them scattered by rounding (1e-11 mm at the cone's apex),
// enough to give Ss there a length of 1e-9 of St and a normal pointing
// anywhere, which turned the apex's touch upside down. Such points are made
// one (their mean), so the derivative along the pole is exactly zero.
void collapse_poles(NurbsSurface& s) {
    double size = 0;
    for (const WeightedPoint& p : s.control_points) size = std::max({size, std::abs(p.point.x), std::abs(p.point.y), std::abs(p.point.z)});
    const double hair = 1e-9 * std::max(1.0, size);
    auto collapse = [&](int count, auto&& at) {
        Vec3 mean{};
        for (int k = 0; k < count; ++k) mean = mean + at(k).point;
        mean = mean / static_cast<double>(count);
        for (int k = 0; k < count; ++k)
            if (distance(at(k).point, mean) > hair) return;
        for (int k = 0; k < count; ++k) at(k).point = mean;
    };
    for (int i : {0, s.rows - 1}) collapse(s.cols, [&](int j) -> WeightedPoint& { return s.cp(i, j); });
    for (int j : {0, s.cols - 1}) collapse(s.rows, [&](int i) -> WeightedPoint& { return s.cp(i, j); });
}

NurbsSurface to_lamina_surface(const Handle(Geom_BSplineSurface)& s) {
    NurbsSurface out;
    out.degree_u = s->UDegree();
    out.degree_v = s->VDegree();
    TColStd_Array1OfReal uk(1, s->NbUKnots()), vk(1, s->NbVKnots());
    TColStd_Array1OfInteger um(1, s->NbUKnots()), vm(1, s->NbVKnots());
    s->UKnots(uk);
    s->VKnots(vk);
    s->UMultiplicities(um);
    s->VMultiplicities(vm);
    out.knots_u = flat_knots(uk, um);
    out.knots_v = flat_knots(vk, vm);
    out.rows = s->NbUPoles();
    out.cols = s->NbVPoles();
    out.control_points.resize(static_cast<std::size_t>(out.rows * out.cols));
    for (int i = 0; i < out.rows; ++i) {
        for (int j = 0; j < out.cols; ++j) {
            const gp_Pnt p = s->Pole(i + 1, j + 1);
            out.cp(i, j) = WeightedPoint{{p.X(), p.Y(), p.Z()}, s->Weight(i + 1, j + 1)};
        }
    }
    collapse_poles(out);
    return out;
}

// Parameters along an edge at which its 3D chord error stays within `chord`.
std::vector<double> edge_parameters(const TopoDS_Edge& edge, double first, double last,
                                    double chord) {
    std::vector<double> params;
    if (!BRep_Tool::Degenerated(edge)) {
        BRepAdaptor_Curve curve(edge);
        GCPnts_QuasiUniformDeflection sampler(curve, chord, first, last);
        if (sampler.IsDone() && sampler.NbPoints() >= 2) {
            for (int i = 1; i <= sampler.NbPoints(); ++i) params.push_back(sampler.Parameter(i));
            return params;
        }
    }
    const int steps = 16;  // degenerate edge (a pole): a straight run in (u, v)
    for (int i = 0; i <= steps; ++i) params.push_back(first + (last - first) * i / steps);
    return params;
}

bool same_parametrisation(const Handle(Geom_Surface)& original,
                          const Handle(Geom_BSplineSurface)& converted, double u0, double u1,
                          double v0, double v1) {
    for (int i = 0; i <= 4; ++i) {
        for (int j = 0; j <= 4; ++j) {
            const double u = u0 + (u1 - u0) * i / 4, v = v0 + (v1 - v0) * j / 4;
            if (original->Value(u, v).Distance(converted->Value(u, v)) > 1e-9) return false;
        }
    }
    return true;
}

// Exact conversion of an elementary surface (or a revolution or extrusion)
// re-parametrises each direction on its own: S(u, v) = B(f(u), g(v)) with f
// and g monotone. The map tabulates f and g from interior points (where the
// projection onto B is unambiguous), pins the ends to B's domain, and polishes
// each mapped point by a projection started from the tabulated guess, so a
// point on a seam never jumps to the other side.
class ParameterMap {
public:
    ParameterMap(const Handle(Geom_Surface)& original, const Handle(Geom_BSplineSurface)& converted,
                 double u0, double u1, double v0, double v1)
        : original_(original), projector_(new ShapeAnalysis_Surface(converted)),
          u0_(u0), u1_(u1), v0_(v0), v1_(v1) {
        identity_ = same_parametrisation(original, converted, u0, u1, v0, v1);
        if (identity_) return;
        converted->Bounds(bu0_, bu1_, bv0_, bv1_);
        const double um = (u0 + u1) / 2, vm = (v0 + v1) / 2;
        f_ = tabulate(u0, u1, bu0_, bu1_, [&](double u) { return original->Value(u, vm); }, true);
        g_ = tabulate(v0, v1, bv0_, bv1_, [&](double v) { return original->Value(um, v); }, false);
    }

    gp_Pnt2d map(gp_Pnt2d uv) const {
        if (identity_) return uv;
        const gp_Pnt2d guess(lookup(f_, u0_, u1_, uv.X()), lookup(g_, v0_, v1_, uv.Y()));
        const gp_Pnt p = original_->Value(uv.X(), uv.Y());
        const gp_Pnt2d polished = projector_->NextValueOfUV(guess, p, 1e-9, -1.0);
        // Keep the guess where the polish wandered (a pole or a seam).
        gp_Pnt2d mapped =
            polished.Distance(guess) < 1e-3 * (1 + std::abs(guess.X()) + std::abs(guess.Y())) ? polished
                                                                                               : guess;
        // A point on the box's border stays exactly on the converted
        // domain's border: each map is monotone, ends on ends. Near a pole
        // the projection is ill-conditioned (the cone's apex edge came out
        // up to 8e-6 inside v_max, so samples at the apex fell outside the
        // trim and the apex touch was lost).
        const auto pin = [](double x, double a, double b, double ba, double bb, double y) {
            const double hair = 1e-9 * std::max(1.0, b - a);
            if (std::abs(x - a) <= hair) return ba;
            if (std::abs(x - b) <= hair) return bb;
            return y;
        };
        return {pin(uv.X(), u0_, u1_, bu0_, bu1_, mapped.X()), pin(uv.Y(), v0_, v1_, bv0_, bv1_, mapped.Y())};
    }

private:
    static constexpr int kSamples = 256;

    template <class Point>
    std::vector<double> tabulate(double a, double b, double ba, double bb, Point point,
                                 bool along_u) const {
        std::vector<double> table(kSamples + 1);
        table.front() = ba;
        table.back() = bb;
        for (int i = 1; i < kSamples; ++i) {
            const gp_Pnt2d uv = projector_->ValueOfUV(point(a + (b - a) * i / kSamples), 1e-9);
            table[static_cast<std::size_t>(i)] = along_u ? uv.X() : uv.Y();
        }
        return table;
    }

    static double lookup(const std::vector<double>& table, double a, double b, double x) {
        if (b <= a) return table.front();
        double t = (x - a) / (b - a) * kSamples;
        t = std::clamp(t, 0.0, static_cast<double>(kSamples));
        const auto i = std::min(static_cast<std::size_t>(t), static_cast<std::size_t>(kSamples - 1));
        const double frac = t - static_cast<double>(i);
        return table[i] + (table[i + 1] - table[i]) * frac;
    }

    Handle(Geom_Surface) original_;
    Handle(ShapeAnalysis_Surface) projector_;
    double u0_, u1_, v0_, v1_;
    double bu0_ = 0, bu1_ = 1, bv0_ = 0, bv1_ = 1;  // the converted surface's domain
    bool identity_ = true;
    std::vector<double> f_, g_;
};

// The face's (u, v) points along one edge of a wire. The edge's pcurve is
// the first answer; but some writers (Rhino, for one) store pcurves looser
// than their 3D edges — boxed_sphere's stray 0.06 mm from the edge they
// trim, while the 3D edge lies on the surface within 3e-5 mm — and the
// shared 3D edge is what makes neighbouring faces meet. So wherever the
// pcurve's image on the surface strays from the 3D edge by more than a
// quarter of the chord error, the 3D point is projected onto the surface
// (started from the pcurve's point, kept on the same period of a closed
// direction) and used instead, if it is closer.
class EdgeTrace {
public:
    EdgeTrace(const Handle(Geom_Surface)& surface, double chord)
        : surface_(surface), projector_(new ShapeAnalysis_Surface(surface)), limit_(chord / 4) {}

    gp_Pnt2d uv_at(const Handle(Geom2d_Curve)& pcurve, const BRepAdaptor_Curve* curve,
                   double t) const {
        gp_Pnt2d uv = pcurve->Value(t);
        if (curve == nullptr) return uv;
        const gp_Pnt target = curve->Value(t);
        const double off = surface_->Value(uv.X(), uv.Y()).Distance(target);
        if (off <= limit_) return uv;
        gp_Pnt2d projected = projector_->NextValueOfUV(uv, target, limit_ / 10, -1.0);
        projected = same_period(projected, uv);
        return surface_->Value(projected.X(), projected.Y()).Distance(target) < off ? projected : uv;
    }

private:
    gp_Pnt2d same_period(gp_Pnt2d p, gp_Pnt2d near) const {
        double u = p.X(), v = p.Y();
        if (surface_->IsUPeriodic()) u += surface_->UPeriod() * std::round((near.X() - u) / surface_->UPeriod());
        if (surface_->IsVPeriodic()) v += surface_->VPeriod() * std::round((near.Y() - v) / surface_->VPeriod());
        return {u, v};
    }

    Handle(Geom_Surface) surface_;
    Handle(ShapeAnalysis_Surface) projector_;
    double limit_;
};

}  // namespace

namespace {

struct WireLoop {
    TrimLoop points;  // in the original surface's (u, v)
    bool outer = false;
};

// Loop points that lie on the (u, v) box's border in 3D, within `hair` mm,
// are put exactly on it. The pcurves of one wire meet only within the
// edges' tolerance: linkrods' fillet under the bar has its edge along the
// bar's bottom face 7e-9 inside the v_min where the next edge's pcurve ends
// (the box's border), so the fillet's border row of samples, on that edge
// and in the plane of the bar's bottom, fell outside the trim and the ring's
// outer contour broke there. Each point moves to the nearer border of a
// direction only (on a closed surface both ends of it are the same seam).
void snap_to_box(const Handle(Geom_Surface)& surface, double u0, double u1, double v0, double v1,
                 double hair, TrimLoop& points) {
    for (Vec2& p : points) {
        const gp_Pnt at = surface->Value(p.x, p.y);
        const double u = std::abs(p.x - u0) <= std::abs(p.x - u1) ? u0 : u1;
        const double v = std::abs(p.y - v0) <= std::abs(p.y - v1) ? v0 : v1;
        if (p.x != u && at.Distance(surface->Value(u, p.y)) <= hair) p.x = u;
        if (p.y != v && at.Distance(surface->Value(p.x, v)) <= hair) p.y = v;
    }
}

// The face's wires as closed (u, v) loops of the original surface.
std::vector<WireLoop> trace_wires(const TopoDS_Face& face, const Handle(Geom_Surface)& surface,
                                  double chord, const std::string& where) {
    const EdgeTrace trace(surface, chord);
    const TopoDS_Wire outer = BRepTools::OuterWire(face);
    std::vector<WireLoop> loops;
    for (TopExp_Explorer w(face, TopAbs_WIRE); w.More(); w.Next()) {
        const TopoDS_Wire wire = TopoDS::Wire(w.Current());
        WireLoop loop{{}, wire.IsSame(outer)};
        for (BRepTools_WireExplorer e(wire, face); e.More(); e.Next()) {
            const TopoDS_Edge edge = e.Current();
            double first, last;
            Handle(Geom2d_Curve) pcurve = BRep_Tool::CurveOnSurface(edge, face, first, last);
            if (pcurve.IsNull()) throw InputError(where + ": an edge has no curve on the face");
            std::vector<double> params = edge_parameters(edge, first, last, chord);
            if (edge.Orientation() == TopAbs_REVERSED) std::reverse(params.begin(), params.end());
            std::optional<BRepAdaptor_Curve> curve;
            if (!BRep_Tool::Degenerated(edge) && BRep_Tool::IsGeometric(edge)) curve.emplace(edge);
            for (std::size_t k = 0; k + 1 < params.size(); ++k) {  // the last point starts the next edge
                const gp_Pnt2d uv = trace.uv_at(pcurve, curve ? &*curve : nullptr, params[k]);
                const Vec2 q{uv.X(), uv.Y()};
                if (loop.points.empty() || distance(loop.points.back(), q) > 1e-12) loop.points.push_back(q);
            }
        }
        TrimLoop& points = loop.points;
        if (points.size() >= 2 && distance(points.front(), points.back()) <= 1e-12) points.pop_back();
        if (points.size() >= 3) loops.push_back(std::move(loop));
    }
    return loops;
}

}  // namespace

Face convert_face(const TopoDS_Face& face, double chord, const std::string& where,
                  SurfaceExtent extent) {
    Handle(Geom_Surface) surface = BRep_Tool::Surface(face);
    if (surface.IsNull()) throw InputError(where + ": the face has no surface");
    std::vector<WireLoop> wires = trace_wires(face, surface, chord, where);
    double u0, u1, v0, v1;
    BRepTools::UVBounds(face, u0, u1, v0, v1);
    // A loop taken from the 3D edges may reach beyond the pcurves' box (never
    // beyond one period of a closed direction).
    double lu0 = u0, lu1 = u1, lv0 = v0, lv1 = v1;
    for (const WireLoop& wire : wires)
        for (const Vec2& p : wire.points) {
            lu0 = std::min(lu0, p.x), lu1 = std::max(lu1, p.x);
            lv0 = std::min(lv0, p.y), lv1 = std::max(lv1, p.y);
        }
    if (!surface->IsUPeriodic() || lu1 - lu0 <= surface->UPeriod()) u0 = lu0, u1 = lu1;
    if (!surface->IsVPeriodic() || lv1 - lv0 <= surface->VPeriod()) v0 = lv0, v1 = lv1;
    if (extent == SurfaceExtent::whole_surface) {
        double su0, su1, sv0, sv1;
        surface->Bounds(su0, su1, sv0, sv1);
        if (surface->IsUPeriodic()) u1 = u0 + surface->UPeriod();
        else if (!Precision::IsInfinite(su0) && !Precision::IsInfinite(su1)) u0 = su0, u1 = su1;
        if (surface->IsVPeriodic()) v1 = v0 + surface->VPeriod();
        else if (!Precision::IsInfinite(sv0) && !Precision::IsInfinite(sv1)) v0 = sv0, v1 = sv1;
    }
    for (WireLoop& wire : wires) snap_to_box(surface, u0, u1, v0, v1, chord / 100, wire.points);
    Handle(Geom_BSplineSurface) bspline = to_bspline(surface, u0, u1, v0, v1, chord, where);
    const ParameterMap parameters(surface, bspline, u0, u1, v0, v1);

    Face out;
    out.surface = to_lamina_surface(bspline);
    out.reversed = face.Orientation() == TopAbs_REVERSED;
    std::vector<TrimLoop> holes;
    for (const WireLoop& wire : wires) {
        TrimLoop loop;
        for (const Vec2& p : wire.points) {
            const gp_Pnt2d uv = parameters.map(gp_Pnt2d(p.x, p.y));
            const Vec2 q{uv.X(), uv.Y()};
            if (loop.empty() || distance(loop.back(), q) > 1e-12) loop.push_back(q);
        }
        if (loop.size() >= 2 && distance(loop.front(), loop.back()) <= 1e-12) loop.pop_back();
        if (loop.size() < 3) continue;
        const double area = signed_area(loop);
        if ((wire.outer && area < 0) || (!wire.outer && area > 0)) std::reverse(loop.begin(), loop.end());
        if (wire.outer)
            out.trim.insert(out.trim.begin(), std::move(loop));
        else
            holes.push_back(std::move(loop));
    }
    for (auto& h : holes) out.trim.push_back(std::move(h));
    if (!out.trim.empty() && signed_area(out.trim.front()) < 0)
        throw InputError(where + ": the face has holes but no outer loop");
    return out;
}

}  // namespace lamina::cad
