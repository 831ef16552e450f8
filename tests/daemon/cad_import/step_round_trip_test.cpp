// The analytic example solids written out as STEP by OpenCASCADE and read
// back by Lamina's importer slice like the native models (issue 7). Each
// solid of core/model/examples.hpp is built again from OpenCASCADE's own
// primitives with the same dimensions and placement (BRepPrimAPI_MakeSphere,
// Torus, Cone, Cylinder, Box; a fuse for the one-body stepped part, a cut for
// the hollow sphere, a compound for the two spheres), written with
// STEPControl_Writer, imported with import_cad_file, and sliced at its touch
// heights and at ordinary heights. The layers must agree with the layers of
// the native NURBS model (the same builder calls as core/model/examples.cpp,
// whose JSON files examples/models/*.json are): the same number of regions
// and holes, the same touch features (type and material side), the same
// planar flags, a symmetric Hausdorff distance between the two ≤ 2τ (each is
// within τ of the exact section) and areas within the 2τ-band. The import
// must keep every solid and face OpenCASCADE reports, and check clean.
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRep_Builder.hxx>
#include <STEPControl_Writer.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Ax2.hxx>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <unordered_map>

#include "core/nurbs/builders.hpp"
#include "core/slice/layer_slicer.hpp"
#include "core/slice/patch_index.hpp"
#include "daemon/cad_import/cad_import.hpp"
#include "tests/daemon/cad_import/support/occt_reference.hpp"

namespace lamina {
namespace {

constexpr double kTau = 0.02;

struct RoundTrip {
    std::string name;
    std::function<Model()> native;        // as core/model/examples.cpp builds it
    std::function<TopoDS_Shape()> occt;   // the same solid from OpenCASCADE primitives
    std::vector<double> touch_heights;    // touches and planar faces
    std::vector<double> ordinary_heights;
};

void PrintTo(const RoundTrip& trip, std::ostream* out) { *out << trip.name; }

Model of(std::vector<Body> bodies) {
    Model m;
    m.bodies = std::move(bodies);
    return m;
}

TopoDS_Shape compound(const std::vector<TopoDS_Shape>& shapes) {
    TopoDS_Compound c;
    BRep_Builder builder;
    builder.MakeCompound(c);
    for (const TopoDS_Shape& s : shapes) builder.Add(c, s);
    return c;
}

// The one-body stepped part: the two blocks fused, the coplanar pieces merged.
TopoDS_Shape occt_stepped_one_body() {
    const TopoDS_Shape base = BRepPrimAPI_MakeBox(gp_Pnt(-20, -20, 0), 40, 40, 10).Shape();
    const TopoDS_Shape top = BRepPrimAPI_MakeBox(gp_Pnt(-10, -10, 10), 20, 20, 10).Shape();
    ShapeUpgrade_UnifySameDomain unify(BRepAlgoAPI_Fuse(base, top).Shape(), Standard_True, Standard_True);
    unify.Build();
    return unify.Shape();
}

std::vector<RoundTrip> all_round_trips() {
    return {
        {"sphere", [] { return of({make_sphere({0, 0, 20}, 20)}); },
         [] { return BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 20), 20).Shape(); }, {0, 40}, {20, 33.1, 0.05, 39.95}},
        {"torus", [] { return of({make_torus({0, 0, 5}, 20, 5)}); },
         [] { return BRepPrimAPI_MakeTorus(gp_Ax2(gp_Pnt(0, 0, 5), gp::DZ()), 20, 5).Shape(); }, {0, 10},
         {5, 1.7, 9.95}},
        {"cone", [] { return of({make_cone({0, 0, 0}, 20, 30)}); },
         [] { return BRepPrimAPI_MakeCone(20, 0, 30).Shape(); }, {0, 30}, {12.9, 29.9}},
        {"cylinder", [] { return of({make_cylinder({-30, 0, 10}, {30, 0, 10}, 10)}); },
         [] { return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(-30, 0, 10), gp::DX()), 10, 60).Shape(); }, {0, 20},
         {10, 4.3, 19.9}},
        {"box", [] { return of({make_box({-20, -15, 0}, {20, 15, 20})}); },
         [] { return BRepPrimAPI_MakeBox(gp_Pnt(-20, -15, 0), 40, 30, 20).Shape(); }, {0, 20}, {9.1}},
        {"stepped_one_body", [] { return of({make_stepped_block({-20, -20, 0}, {40, 40, 10}, {20, 20, 10})}); },
         occt_stepped_one_body, {0, 10, 20}, {5.5, 14.5}},
        {"two_spheres",
         [] { return of({make_sphere({-10, 0, 15}, 15, "left"), make_sphere({10, 0, 15}, 15, "right")}); },
         [] {
             return compound({BRepPrimAPI_MakeSphere(gp_Pnt(-10, 0, 15), 15).Shape(),
                              BRepPrimAPI_MakeSphere(gp_Pnt(10, 0, 15), 15).Shape()});
         },
         {0, 30}, {15, 2.0}},
        {"hollow_sphere", [] { return of({make_hollow_sphere({0, 0, 20}, 20, 15)}); },
         [] {
             return BRepAlgoAPI_Cut(BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 20), 20).Shape(),
                                    BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 20), 15).Shape())
                 .Shape();
         },
         {0, 5, 35, 40}, {20, 12.3}},
    };
}

