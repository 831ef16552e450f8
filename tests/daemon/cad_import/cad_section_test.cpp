// Imported CAD models slice like the solid they describe: at ten heights per
// model, Lamina's regions agree with OpenCASCADE's exact plane section of the
// same shape (BRepAlgoAPI_Section, non-destructive, as the oracle) — the same
// number of loops, every point of each within τ of the other (symmetric
// Hausdorff), and the same area within the τ-band of the loops. At the
// heights of the models' horizontal planar faces (bottoms, tops, steps: the
// heights where trimmed planes lie exactly in the slice plane) the layer is
// the closure of the cross-section — the union of the sections a hair below
// and above and of the faces in the plane themselves — and every region that
// holds such a face is flagged planar.
#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gtest/gtest.h>
#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>

#include "core/geometry/box.hpp"
#include "core/slice/layer_slicer.hpp"
#include "core/slice/patch_index.hpp"
#include "daemon/cad_import/cad_import.hpp"
#include "tests/daemon/cad_import/support/occt_reference.hpp"

namespace lamina {
namespace {

using Loop = std::vector<Vec2>;
constexpr double kScale = 1e6;  // Clipper integer units per mm

// The bounding box of a Clipper loop, in mm.
Box2 bounds(const ClipperLib::Path& loop) {
    Box2 box;
    for (const ClipperLib::IntPoint& p : loop)
        box.add({static_cast<double>(p.X) / kScale, static_cast<double>(p.Y) / kScale});
    return box;
}

ClipperLib::Path to_path(const Loop& loop) {
    ClipperLib::Path path;
    for (Vec2 p : loop) path.push_back({std::llround(p.x * kScale), std::llround(p.y * kScale)});
    return path;
}

// The union over solids of each solid's section (even-odd within a solid).
// Where two solids touch, their section loops coincide and the polygon union
// leaves slivers between the two discretisations: a closing by a tenth of τ
// (grow, then shrink) heals them without moving any real boundary.
ClipperLib::Paths exact_union(const std::vector<std::vector<Loop>>& per_solid, double tolerance) {
    ClipperLib::Paths all;
    for (const auto& loops : per_solid) {
        ClipperLib::Clipper solid;
        for (const Loop& l : loops) solid.AddPath(to_path(l), ClipperLib::ptSubject, true);
        ClipperLib::Paths filled;
        solid.Execute(ClipperLib::ctUnion, filled, ClipperLib::pftEvenOdd, ClipperLib::pftEvenOdd);
        all.insert(all.end(), filled.begin(), filled.end());
    }
    ClipperLib::Clipper uni;
    uni.AddPaths(all, ClipperLib::ptSubject, true);
    ClipperLib::Paths united, grown, out;
    uni.Execute(ClipperLib::ctUnion, united, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    const double closing = tolerance / 10 * kScale;
    ClipperLib::ClipperOffset grow;
    grow.AddPaths(united, ClipperLib::jtMiter, ClipperLib::etClosedPolygon);
    grow.Execute(grown, closing);
    ClipperLib::ClipperOffset shrink;
    shrink.AddPaths(grown, ClipperLib::jtMiter, ClipperLib::etClosedPolygon);
    shrink.Execute(out, -closing);
    return out;
}

double area(const ClipperLib::Paths& paths) {
    double a = 0;
    for (const auto& p : paths) a += ClipperLib::Area(p);
    return a / (kScale * kScale);
}

Vec2 to_mm(const ClipperLib::IntPoint& p);

double perimeter(const ClipperLib::Paths& paths) {
    double length = 0;
    for (const auto& p : paths)
        for (std::size_t i = 0; i < p.size(); ++i) {
            const auto& a = p[i];
            const auto& b = p[(i + 1) % p.size()];
            length += distance(to_mm(a), to_mm(b));
        }
    return length;
}

Vec2 to_mm(const ClipperLib::IntPoint& p) {
    return {static_cast<double>(p.X) / kScale, static_cast<double>(p.Y) / kScale};
}

double point_to_rings(Vec2 q, const ClipperLib::Paths& rings) {
    double best = 1e300;
    for (const auto& ring : rings)
        for (std::size_t i = 0; i < ring.size(); ++i) {
            const Vec2 a = to_mm(ring[i]);
            const Vec2 b = to_mm(ring[(i + 1) % ring.size()]);
            const Vec2 ab = b - a;
            const double len2 = dot(ab, ab);
            const double t = len2 > 0 ? std::clamp(dot(q - a, ab) / len2, 0.0, 1.0) : 0;
            best = std::min(best, distance(q, a + ab * t));
        }
    return best;
}

struct FarthestPoint {
    double distance = 0;
    Vec2 where;
};

FarthestPoint one_way(const ClipperLib::Paths& from, const ClipperLib::Paths& to) {
    FarthestPoint worst;
    for (const auto& ring : from)
        for (std::size_t i = 0; i < ring.size(); ++i) {
            // Probe vertices and edge midpoints.
            const Vec2 a = to_mm(ring[i]);
            const Vec2 b = to_mm(ring[(i + 1) % ring.size()]);
            for (Vec2 q : {a, (a + b) / 2}) {
                const double d = point_to_rings(q, to);
                if (d > worst.distance) worst = {d, q};
            }
        }
    return worst;
}

struct Case {
    const char* file;
    double tolerance;
};

class CadSection : public ::testing::TestWithParam<Case> {};

TEST_P(CadSection, RegionsAgreeWithOpenCascadeAtTenHeights) {
    const Case c = GetParam();
    const std::string path = std::string(LAMINA_SHARED_DIR "/models/") + c.file;
    const CadImport imported = import_cad_file(path, {c.tolerance / 10});
    const TopoDS_Shape shape = occt_reference::read_shape(path);
    std::vector<TopoDS_Shape> solids;
    for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next()) solids.push_back(e.Current());
    ASSERT_FALSE(solids.empty()) << "the oracle needs solids";
    Bnd_Box box;
    BRepBndLib::Add(shape, box);
    double x0, y0, z0, x1, y1, z1;
    box.Get(x0, y0, z0, x1, y1, z1);

    SliceSettings settings;
    settings.tolerance_mm = c.tolerance;
    settings.layer_height_mm = std::min(0.2, (z1 - z0) / 20);
    const PatchIndex index = PatchIndex::build(imported.model, settings);
    for (int k = 0; k < 10; ++k) {
        // Heights off the grid of round numbers, so the oracle's section is regular.
        const double z = z0 + (z1 - z0) * (k + 0.5 + 0.0137) / 10.25;
        SCOPED_TRACE("z = " + std::to_string(z));
        std::vector<std::vector<Loop>> per_solid;
        for (const TopoDS_Shape& s : solids) per_solid.push_back(occt_reference::section_loops(s, z, c.tolerance / 20));
        const ClipperLib::Paths exact = exact_union(per_solid, c.tolerance);
        const Layer layer = slice_layer(index, z, settings);
        ClipperLib::Paths lamina;
        for (const Region& r : layer.regions) {
            lamina.push_back(to_path(r.outer));
            for (const Ring& h : r.holes) lamina.push_back(to_path(h));
        }
        EXPECT_EQ(lamina.size(), exact.size()) << "loops";
        if (lamina.empty() || exact.empty()) continue;
        const FarthestPoint from_lamina = one_way(lamina, exact), from_exact = one_way(exact, lamina);
        const FarthestPoint& far = from_lamina.distance > from_exact.distance ? from_lamina : from_exact;
        EXPECT_LE(far.distance, c.tolerance)
            << "symmetric Hausdorff, farthest at (" << far.where.x << ", " << far.where.y << ") on "
            << (&far == &from_lamina ? "Lamina's" : "the exact") << " boundary";
        EXPECT_NEAR(area(lamina), area(exact), 2 * c.tolerance * perimeter(exact)) << "area";
    }
}

// The z of a face lying in a horizontal plane.
bool horizontal_plane(const TopoDS_Face& face, double& z) {
    BRepAdaptor_Surface surface(face);
    if (surface.GetType() != GeomAbs_Plane) return false;
    const gp_Pln plane = surface.Plane();
    if (std::abs(plane.Axis().Direction().Z()) < 1 - 1e-9) return false;
    z = plane.Location().Z();
    return true;
}

// Heights are the model's horizontal-face heights; `only` keeps those listed
// (empty: all), `except` drops those listed (within 1e-5 mm). `hair`: how far
// beside the plane the oracle's two sections are taken. It must exceed the
// OpenCASCADE tolerances of the edges lying in the plane: within them the
// section runs along those edges as well (AS1's bolts at z = 30, tolerances
// up to 2.8e-5 mm: at z ± 1e-6 each bolt's section was its head's annulus,
// the hole included, on both sides, instead of its shaft's disc below and its
// head's disc above, so the plate's holes stayed open). Yet a sphere's pole
// a hair beside the plane must stay a loop narrower than τ (boxed_sphere's,
// whose edge tolerances are 0.06 mm): 1e-6 unless the case says otherwise.
struct PlanarCase {
    const char* file;
    double tolerance;
    std::vector<double> except;
    std::vector<double> only;
    double hair = 1e-6;
};

void PrintTo(const PlanarCase& c, std::ostream* out) { *out << c.file; }

bool listed(const std::vector<double>& list, double z) {
    return std::any_of(list.begin(), list.end(), [z](double l) { return std::abs(l - z) <= 1e-5; });
}

class CadPlanarSection : public ::testing::TestWithParam<PlanarCase> {};

TEST_P(CadPlanarSection, PlanarFacesInTheSlicePlaneGiveTheirPlanarRegion) {
    const PlanarCase c = GetParam();
    const std::string path = std::string(LAMINA_SHARED_DIR "/models/") + c.file;
    const CadImport imported = import_cad_file(path, {c.tolerance / 10});
    const TopoDS_Shape shape = occt_reference::read_shape(path);
    std::vector<TopoDS_Shape> solids;
    for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next()) solids.push_back(e.Current());
    std::vector<std::pair<double, TopoDS_Face>> flat;
    for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) {
        double z = 0;
        if (horizontal_plane(TopoDS::Face(e.Current()), z)) flat.emplace_back(z, TopoDS::Face(e.Current()));
    }
    std::vector<double> heights;
    for (const auto& [z, face] : flat) heights.push_back(z);
    std::sort(heights.begin(), heights.end());
    heights.erase(std::unique(heights.begin(), heights.end(), [](double a, double b) { return b - a <= 1e-6; }),
                  heights.end());
    ASSERT_FALSE(heights.empty()) << "the model has horizontal planar faces";
    if (heights.size() > 6) {  // the lowest, the highest and four between
        std::vector<double> kept;
        for (std::size_t k = 0; k < 6; ++k) kept.push_back(heights[k * (heights.size() - 1) / 5]);
        heights = kept;
    }
    std::erase_if(heights, [&](double z) { return listed(c.except, z) || (!c.only.empty() && !listed(c.only, z)); });
    ASSERT_FALSE(heights.empty()) << "heights to test";
    SliceSettings settings;
    settings.tolerance_mm = c.tolerance;
    settings.layer_height_mm = 0.2;
    const PatchIndex index = PatchIndex::build(imported.model, settings);
    const double hair = c.hair;  // the sections beside the plane: the closure
    for (double z : heights) {
        SCOPED_TRACE("z = " + std::to_string(z));
        std::vector<std::vector<Loop>> pieces;
        for (const TopoDS_Shape& s : solids)
            for (double at : {z - hair, z + hair}) pieces.push_back(occt_reference::section_loops(s, at, c.tolerance / 20));
        ClipperLib::Paths faces_in_plane;
        for (const auto& [fz, face] : flat) {
            if (std::abs(fz - z) > 1e-6) continue;
            pieces.push_back(occt_reference::face_loops(face, c.tolerance / 20));
            const ClipperLib::Paths one = exact_union({pieces.back()}, c.tolerance);
            faces_in_plane.insert(faces_in_plane.end(), one.begin(), one.end());
        }
        ClipperLib::Paths exact = exact_union(pieces, c.tolerance);
        const Layer layer = slice_layer(index, z, settings);
        // A loop of the sections beside the plane narrower than τ is a point
        // where the surface touches the plane (boxed_sphere's sphere poles at
        // z = ±5: a circle of radius √(2R · hair) ≈ 3 µm): the layer gives a
        // touch there, not a region.
        std::erase_if(exact, [&](const ClipperLib::Path& loop) {
            const Box2 box = bounds(loop);
            if (distance(box.min, box.max) >= c.tolerance) return false;
            const Vec2 centre = (box.min + box.max) * 0.5;
            const bool touched = std::any_of(layer.touches.begin(), layer.touches.end(), [&](const Touch& t) {
                return std::any_of(t.points.begin(), t.points.end(),
                                   [&](Vec2 p) { return distance(p, centre) <= c.tolerance; });
            });
            EXPECT_TRUE(touched) << "a touch at (" << centre.x << ", " << centre.y << ")";
            return true;
        });
        ClipperLib::Paths lamina;
        for (const Region& r : layer.regions) {
            lamina.push_back(to_path(r.outer));
            for (const Ring& h : r.holes) lamina.push_back(to_path(h));
            ClipperLib::Clipper common;
            common.AddPath(to_path(r.outer), ClipperLib::ptSubject, true);
            common.AddPaths(faces_in_plane, ClipperLib::ptClip, true);
            ClipperLib::Paths overlap;
            common.Execute(ClipperLib::ctIntersection, overlap, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
            if (area(overlap) > 1e-3) {
                EXPECT_TRUE(r.planar) << "a region holding a face in the plane is planar";
            }
        }
        ASSERT_FALSE(lamina.empty()) << "a face lies in the plane: the layer is not empty";
        EXPECT_EQ(lamina.size(), exact.size()) << "loops";
        const FarthestPoint from_lamina = one_way(lamina, exact), from_exact = one_way(exact, lamina);
        const FarthestPoint& far = from_lamina.distance > from_exact.distance ? from_lamina : from_exact;
        EXPECT_LE(far.distance, c.tolerance)
            << "symmetric Hausdorff, farthest at (" << far.where.x << ", " << far.where.y << ") on "
            << (&far == &from_lamina ? "Lamina's" : "the exact") << " boundary";
        EXPECT_NEAR(std::abs(area(lamina)), std::abs(area(exact)), 2 * c.tolerance * perimeter(exact)) << "area";
    }
}

std::string planar_case_name(const ::testing::TestParamInfo<PlanarCase>& test) {
    std::string name = test.param.file;
    std::replace_if(name.begin(), name.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); }, '_');
    return name;
}

