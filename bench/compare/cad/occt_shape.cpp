// OpenCASCADE's view of a shared STEP model (see occt_shape.hpp).
#include "bench/compare/cad/occt_shape.hpp"

#include "bench/compare/lib/clipper_rings.hpp"
#include "tests/daemon/cad_import/support/occt_reference.hpp"

#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <gp_Pln.hxx>
#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lamina::compare {
namespace {

using occt_reference::Loop;
constexpr double kPlanarSide = 2e-4;  // the closure at a planar height: sections this far below and above
constexpr double kTouchArtifact = 0.01;  // mm²: see OcctShape::section

// The material of one solid at z: its loops filled even-odd.
ClipperLib::Paths solid_material(const TopoDS_Shape& solid, double z, double chord) {
    ClipperLib::Clipper fill;
    for (const Loop& l : occt_reference::section_loops(solid, z, chord)) fill.AddPath(to_clipper(l), ClipperLib::ptSubject, true);
    ClipperLib::Paths filled;
    fill.Execute(ClipperLib::ctUnion, filled, ClipperLib::pftEvenOdd, ClipperLib::pftEvenOdd);
    return filled;
}

// The union of the pieces; where two solids touch, their loops coincide and
// leave slivers between the two discretisations: a closing (grow, shrink)
// by a few chords heals them without moving any real boundary.
ClipperLib::Paths united(const ClipperLib::Paths& pieces, double closing_mm) {
    ClipperLib::Clipper uni;
    uni.AddPaths(pieces, ClipperLib::ptSubject, true);
    ClipperLib::Paths all, grown, out;
    uni.Execute(ClipperLib::ctUnion, all, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    ClipperLib::ClipperOffset grow;
    grow.AddPaths(all, ClipperLib::jtMiter, ClipperLib::etClosedPolygon);
    grow.Execute(grown, closing_mm * kClipperScale);
    ClipperLib::ClipperOffset shrink;
    shrink.AddPaths(grown, ClipperLib::jtMiter, ClipperLib::etClosedPolygon);
    shrink.Execute(out, -closing_mm * kClipperScale);
    return out;
}

std::vector<Region> regions_of_material(const ClipperLib::Paths& material) {
    ClipperLib::Clipper c;
    c.AddPaths(material, ClipperLib::ptSubject, true);
    ClipperLib::PolyTree tree;
    c.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    return regions_of(static_cast<const ClipperLib::PolyNode&>(tree));
}

ClipperLib::Paths region_paths(const Region& r) {
    ClipperLib::Paths paths{to_clipper(r.outer)};
    for (const Ring& h : r.holes) paths.push_back(to_clipper(h));
    return paths;
}

bool horizontal_plane(const TopoDS_Face& face, double& z) {
    BRepAdaptor_Surface surface(face);
    if (surface.GetType() != GeomAbs_Plane) return false;
    const gp_Pln plane = surface.Plane();
    if (std::abs(plane.Axis().Direction().Z()) < 1 - 1e-9) return false;
    z = plane.Location().Z();
    return true;
}

// A planar face's area in the plane: its wires' loops filled even-odd.
ClipperLib::Paths face_area(const TopoDS_Face& face, double chord) {
    ClipperLib::Clipper fill;
    for (const Loop& loop : occt_reference::face_loops(face, chord)) fill.AddPath(to_clipper(loop), ClipperLib::ptSubject, true);
    ClipperLib::Paths filled;
    fill.Execute(ClipperLib::ctUnion, filled, ClipperLib::pftEvenOdd, ClipperLib::pftEvenOdd);
    return filled;
}

}  // namespace

struct OcctShape::Impl {
    TopoDS_Shape shape;
    std::vector<TopoDS_Shape> solids;  // the shape itself when it has none
};

OcctShape::OcctShape(const std::string& path) : impl_(std::make_unique<Impl>()) {
    Message::DefaultMessenger()->ChangePrinters().Clear();
    impl_->shape = occt_reference::read_shape(path);
    for (TopExp_Explorer e(impl_->shape, TopAbs_SOLID); e.More(); e.Next()) impl_->solids.push_back(e.Current());
    if (impl_->solids.empty()) impl_->solids.push_back(impl_->shape);
}

OcctShape::~OcctShape() = default;

Box3 OcctShape::bounds() const {
    Bnd_Box box;
    BRepBndLib::AddOptimal(impl_->shape, box, Standard_False, Standard_False);
    double x0, y0, z0, x1, y1, z1;
    box.Get(x0, y0, z0, x1, y1, z1);
    Box3 b;
    b.min = {x0, y0, z0};
    b.max = {x1, y1, z1};
    return b;
}

int OcctShape::solid_count() const { return static_cast<int>(impl_->solids.size()); }

std::vector<double> OcctShape::horizontal_face_heights() const {
    std::vector<double> heights;
    for (TopExp_Explorer e(impl_->shape, TopAbs_FACE); e.More(); e.Next()) {
        double z = 0;
        if (horizontal_plane(TopoDS::Face(e.Current()), z)) heights.push_back(z);
    }
    std::sort(heights.begin(), heights.end());
    std::vector<double> distinct;
    for (double z : heights)
        if (distinct.empty() || z - distinct.back() > 1e-6) distinct.push_back(z);
    return distinct;
}

PolygonSection OcctShape::section(double z, double chord) const {
    std::vector<TopoDS_Face> faces_in_plane;
    for (TopExp_Explorer e(impl_->shape, TopAbs_FACE); e.More(); e.Next()) {
        double fz = 0;
        if (horizontal_plane(TopoDS::Face(e.Current()), fz) && std::abs(fz - z) <= 1e-6)
            faces_in_plane.push_back(TopoDS::Face(e.Current()));
    }
    ClipperLib::Paths pieces;
    const std::vector<double> planes = faces_in_plane.empty() ? std::vector<double>{z}
                                                              : std::vector<double>{z - kPlanarSide, z + kPlanarSide};
    for (double at : planes)
        for (const TopoDS_Shape& solid : impl_->solids) {
            const ClipperLib::Paths material = solid_material(solid, at, chord);
            pieces.insert(pieces.end(), material.begin(), material.end());
        }
    PolygonSection out;
    out.z = z;
    out.regions = regions_of_material(united(pieces, 5 * chord + (faces_in_plane.empty() ? 0 : kPlanarSide)));
    if (faces_in_plane.empty()) return out;
    ClipperLib::Paths in_plane;
    for (const TopoDS_Face& f : faces_in_plane) {
        const ClipperLib::Paths a = face_area(f, chord);
        in_plane.insert(in_plane.end(), a.begin(), a.end());
    }
    std::vector<Region> kept;
    for (Region& r : out.regions) {
        ClipperLib::Clipper common;
        common.AddPaths(region_paths(r), ClipperLib::ptSubject, true);
        common.AddPaths(in_plane, ClipperLib::ptClip, true);
        ClipperLib::Paths overlap;
        common.Execute(ClipperLib::ctIntersection, overlap, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
        double area = 0;
        for (const auto& p : overlap) area += std::abs(ClipperLib::Area(p));
        r.planar = area / (kClipperScale * kClipperScale) > 1e-6;
        // A small piece without a planar face is where a curved face touches
        // the plane at a point (a pole): the sections beside the plane give it
        // an area of order kPlanarSide · radius; in the plane it has none.
        std::erase_if(r.holes, [](const Ring& h) { return std::abs(ClipperLib::Area(to_clipper(h))) < kTouchArtifact * kClipperScale * kClipperScale; });
        if (r.planar || std::abs(ClipperLib::Area(to_clipper(r.outer))) >= kTouchArtifact * kClipperScale * kClipperScale)
            kept.push_back(std::move(r));
    }
    out.regions = std::move(kept);
    return out;
}

std::vector<Triangle> OcctShape::mesh(double chord) const {
    BRepTools::Clean(impl_->shape);
    BRepMesh_IncrementalMesh mesher(impl_->shape, chord, Standard_False, 0.5, Standard_False);
    std::vector<Triangle> triangles;
    for (TopExp_Explorer e(impl_->shape, TopAbs_FACE); e.More(); e.Next()) {
        const TopoDS_Face& face = TopoDS::Face(e.Current());
        TopLoc_Location location;
        const Handle(Poly_Triangulation) t = BRep_Tool::Triangulation(face, location);
        if (t.IsNull()) continue;
        const gp_Trsf move = location.Transformation();
        // Snapped to a 1 nm grid, so that the nodes two faces share on an
        // edge, evaluated once per face, weld into one vertex.
        auto snap = [](double v) { return std::round(v * 1e6) / 1e6; };
        auto node = [&](int i) {
            const gp_Pnt p = t->Node(i).Transformed(move);
            return Vec3{snap(p.X()), snap(p.Y()), snap(p.Z())};
        };
        const bool reversed = face.Orientation() == TopAbs_REVERSED;
        for (int k = 1; k <= t->NbTriangles(); ++k) {
            int a = 0, b = 0, c = 0;
            t->Triangle(k).Get(a, b, c);
            if (reversed) std::swap(b, c);
            triangles.push_back({node(a), node(b), node(c)});
        }
    }
    return triangles;
}

}  // namespace lamina::compare