std::vector<RoundTrip> round_trips(const std::vector<std::string>& names) {
    std::vector<RoundTrip> out;
    for (const RoundTrip& trip : all_round_trips())
        if (std::find(names.begin(), names.end(), trip.name) != names.end()) out.push_back(trip);
    return out;
}

std::string write_step(const TopoDS_Shape& shape, const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "lamina_step_round_trip_test";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / (name + ".step")).string();
    STEPControl_Writer writer;
    EXPECT_EQ(writer.Transfer(shape, STEPControl_AsIs), IFSelect_RetDone);
    EXPECT_EQ(writer.Write(path.c_str()), IFSelect_RetDone);
    return path;
}

int count(const TopoDS_Shape& shape, TopAbs_ShapeEnum kind) {
    int n = 0;
    for (TopExp_Explorer e(shape, kind); e.More(); e.Next()) ++n;
    return n;
}

// The distance from points to a set of closed rings, through a grid of
// buckets one millimetre wide (each holding the edges that cross it).
class RingDistance {
public:
    explicit RingDistance(const std::vector<const Ring*>& rings) {
        for (const Ring* ring : rings)
            for (std::size_t i = 0; i < ring->size(); ++i) {
                const Vec2 a = (*ring)[i], b = (*ring)[(i + 1) % ring->size()];
                const std::size_t id = edges_.size();
                edges_.push_back({a, b});
                for (long long x = cell(std::min(a.x, b.x)); x <= cell(std::max(a.x, b.x)); ++x)
                    for (long long y = cell(std::min(a.y, b.y)); y <= cell(std::max(a.y, b.y)); ++y)
                        buckets_[key(x, y)].push_back(id);
            }
    }
    double operator()(Vec2 p) const {
        double best = 1e300;
        for (long long reach = 0; reach < 64; ++reach) {
            for (long long x = cell(p.x) - reach; x <= cell(p.x) + reach; ++x)
                for (long long y = cell(p.y) - reach; y <= cell(p.y) + reach; ++y) {
                    if (std::max(std::llabs(x - cell(p.x)), std::llabs(y - cell(p.y))) != reach) continue;
                    const auto found = buckets_.find(key(x, y));
                    if (found == buckets_.end()) continue;
                    for (std::size_t id : found->second) best = std::min(best, segment_distance(p, edges_[id]));
                }
            if (best <= static_cast<double>(reach)) return best;  // nothing nearer lies farther out
        }
        return best;
    }

private:
    static long long cell(double v) { return static_cast<long long>(std::floor(v)); }
    static long long key(long long x, long long y) { return x * 1000003LL + y; }
    static double segment_distance(Vec2 p, const std::pair<Vec2, Vec2>& e) {
        const Vec2 ab = e.second - e.first;
        const double len2 = dot(ab, ab);
        const double t = len2 > 0 ? std::clamp(dot(p - e.first, ab) / len2, 0.0, 1.0) : 0.0;
        return distance(p, e.first + ab * t);
    }
    std::vector<std::pair<Vec2, Vec2>> edges_;
    std::unordered_map<long long, std::vector<std::size_t>> buckets_;
};

std::vector<const Ring*> rings_of(const Layer& layer) {
    std::vector<const Ring*> rings;
    for (const Region& r : layer.regions) {
        rings.push_back(&r.outer);
        for (const Ring& h : r.holes) rings.push_back(&h);
    }
    return rings;
}

// Farthest vertex or edge midpoint of `from` from the rings of `to`.
double one_way(const std::vector<const Ring*>& from, const std::vector<const Ring*>& to) {
    const RingDistance distance_to(to);
    double worst = 0;
    for (const Ring* ring : from)
        for (std::size_t i = 0; i < ring->size(); ++i) {
            const Vec2 a = (*ring)[i], b = (*ring)[(i + 1) % ring->size()];
            worst = std::max({worst, distance_to(a), distance_to((a + b) / 2)});
        }
    return worst;
}

double shoelace(const Ring& ring) {
    double a = 0;
    for (std::size_t i = 0; i < ring.size(); ++i) a += cross(ring[i], ring[(i + 1) % ring.size()]);
    return a / 2;
}

double material_area(const Layer& layer) {
    double a = 0;
    for (const Region& r : layer.regions) {
        a += std::abs(shoelace(r.outer));
        for (const Ring& h : r.holes) a -= std::abs(shoelace(h));
    }
    return a;
}

double perimeter(const Layer& layer) {
    double length = 0;
    for (const Ring* ring : rings_of(layer))
        for (std::size_t i = 0; i < ring->size(); ++i) length += distance((*ring)[i], (*ring)[(i + 1) % ring->size()]);
    return length;
}