// Every horizontal-face height of the four models (up to six each). They
// used to fail (issue 7): linkrods' top faces at z = 2 (the rounded top
// edges' contours, along which the normals point straight up, came out
// clockwise and the union filled the holes: their side now comes from just
// below the plane), its bar bottom at z = 0.474931 (the fillets' trim edge
// ran 7e-9 inside their domain's border: pinned to it at import) and bar top
// at z = 1.474931 (the fillets along the bar are tangent to its top inside
// their patches and give no crossing: the rings' contours, open at the bar's
// corners, are closed along the bar top's edge), boxed_sphere's face at 3.5,
// and AS1's plate top at z = 30 (the oracle's sections now a hair of 1e-4
// beside the plane; Lamina's answer was right).
INSTANTIATE_TEST_SUITE_P(SharedStepModels, CadPlanarSection,
                         ::testing::Values(PlanarCase{"occt_screw.step", 0.02, {}, {}},
                                           PlanarCase{"occt_linkrods.step", 0.02, {}, {}},
                                           PlanarCase{"axom_boxed_sphere.step", 0.02, {}, {}},
                                           PlanarCase{"pythonocc_as1-oc-214.stp", 0.05, {}, {}, 1e-4}),
                         planar_case_name);

std::string case_name(const ::testing::TestParamInfo<Case>& test) {
    std::string name = test.param.file;
    std::replace_if(name.begin(), name.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); }, '_');
    return name;
}

// boxed_sphere: Rhino's pcurves stray 0.06 mm from the 3D edges (trims follow
// the edges); AS1: an assembly of touching bodies (shared boundaries merge).
INSTANTIATE_TEST_SUITE_P(SharedStepModels, CadSection,
                         ::testing::Values(Case{"occt_screw.step", 0.02}, Case{"occt_linkrods.step", 0.02},
                                           Case{"axom_boxed_sphere.step", 0.02},
                                           Case{"pythonocc_as1-oc-214.stp", 0.05}),
                         case_name);

}  // namespace
}  // namespace lamina
