// The STEP/IGES importer against OpenCASCADE itself: the same solids and
// faces, the same volumes, and clear errors for files that are not models.
#include "daemon/cad_import/cad_import.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRep_Tool.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Writer.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gp_Ax2.hxx>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/error.hpp"
#include "core/nurbs/surface_eval.hpp"
#include "tests/daemon/cad_import/support/occt_reference.hpp"

namespace lamina {
namespace {

const std::string kShared = LAMINA_SHARED_DIR "/models/";

std::string temp_path(const std::string& name) {
    auto dir = std::filesystem::temp_directory_path() / "lamina_cad_import_test";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

std::string write_step(const TopoDS_Shape& shape, const std::string& name) {
    const std::string path = temp_path(name);
    STEPControl_Writer writer;
    writer.Transfer(shape, STEPControl_AsIs);
    EXPECT_EQ(writer.Write(path.c_str()), IFSelect_RetDone);
    return path;
}

int count(const TopoDS_Shape& shape, TopAbs_ShapeEnum kind) {
    int n = 0;
    for (TopExp_Explorer e(shape, kind); e.More(); e.Next()) ++n;
    return n;
}

TEST(CadImport, SharedStepModelsHaveTheSolidsAndFacesOpenCascadeReports) {
    for (const char* file : {"occt_screw.step", "occt_linkrods.step", "axom_boxed_sphere.step",
                             "pythonocc_as1-oc-214.stp"}) {
        SCOPED_TRACE(file);
        const std::string path = kShared + file;
        const TopoDS_Shape reference = occt_reference::read_shape(path);
        const CadImport imported = import_cad_file(path);
        ASSERT_EQ(static_cast<int>(imported.model.bodies.size()), count(reference, TopAbs_SOLID));
        int faces = 0;
        for (const Body& body : imported.model.bodies) faces += static_cast<int>(body.faces.size());
        EXPECT_EQ(faces, count(reference, TopAbs_FACE));
        for (const ImportedSolidReport& solid : imported.solids) {
            SCOPED_TRACE(solid.name);
            EXPECT_TRUE(solid.closed);
            EXPECT_GT(solid.occt_volume_mm3, 0);
            EXPECT_NEAR(solid.lamina_volume_mm3, solid.occt_volume_mm3, 0.02 * solid.occt_volume_mm3);
        }
    }
}

// boxed_sphere (written by Rhino) stores pcurves up to 0.06 mm away from the
// 3D edges they stand for, while the 3D edges lie on the surfaces within
// 3e-5 mm: the trim loops must follow the edges, or neighbouring faces do not
// meet and the sections stay open.
TEST(CadImport, TrimLoopsFollowTheSolidsEdgesEvenWhereTheFilesPcurvesStray) {
    const std::string path = kShared + "axom_boxed_sphere.step";
    const double chord = 0.002;
    const CadImport imported = import_cad_file(path, {chord});
    const TopoDS_Shape shape = occt_reference::read_shape(path);
    TopExp_Explorer solid(shape, TopAbs_SOLID);
    ASSERT_TRUE(solid.More());
    const Body& body = imported.model.bodies.at(0);
    double worst = 0;
    std::size_t f = 0;
    for (TopExp_Explorer e(solid.Current(), TopAbs_FACE); e.More(); e.Next(), ++f) {
        std::vector<std::pair<Vec3, Vec3>> image;  // the trim loops on the surface, as chords
        for (const TrimLoop& loop : body.faces.at(f).trim)
            for (std::size_t i = 0; i < loop.size(); ++i) {
                const Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
                image.emplace_back(evaluate_point(body.faces[f].surface, a.x, a.y),
                                   evaluate_point(body.faces[f].surface, b.x, b.y));
            }
        for (TopExp_Explorer edges(e.Current(), TopAbs_EDGE); edges.More(); edges.Next()) {
            const TopoDS_Edge& edge = TopoDS::Edge(edges.Current());
            if (BRep_Tool::Degenerated(edge)) continue;
            const BRepAdaptor_Curve curve(edge);
            for (int k = 1; k < 8; ++k) {
                const gp_Pnt q = curve.Value(curve.FirstParameter() + (curve.LastParameter() - curve.FirstParameter()) * k / 8);
                double nearest = 1e300;
                const Vec3 x{q.X(), q.Y(), q.Z()};
                for (const auto& [a, b] : image) {
                    const Vec3 ab = b - a;
                    const double t = dot(ab, ab) > 0 ? std::clamp(dot(x - a, ab) / dot(ab, ab), 0.0, 1.0) : 0.0;
                    nearest = std::min(nearest, distance(x, a + ab * t));
                }
                worst = std::max(worst, nearest);
                if (nearest > 2 * chord)
                    ADD_FAILURE() << "face " << f << ": edge point (" << q.X() << ", " << q.Y() << ", " << q.Z()
                                  << ") is " << nearest << " mm from the trim";
            }
        }
    }
    // Trim points lie on the edges; between them the edge is within the chord.
    EXPECT_LT(worst, 2 * chord);
}

TEST(CadImport, IgesSurfaceModelsAreSewnIntoBodies) {
    for (const char* file : {"occt_hammer.iges", "occt_bearing.iges"}) {
        SCOPED_TRACE(file);
        const std::string path = kShared + file;
        const TopoDS_Shape reference = occt_reference::read_shape(path);
        const CadImport imported = import_cad_file(path);
        ASSERT_FALSE(imported.model.bodies.empty());
        int faces = 0;
        for (const Body& body : imported.model.bodies) faces += static_cast<int>(body.faces.size());
        EXPECT_EQ(faces, count(reference, TopAbs_FACE));
        for (const ImportedSolidReport& solid : imported.solids) {
            if (!solid.closed) {
                bool warned = false;
                for (const auto& w : imported.warnings) warned |= w.find("not closed") != std::string::npos;
                EXPECT_TRUE(warned) << solid.name << " is open but no warning names it";
            }
        }
    }
}

// occt_hammer.iges comes in 38,907 mm tall. Not a unit bug: its global
// section declares millimetres (unit flag 2, "MM", model scale 1) and its
// coordinates run to ~3.9e4 of them (the declared maximum coordinate is
// 1000); OpenCASCADE, converting to its default unit (XSTEP.cascade.unit =
// mm), reads the same size, and so does Lamina.
TEST(CadImport, IgesHammerKeepsTheMillimetreSizeItsGlobalSectionDeclares) {
    const std::string path = kShared + "occt_hammer.iges";
    IGESControl_Reader reader;
    ASSERT_EQ(reader.ReadFile(path.c_str()), IFSelect_RetDone);
    const IGESData_GlobalSection& global = reader.IGESModel()->GlobalSection();
    EXPECT_EQ(global.UnitFlag(), 2) << "millimetres";
    EXPECT_DOUBLE_EQ(global.Scale(), 1.0);
    EXPECT_DOUBLE_EQ(global.UnitValue(), 1.0) << "one file unit is one millimetre";
    reader.TransferRoots();
    Bnd_Box occt_box;
    BRepBndLib::Add(reader.OneShape(), occt_box);
    double x0, y0, z0, x1, y1, z1;
    occt_box.Get(x0, y0, z0, x1, y1, z1);
    const CadImport imported = import_cad_file(path);
    double lo = 1e300, hi = -1e300;
    for (const Body& body : imported.model.bodies)
        for (const Face& face : body.faces)
            for (int i = 0; i <= 8; ++i)
                for (int j = 0; j <= 8; ++j) {
                    const NurbsSurface& s = face.surface;
                    const double z = evaluate_point(s, s.u_min() + (s.u_max() - s.u_min()) * i / 8,
                                                    s.v_min() + (s.v_max() - s.v_min()) * j / 8).z;
                    lo = std::min(lo, z), hi = std::max(hi, z);
                }
    EXPECT_GT(z1 - z0, 3.8e4) << "OpenCASCADE's own height, mm";
    EXPECT_NEAR(hi - lo, z1 - z0, 0.02 * (z1 - z0)) << "Lamina's height matches OpenCASCADE's";
}

TEST(CadImport, AnalyticSolidsWrittenByOpenCascadeComeBackWithTheirExactVolume) {
    using std::numbers::pi;
    struct Case {
        std::string name;
        TopoDS_Shape shape;
        double volume;
        int faces;
    };
    const std::vector<Case> cases{
        {"sphere.step", BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 20), 20).Shape(), 4.0 / 3 * pi * 8000, 1},
        {"torus.step", BRepPrimAPI_MakeTorus(gp_Ax2(gp_Pnt(0, 0, 5), gp::DZ()), 20, 5).Shape(),
         2 * pi * pi * 20 * 25, 1},
        {"cylinder.step",
         BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(-30, 0, 10), gp::DX()), 10, 60).Shape(),
         pi * 100 * 60, 3},
        {"cone.step", BRepPrimAPI_MakeCone(20, 0, 30).Shape(), pi * 400 * 30 / 3, 2},
        {"box.step", BRepPrimAPI_MakeBox(40, 30, 20).Shape(), 40 * 30 * 20, 6},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const CadImport imported = import_cad_file(write_step(c.shape, c.name));
        ASSERT_EQ(imported.model.bodies.size(), 1u);
        EXPECT_EQ(static_cast<int>(imported.model.bodies[0].faces.size()), c.faces);
        EXPECT_NEAR(imported.solids[0].occt_volume_mm3, c.volume, 1e-3 * c.volume);
        EXPECT_NEAR(imported.solids[0].lamina_volume_mm3, c.volume, 0.01 * c.volume);
        EXPECT_TRUE(imported.warnings.empty()) << imported.warnings.front();
    }
}