// The touch features as (type, side) → how many.
std::map<std::pair<int, int>, int> touch_kinds(const Layer& layer) {
    std::map<std::pair<int, int>, int> kinds;
    for (const Touch& t : layer.touches) ++kinds[{static_cast<int>(t.type), static_cast<int>(t.side)}];
    return kinds;
}

void expect_same_layer(const Layer& imported, const Layer& native) {
    ASSERT_EQ(imported.regions.size(), native.regions.size()) << "regions";
    std::vector<std::size_t> holes_imported, holes_native;
    int planar_imported = 0, planar_native = 0;
    for (const Region& r : imported.regions) holes_imported.push_back(r.holes.size()), planar_imported += r.planar;
    for (const Region& r : native.regions) holes_native.push_back(r.holes.size()), planar_native += r.planar;
    std::sort(holes_imported.begin(), holes_imported.end());
    std::sort(holes_native.begin(), holes_native.end());
    EXPECT_EQ(holes_imported, holes_native) << "holes per region";
    EXPECT_EQ(planar_imported, planar_native) << "planar regions";
    EXPECT_EQ(touch_kinds(imported), touch_kinds(native)) << "touch features (type, side)";
    if (native.regions.empty()) return;
    const auto a = rings_of(imported), b = rings_of(native);
    EXPECT_LE(std::max(one_way(a, b), one_way(b, a)), 2 * kTau) << "symmetric Hausdorff between the two";
    EXPECT_NEAR(material_area(imported), material_area(native), 2 * kTau * perimeter(native)) << "area";
}

class StepRoundTripImport : public ::testing::TestWithParam<RoundTrip> {};
class StepRoundTripLayers : public ::testing::TestWithParam<RoundTrip> {};

TEST_P(StepRoundTripImport, KeepsEverySolidAndFaceOpenCascadeReports) {
    const RoundTrip& c = GetParam();
    const std::string path = write_step(c.occt(), c.name);
    const TopoDS_Shape reference = occt_reference::read_shape(path);
    const CadImport imported = import_cad_file(path, {kTau / 10});
    ASSERT_EQ(static_cast<int>(imported.model.bodies.size()), count(reference, TopAbs_SOLID));
    EXPECT_EQ(imported.model.bodies.size(), c.native().bodies.size()) << "bodies of the native model";
    int faces = 0;
    for (const Body& body : imported.model.bodies) faces += static_cast<int>(body.faces.size());
    EXPECT_EQ(faces, count(reference, TopAbs_FACE));
    for (const ImportedSolidReport& solid : imported.solids) {
        SCOPED_TRACE(solid.name);
        EXPECT_TRUE(solid.closed);
        EXPECT_GT(solid.occt_volume_mm3, 0);
        EXPECT_NEAR(solid.lamina_volume_mm3, solid.occt_volume_mm3, 0.01 * solid.occt_volume_mm3);
    }
    EXPECT_TRUE(imported.warnings.empty()) << imported.warnings.front();
}

TEST_P(StepRoundTripLayers, AgreeWithTheNativeModelAtTouchAndOrdinaryHeights) {
    const RoundTrip& c = GetParam();
    const CadImport imported = import_cad_file(write_step(c.occt(), c.name), {kTau / 10});
    const SliceSettings settings{kTau, 0.2};
    const PatchIndex from_step = PatchIndex::build(imported.model, settings);
    const PatchIndex native = PatchIndex::build(c.native(), settings);
    std::vector<double> heights = c.touch_heights;
    heights.insert(heights.end(), c.ordinary_heights.begin(), c.ordinary_heights.end());
    for (double z : heights) {
        SCOPED_TRACE("z = " + std::to_string(z));
        expect_same_layer(slice_layer(from_step, z, settings), slice_layer(native, z, settings));
    }
}

std::string trip_name(const ::testing::TestParamInfo<RoundTrip>& trip) { return trip.param.name; }

INSTANTIATE_TEST_SUITE_P(ExampleSolids, StepRoundTripImport,
                         ::testing::ValuesIn(round_trips({"sphere", "torus", "cone", "cylinder", "box",
                                                          "stepped_one_body", "two_spheres", "hollow_sphere"})),
                         trip_name);
INSTANTIATE_TEST_SUITE_P(ExampleSolids, StepRoundTripLayers,
                         ::testing::ValuesIn(round_trips({"sphere", "torus", "cone", "cylinder", "box",
                                                          "stepped_one_body", "two_spheres", "hollow_sphere"})),
                         trip_name);

// Fixed to pass (each once known-failing): samples on a trim loop's edge (a
// seam at u = 2π, a pole at v = v_max) are kept (core/slice/trim_region); the
// face-sense check runs shell by shell (the hollow sphere's void); the torus's
// curve touches at z = 0 and 10 lie inside a Bezier span, found by
// core/slice/tangent_points; the cone's base is a disc trimmed out of a
// square plane, whose planar region now comes from its trim loop; its apex
// row is one point (daemon/cad_import collapse_poles), so the apex touch has
// the right material side; the cylinder's caps meet its side at a grazing
// angle at z = 19.9, where the contours now end on the trim (trim_exit).

}  // namespace
}  // namespace lamina
