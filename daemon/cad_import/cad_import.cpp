// STEP/IGES → Model (see cad_import.hpp): read with OpenCASCADE, find the
// solids (or sew loose faces into shells), convert every face, and check each
// solid: closed, positive volume, and the volume Lamina's trimmed faces bound
// against OpenCASCADE's own, so a face trimmed on the wrong side is reported.
#include "daemon/cad_import/cad_import.hpp"

#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepGProp.hxx>
#include <BRepLib.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/error.hpp"
#include "core/import/trimmed_volume.hpp"
#include "daemon/cad_import/face_conversion.hpp"
#include "daemon/cad_import/step_face_senses.hpp"

namespace lamina {
namespace {

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

struct ReadShape {
    std::unique_ptr<XSControl_Reader> reader;
    TopoDS_Shape shape;
    bool is_step = false;
};

// OpenCASCADE reports progress and parse errors on stdout; Lamina reports
// what matters itself, in one clear line, so the kernel's printers are muted.
void silence_open_cascade() {
    static const bool silenced = [] {
        Message::DefaultMessenger()->ChangePrinters().Clear();
        return true;
    }();
    (void)silenced;
}

ReadShape read_shape(const std::string& path) {
    silence_open_cascade();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw InputError("cannot read '" + path + "': no such file");
    const std::string ext = lower_extension(path);
    std::unique_ptr<XSControl_Reader> reader;
    if (ext == ".step" || ext == ".stp")
        reader = std::make_unique<STEPControl_Reader>();
    else
        reader = std::make_unique<IGESControl_Reader>();
    if (reader->ReadFile(path.c_str()) != IFSelect_RetDone)
        throw InputError("'" + path + "': not a readable " +
                         std::string(ext == ".step" || ext == ".stp" ? "STEP" : "IGES") +
                         " file (truncated or malformed)");
    if (reader->TransferRoots() == 0)
        throw InputError("'" + path + "': the file holds no shape that can be transferred");
    TopoDS_Shape shape = reader->OneShape();
    if (shape.IsNull()) throw InputError("'" + path + "': the file holds no shape");
    const bool is_step = ext == ".step" || ext == ".stp";
    return {std::move(reader), shape, is_step};
}

// The face taken to the other side of its one loop: the whole domain with
// that loop as a hole, and the normal turned back to the one the file gave.
void trim_to_other_side(Face& face) {
    const NurbsSurface& s = face.surface;
    TrimLoop domain{{s.u_min(), s.v_min()}, {s.u_max(), s.v_min()}, {s.u_max(), s.v_max()}, {s.u_min(), s.v_max()}};
    for (TrimLoop& loop : face.trim) std::reverse(loop.begin(), loop.end());
    face.trim.insert(face.trim.begin(), std::move(domain));
    face.reversed = !face.reversed;
}

int count(const TopoDS_Shape& shape, TopAbs_ShapeEnum kind) {
    int n = 0;
    for (TopExp_Explorer e(shape, kind); e.More(); e.Next()) ++n;
    return n;
}

// Every non-degenerate edge bounded by exactly two faces of the shape.
bool is_closed(const TopoDS_Shape& shape) {
    TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
    TopExp::MapShapesAndAncestors(shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
    for (int i = 1; i <= edge_faces.Extent(); ++i) {
        const TopoDS_Edge& edge = TopoDS::Edge(edge_faces.FindKey(i));
        if (BRep_Tool::Degenerated(edge)) continue;
        if (edge_faces.FindFromIndex(i).Extent() < 2) return false;
    }
    return true;
}

// Loose faces (an IGES surface model): sew them into shells, and make a
// solid of every shell that closes.
std::vector<TopoDS_Shape> sew_into_solids(const TopoDS_Shape& shape, const std::string& path,
                                          std::vector<std::string>& warnings) {
    BRepBuilderAPI_Sewing sewing(1e-3);
    sewing.Load(shape);
    sewing.Perform();
    const TopoDS_Shape sewn = sewing.SewedShape();
    std::vector<TopoDS_Shape> bodies;
    int index = 0;
    for (TopExp_Explorer e(sewn, TopAbs_SHELL); e.More(); e.Next(), ++index) {
        const TopoDS_Shell shell = TopoDS::Shell(e.Current());
        if (!is_closed(shell)) {
            warnings.push_back("'" + path + "': shell " + std::to_string(index) +
                               " is not closed after sewing: imported as an open body");
            bodies.push_back(shell);
            continue;
        }
        BRepBuilderAPI_MakeSolid make(shell);
        TopoDS_Solid solid = make.Solid();
        BRepLib::OrientClosedSolid(solid);
        bodies.push_back(solid);
    }
    if (bodies.empty() && count(sewn, TopAbs_FACE) > 0) {
        warnings.push_back("'" + path + "': its faces could not be sewn into a shell; imported as one open body");
        bodies.push_back(sewn);
    }
    return bodies;
}

// Faces OpenCASCADE turned against the file's face sense, while the rest of
// their shell agrees with the file, are trimmed on the wrong side of their
// loops: Lamina follows the file (one-loop faces; others are only warned of).
void retrim_faces_against_file(Body& body, const std::string& name, const std::vector<int>& against_file,
                               const std::vector<TopoDS_Face>& occt_faces, int first_face,
                               const CadImportOptions& options, std::vector<std::string>& warnings) {
    for (int index : against_file) {
        Face& face = body.faces[static_cast<std::size_t>(index)];
        if (face.trim.size() != 1) {
            warnings.push_back("body '" + name + "' face " + std::to_string(index) +
                               ": OpenCASCADE turned it against the file's face sense: it may be trimmed on the wrong side");
            continue;
        }
        face = cad::convert_face(occt_faces[static_cast<std::size_t>(index - first_face)], options.trim_chord_error_mm,
                                 "body '" + name + "' face " + std::to_string(index), cad::SurfaceExtent::whole_surface);
        trim_to_other_side(face);
        warnings.push_back("body '" + name + "' face " + std::to_string(index) +
                           ": OpenCASCADE turned it against the file's face sense and trimmed it on the "
                           "wrong side of its loops; Lamina follows the file");
    }
}

}  // namespace

bool is_cad_file(const std::string& path) {
    const std::string ext = lower_extension(path);
    return ext == ".step" || ext == ".stp" || ext == ".iges" || ext == ".igs";
}

CadImport import_cad_file(const std::string& path, const CadImportOptions& options) {
    if (!is_cad_file(path))
        throw InputError("'" + path + "': not a STEP or IGES file (.step .stp .iges .igs)");
    CadImport result;
    try {
        const ReadShape read = read_shape(path);
        const TopoDS_Shape& shape = read.shape;
        std::vector<TopoDS_Shape> bodies;
        for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next()) bodies.push_back(e.Current());
        if (bodies.empty()) {
            for (TopExp_Explorer e(shape, TopAbs_SHELL); e.More(); e.Next()) {
                const bool closed = is_closed(e.Current());
                if (!closed)
                    result.warnings.push_back("'" + path + "': shell " +
                                              std::to_string(bodies.size()) +
                                              " is not closed: imported as an open body");
                bodies.push_back(e.Current());
            }
        }
        if (bodies.empty() && count(shape, TopAbs_FACE) > 0)
            bodies = sew_into_solids(shape, path, result.warnings);
        if (bodies.empty()) throw InputError("'" + path + "': the file holds no solid, shell or face");

        for (std::size_t b = 0; b < bodies.size(); ++b) {
            const std::string name = std::filesystem::path(path).stem().string() + "#" + std::to_string(b);
            Body body;
            body.name = name;
            int face_index = 0;
            // The face-sense check is made shell by shell: a void's shell is
            // turned over as a whole (BREP_WITH_VOIDS), which is the solid's
            // orientation, not a wrong trim; single faces turned against the
            // rest of their shell are.
            std::vector<TopoDS_Shape> shells;
            for (TopExp_Explorer s(bodies[b], TopAbs_SHELL); s.More(); s.Next()) shells.push_back(s.Current());
            if (shells.empty()) shells.push_back(bodies[b]);
            for (const TopoDS_Shape& shell : shells) {
                std::vector<int> against_file;  // faces OpenCASCADE turned against the file's sense
                std::vector<TopoDS_Face> occt_faces;
                int with_sense = 0;
                for (TopExp_Explorer f(shell, TopAbs_FACE); f.More(); f.Next(), ++face_index) {
                    const TopoDS_Face occt_face = TopoDS::Face(f.Current());
                    const std::string where = "'" + path + "' body '" + name + "' face " + std::to_string(face_index);
                    body.faces.push_back(cad::convert_face(occt_face, options.trim_chord_error_mm, where));
                    occt_faces.push_back(occt_face);
                    if (!read.is_step) continue;
                    if (const auto same_sense = cad::step_same_sense(*read.reader, occt_face)) {
                        ++with_sense;
                        if (*same_sense != (occt_face.Orientation() == TopAbs_FORWARD))
                            against_file.push_back(face_index);
                    }
                }
                const int first_face = face_index - static_cast<int>(occt_faces.size());
                if (!against_file.empty() && static_cast<int>(against_file.size()) < with_sense)
                    retrim_faces_against_file(body, name, against_file, occt_faces, first_face, options,
                                              result.warnings);
            }
            ImportedSolidReport report;
            report.name = name;
            report.face_count = face_index;
            report.closed = is_closed(bodies[b]);
            GProp_GProps props;
            BRepGProp::VolumeProperties(bodies[b], props);
            report.occt_volume_mm3 = props.Mass();
            report.lamina_volume_mm3 = trimmed_body_volume(body);
            if (!report.closed)
                result.warnings.push_back("body '" + name + "' is not closed: it will slice to open contours");
            if (report.closed && report.occt_volume_mm3 <= 0)
                result.warnings.push_back("body '" + name + "' has non-positive volume " +
                                          std::to_string(report.occt_volume_mm3) +
                                          " mm³: its faces are oriented inwards");
            const double scale = std::max(std::abs(report.occt_volume_mm3), 1e-9);
            if (report.closed &&
                std::abs(report.lamina_volume_mm3 - report.occt_volume_mm3) > 0.02 * scale)
                result.warnings.push_back(
                    "body '" + name + "': its trimmed faces bound " +
                    std::to_string(report.lamina_volume_mm3) + " mm³ but the solid is " +
                    std::to_string(report.occt_volume_mm3) +
                    " mm³ by OpenCASCADE's count: a face looks trimmed on the wrong side");
            result.solids.push_back(report);
            result.model.bodies.push_back(std::move(body));
        }
    } catch (const Standard_Failure& failure) {
        std::ostringstream message;
        message << "'" << path << "': OpenCASCADE failed: " << failure.GetMessageString();
        throw InputError(message.str());
    }
    return result;
}

}  // namespace lamina