TEST(CadImport, FusedSpheresAreCheckedAgainstTheirTrueVolume) {
    // Two r = 15 spheres 20 mm apart: the lens-shaped union, 26,180 mm³.
    const TopoDS_Shape fused =
        BRepAlgoAPI_Fuse(BRepPrimAPI_MakeSphere(gp_Pnt(-10, 0, 15), 15).Shape(),
                         BRepPrimAPI_MakeSphere(gp_Pnt(10, 0, 15), 15).Shape())
            .Shape();
    const double r = 15, d = 20;
    const double cap = std::numbers::pi * std::pow(r - d / 2, 2) * (2 * r + d / 2) / 3;
    const double exact = 2 * (4.0 / 3 * std::numbers::pi * r * r * r) - 2 * cap;
    const CadImport imported = import_cad_file(write_step(fused, "fused.step"));
    ASSERT_EQ(imported.solids.size(), 1u);
    const ImportedSolidReport& solid = imported.solids[0];
    const bool lamina_right = std::abs(solid.lamina_volume_mm3 - exact) < 0.02 * exact;
    bool warned = false;
    for (const auto& w : imported.warnings) warned |= w.find("wrong side") != std::string::npos;
    // Whatever OpenCASCADE's round trip did, Lamina sees the true solid.
    EXPECT_TRUE(lamina_right) << "lamina " << solid.lamina_volume_mm3 << " exact " << exact;
    if (std::abs(solid.occt_volume_mm3 - exact) > 0.01 * exact) {
        // OpenCASCADE 7.6 brings this solid back half-trimmed (12,043 mm³):
        // Lamina must say so, not print it silently.
        EXPECT_TRUE(warned) << "OpenCASCADE: " << solid.occt_volume_mm3 << " mm³, and no warning";
    }
}

