// OpenCASCADE's reading and sectioning of a CAD file (see occt_reference.hpp).
#include "tests/daemon/cad_import/support/occt_reference.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAlgoAPI_Section.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <GCPnts_QuasiUniformDeflection.hxx>
#include <IGESControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <ShapeAnalysis_FreeBounds.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_HSequenceOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Pln.hxx>

#include <algorithm>
#include <cctype>
#include <memory>
#include <stdexcept>

namespace lamina::occt_reference {
namespace {

bool is_iges(const std::string& path) {
    std::string lower = path;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
    return lower.ends_with(".iges") || lower.ends_with(".igs");
}

// The wire's edges' points joined into one loop.
Loop wire_loop(BRepTools_WireExplorer edges, double chord) {
    Loop loop;
    for (; edges.More(); edges.Next()) {
        const std::vector<Vec2> run = edge_points(edges.Current(), chord);
        loop.insert(loop.end(), run.begin(), run.end());
    }
    return loop;
}

}  // namespace

TopoDS_Shape read_shape(const std::string& path) {
    std::unique_ptr<XSControl_Reader> reader;
    if (is_iges(path))
        reader = std::make_unique<IGESControl_Reader>();
    else
        reader = std::make_unique<STEPControl_Reader>();
    if (reader->ReadFile(path.c_str()) != IFSelect_RetDone || reader->TransferRoots() == 0)
        throw std::runtime_error("OpenCASCADE cannot read '" + path + "'");
    return reader->OneShape();
}

std::vector<Vec2> edge_points(const TopoDS_Edge& edge, double chord) {
    BRepAdaptor_Curve curve(edge);
    GCPnts_QuasiUniformDeflection points(curve, chord);
    std::vector<Vec2> run;
    for (int k = 1; k <= points.NbPoints(); ++k) run.push_back({points.Value(k).X(), points.Value(k).Y()});
    if (edge.Orientation() == TopAbs_REVERSED) std::reverse(run.begin(), run.end());
    return run;
}

std::vector<Loop> section_loops(const TopoDS_Shape& solid, double z, double chord) {
    BRepAlgoAPI_Section section(solid, gp_Pln(gp_Pnt(0, 0, z), gp::DZ()), Standard_False);
    section.SetNonDestructive(Standard_True);
    section.ComputePCurveOn1(Standard_False);
    // The intersection lines as OpenCASCADE walks them (points on the face and
    // the plane): their B-spline approximation can be off, e.g. a straight
    // chord 0.03 mm from boxed_sphere's corner blend at z = -3.52.
    section.Approximation(Standard_False);
    section.Build();
    std::vector<Loop> loops;
    if (!section.IsDone()) return loops;
    Handle(TopTools_HSequenceOfShape) edges = new TopTools_HSequenceOfShape;
    for (TopExp_Explorer e(section.Shape(), TopAbs_EDGE); e.More(); e.Next()) edges->Append(e.Current());
    if (edges->IsEmpty()) return loops;
    Handle(TopTools_HSequenceOfShape) wires;
    ShapeAnalysis_FreeBounds::ConnectEdgesToWires(edges, 1e-5, Standard_False, wires);
    if (wires.IsNull()) return loops;
    for (int i = 1; i <= wires->Length(); ++i) {
        Loop loop = wire_loop(BRepTools_WireExplorer(TopoDS::Wire(wires->Value(i))), chord);
        if (loop.size() >= 3) loops.push_back(std::move(loop));
    }
    return loops;
}

std::vector<Loop> face_loops(const TopoDS_Face& face, double chord) {
    std::vector<Loop> loops;
    for (TopExp_Explorer w(face, TopAbs_WIRE); w.More(); w.Next()) {
        Loop loop = wire_loop(BRepTools_WireExplorer(TopoDS::Wire(w.Current()), face), chord);
        if (loop.size() >= 3) loops.push_back(std::move(loop));
    }
    return loops;
}

}  // namespace lamina::occt_reference