TEST(CadImport, TruncatedStepIsRefusedWithTheFileNamed) {
    std::ifstream in(kShared + "occt_screw.step", std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string path = temp_path("truncated.step");
    std::ofstream(path, std::ios::binary) << text.substr(0, text.size() / 3);
    try {
        const CadImport imported = import_cad_file(path);
        // OpenCASCADE may recover some entities from a truncated file; then
        // what it recovered must at least be reported as not a closed solid.
        bool closed_solid = !imported.solids.empty() && imported.solids[0].closed &&
                            imported.warnings.empty();
        EXPECT_FALSE(closed_solid) << "a truncated file imported as if it were whole";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("truncated.step"), std::string::npos) << e.what();
    }
}

TEST(CadImport, StepWithoutSolidIsRefused) {
    const std::string path = write_step(BRepBuilderAPI_MakeVertex(gp_Pnt(1, 2, 3)).Shape(), "vertex.step");
    try {
        import_cad_file(path);
        FAIL() << "a STEP file holding only a point was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("vertex.step"), std::string::npos) << e.what();
    }
}

TEST(CadImport, MissingFileAndWrongExtensionAreRefused) {
    EXPECT_THROW(import_cad_file(temp_path("nothing-here.step")), InputError);
    EXPECT_THROW(import_cad_file(temp_path("model.obj")), InputError);
    EXPECT_TRUE(is_cad_file("A.STEP"));
    EXPECT_TRUE(is_cad_file("b.igs"));
    EXPECT_FALSE(is_cad_file("c.json"));
}

}  // namespace
}  // namespace lamina
