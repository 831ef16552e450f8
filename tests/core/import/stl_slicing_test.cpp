// STL meshes slice like the solid they approximate (issue 7). The meshes are
// made here by the project's own tessellator (core/mesh) from the exact
// sphere (r 20) and torus (R 20, r 5) at a chord tolerance of 0.01 mm,
// written as binary and as ASCII STL bytes, read back by the STL reader and
// sliced at ordinary heights, at the poles / touch circles and just inside
// them. Each layer is compared with the exact analytic section
// (tests/core/slice/support): the same regions and holes, the touches, and
// the Hausdorff distance and area within chord error + τ, where the chord
// error in the plane is derived from the mesh's measured distance to the
// exact surface (a mesh within [−ε_in, +ε_out] of a sphere or torus tube of
// radius r cuts the plane at height offset d between the circles of radius
// √((r−ε_in)² − d²) and √((r+ε_out)² − d²)).
// Then the same meshes damaged the way real STL files are: vertices of
// random triangles unwelded by 0.001 mm, 1 % of the triangles wound the
// wrong way, duplicated triangles, and non-manifold edges (a fan of fins
// glued onto one edge; two boxes sharing an edge): still the same regions
// and holes within the same bounds, with every repair counted in a warning.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <tuple>

#include "core/import/stl_reader.hpp"
#include "core/mesh/tessellation.hpp"
#include "core/model/examples.hpp"
#include "core/slice/layer_slicer.hpp"
#include "core/slice/patch_index.hpp"
#include "tests/core/slice/support/exact_sections.hpp"
#include "tests/core/slice/support/section_metrics.hpp"

namespace lamina {
namespace {

using testing::ExactSection;
using testing::SolidKind;

constexpr double kTau = 0.02;          // τ of every slice here
constexpr double kChord = 0.01;        // the tessellator's chord tolerance
constexpr double kGap = 0.001;         // how far unwelded vertices are moved
constexpr double kLayerHeight = 0.2;

// The two round solids, by the equation of their surface: a sphere is the
// set at distance r from its centre, a torus at distance r from its core
// circle (radius R about the z axis through the centre).
struct RoundSolid {
    SolidKind kind;
    std::string example;  // core/model/examples.hpp name
    Vec3 centre;
    double major = 0;     // R (0 for the sphere)
    double minor = 0;     // r
    std::vector<double> heights;  // where to slice
};

RoundSolid sphere() {
    // The poles (0, 40), just inside them, the equator, an ordinary height.
    return {SolidKind::sphere, "sphere", {0, 0, 20}, 0, 20, {0, 40, 0.05, 39.95, 39.999, 20, 33.1, 7.77}};
}

RoundSolid torus() {
    // The touch circles (0, 10), just inside them, the equator, ordinary heights.
    return {SolidKind::torus, "torus", {0, 0, 5}, 20, 5, {0, 10, 0.05, 9.95, 5, 1.7, 8.3}};
}

// Signed distance of p from the solid's surface (> 0 outside).
double surface_offset(const RoundSolid& solid, Vec3 p) {
    const Vec3 q = p - solid.centre;
    if (solid.major == 0) return norm(q) - solid.minor;
    return std::hypot(std::hypot(q.x, q.y) - solid.major, q.z) - solid.minor;
}

// How far inside (ε_in ≥ 0) and outside (ε_out ≥ 0) of the exact surface the
// triangles reach, probed on a barycentric grid of 16 steps per edge.
struct ChordError {
    double inside = 0, outside = 0;
};

ChordError measured_chord_error(const std::vector<Triangle>& triangles, const RoundSolid& solid) {
    constexpr int n = 16;
    ChordError e;
    for (const Triangle& t : triangles)
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) {
                const double a = double(i) / n, b = double(j) / n;
                const double d = surface_offset(solid, t.a * (1 - a - b) + t.b * a + t.c * b);
                e.inside = std::max(e.inside, -d);
                e.outside = std::max(e.outside, d);
            }
    return e;
}

// √(r² − d²), 0 where the plane misses the circle of radius r.
double half_chord(double r, double d) { return std::abs(d) >= r ? 0 : std::sqrt(r * r - d * d); }

// How far the mesh's section may lie from the exact one in the plane z.
double planar_chord_error(const RoundSolid& solid, const ChordError& e, double z) {
    const double d = z - solid.centre.z, r = solid.minor;
    const double exact = half_chord(r, d);
    return std::max(exact - half_chord(r - e.inside, d), half_chord(r + e.outside, d) - exact);
}

std::vector<Triangle> tessellated(const RoundSolid& solid) {
    return tessellate(example_model(solid.example), kChord).triangles;
}

std::string binary_stl(const std::vector<Triangle>& triangles) {
    std::string bytes = "binary STL written by stl_slicing_test";
    bytes.resize(80, ' ');
    const auto n = static_cast<std::uint32_t>(triangles.size());
    bytes.append(reinterpret_cast<const char*>(&n), sizeof n);
    for (const Triangle& t : triangles) {
        const Vec3 normal = cross(t.b - t.a, t.c - t.a) / norm(cross(t.b - t.a, t.c - t.a));
        const float values[12] = {float(normal.x), float(normal.y), float(normal.z), float(t.a.x), float(t.a.y),
                                  float(t.a.z),    float(t.b.x),    float(t.b.y),    float(t.b.z), float(t.c.x),
                                  float(t.c.y),    float(t.c.z)};
        bytes.append(reinterpret_cast<const char*>(values), sizeof values);
        bytes.append(2, '\0');
    }
    return bytes;
}

// ASCII STL with `digits` significant digits per coordinate: 9 is what
// exporters write for float data (and round-trips a float), 17 every bit of
// a double.
std::string ascii_stl(const std::vector<Triangle>& triangles, int digits = 9) {
    std::string text = "solid mesh\n";
    char line[160];
    for (const Triangle& t : triangles) {
        const Vec3 normal = cross(t.b - t.a, t.c - t.a) / norm(cross(t.b - t.a, t.c - t.a));
        std::snprintf(line, sizeof line, "  facet normal %.9g %.9g %.9g\n    outer loop\n", normal.x, normal.y, normal.z);
        text += line;
        for (const Vec3& v : {t.a, t.b, t.c}) {
            std::snprintf(line, sizeof line, "      vertex %.*g %.*g %.*g\n", digits, v.x, digits, v.y, digits, v.z);
            text += line;
        }
        text += "    endloop\n  endfacet\n";
    }
    return text + "endsolid mesh\n";
}

std::string joined(const std::vector<std::string>& lines);
long long counted(const std::vector<std::string>& warnings, const std::string& phrase);

// Facets the repair drops as degenerate: two corners within 1e-6 mm of each
// other, or no area (the tessellator leaves such slivers at the poles).
bool is_degenerate(const Triangle& t) {
    constexpr double same = 1e-6;
    return distance(t.a, t.b) < same || distance(t.b, t.c) < same || distance(t.c, t.a) < same ||
           norm(cross(t.b - t.a, t.c - t.a)) < 1e-14;
}

std::size_t degenerate_count(const std::vector<Triangle>& triangles) {
    return static_cast<std::size_t>(std::count_if(triangles.begin(), triangles.end(), is_degenerate));
}

// A clean mesh gets no warning but the count of its degenerate facets.
void expect_only_degenerate_warning(const MeshImport& imported, const std::vector<Triangle>& read) {
    const std::size_t degenerate = degenerate_count(read);
    EXPECT_EQ(imported.warnings.size(), degenerate ? 1u : 0u) << joined(imported.warnings);
    if (degenerate) {
        EXPECT_EQ(counted(imported.warnings, "degenerate facets"), static_cast<long long>(degenerate))
            << joined(imported.warnings);
    }
    EXPECT_EQ(imported.triangle_count, read.size() - degenerate);
}

std::string joined(const std::vector<std::string>& lines) {
    std::string out;
    for (const std::string& l : lines) out += "\n  " + l;
    return out;
}

// The number in the warning that contains `phrase` ("turned 12 facets ..."),
// or −1 when no warning says it.
long long counted(const std::vector<std::string>& warnings, const std::string& phrase) {
    for (const std::string& w : warnings) {
        const auto at = w.find(phrase);
        if (at == std::string::npos) continue;
        // The count is the last number before the phrase.
        std::size_t end = at;
        while (end > 0 && !std::isdigit(static_cast<unsigned char>(w[end - 1]))) --end;
        std::size_t begin = end;
        while (begin > 0 && std::isdigit(static_cast<unsigned char>(w[begin - 1]))) --begin;
        if (begin < end) return std::stoll(w.substr(begin, end - begin));
    }
    return -1;
}

// Slices `mesh` at the solid's heights and checks every layer against the
// exact section with the bound chord error (in that plane) + τ.
void expect_slices_like_the_solid(const MeshImport& mesh, const RoundSolid& solid, const ChordError& chord) {
    const SliceSettings settings{kTau, kLayerHeight};
    const PatchIndex index = PatchIndex::build(mesh.model, settings);
    LayerSlicer slicer(index, settings);
    for (double z : solid.heights) {
        const double bound = planar_chord_error(solid, chord, z) + kTau;
        SCOPED_TRACE("z = " + std::to_string(z) + ", bound chord + τ = " + std::to_string(bound));
        const Layer layer = slicer.slice(z);
        const ExactSection exact = testing::exact_section(solid.kind, z);
        const std::vector<std::string> problems = testing::compare_layer(layer, exact, bound);
        EXPECT_TRUE(problems.empty()) << joined(problems);
        std::size_t holes = 0, exact_holes = 0;
        for (const Region& r : layer.regions) holes += r.holes.size();
        for (const testing::ExactRegion& r : exact.regions) exact_holes += r.holes.size();
        const bool thin = std::any_of(exact.regions.begin(), exact.regions.end(),
                                      [&](const testing::ExactRegion& r) { return r.thin && r.thin->thickness <= bound; });
        if (!thin) {
            EXPECT_EQ(layer.regions.size(), exact.regions.size()) << "regions";
            EXPECT_EQ(holes, exact_holes) << "holes";
        }
    }
}

class StlSlicing : public ::testing::TestWithParam<bool> {};  // the parameter: binary encoding

TEST(StlSlicingMeshes, TessellationIsWithinItsChordTolerance) {
    for (const RoundSolid& solid : {sphere(), torus()}) {
        SCOPED_TRACE(solid.example);
        const ChordError e = measured_chord_error(tessellated(solid), solid);
        EXPECT_LE(e.inside, kChord * 1.05);
        EXPECT_LE(e.outside, kChord * 1.05);
        EXPECT_GT(e.inside, kChord / 10) << "the mesh is coarser than it says, or not a mesh of the solid";
    }
}

TEST_P(StlSlicing, SphereSlicesWithinChordErrorPlusTau) {
    const RoundSolid solid = sphere();
    const std::vector<Triangle> mesh = tessellated(solid);
    const std::string bytes = GetParam() ? binary_stl(mesh) : ascii_stl(mesh);
    const std::vector<Triangle> read = parse_stl(bytes, "sphere.stl");
    ASSERT_EQ(read.size(), mesh.size());
    const MeshImport imported = mesh_to_model(read, "sphere");
    expect_only_degenerate_warning(imported, read);
    expect_slices_like_the_solid(imported, solid, measured_chord_error(read, solid));
}

TEST_P(StlSlicing, TorusSlicesWithinChordErrorPlusTau) {
    const RoundSolid solid = torus();
    const std::vector<Triangle> mesh = tessellated(solid);
    const std::string bytes = GetParam() ? binary_stl(mesh) : ascii_stl(mesh);
    const std::vector<Triangle> read = parse_stl(bytes, "torus.stl");
    ASSERT_EQ(read.size(), mesh.size());
    const MeshImport imported = mesh_to_model(read, "torus");
    expect_only_degenerate_warning(imported, read);
    expect_slices_like_the_solid(imported, solid, measured_chord_error(read, solid));
}

// Written with all 17 digits, the torus' top ring of vertices lies within
// ±2e-15 mm of z = 10 rather than on it; at z = 10 and at z = 10 + 1e-10
// (the whole mesh below the plane, within the slicer's 1e-9 mm on-plane
// band) the section is the curve touch of radius 20. The ring of on-plane
// edges is traced from both sides (the triangles inside it and outside it):
// each of its edges twice between the same two on-plane points. Walked as
// chains, the two copies made either a to-and-fro sliver (dropped: right) or
// two loops round the ring of one orientation (the disc r = 20: wrong),
// depending on the order of the edges — which the full-precision x and y
// changed, not the ±2e-15 in z. The chainer now leaves such doubled edges
// out as a ridge (a touch).
TEST(StlSlicingRidges, TouchRingWithinRoundingOfThePlaneIsATouch) {
    const RoundSolid solid = torus();
    const std::vector<Triangle> read = parse_stl(ascii_stl(tessellated(solid), 17), "torus.stl");
    const MeshImport imported = mesh_to_model(read, "torus");
    const SliceSettings settings{kTau, kLayerHeight};
    const PatchIndex index = PatchIndex::build(imported.model, settings);
    const ChordError chord = measured_chord_error(read, solid);
    for (double z : {10.0, 10 + 1e-10}) {
        SCOPED_TRACE("z = " + std::to_string(z));
        const Layer layer = slice_layer(index, z, settings);
        const double bound = planar_chord_error(solid, chord, 10) + kTau;
        const std::vector<std::string> problems =
            testing::compare_layer(layer, testing::exact_section(SolidKind::torus, 10), bound);
        EXPECT_TRUE(problems.empty()) << joined(problems);
    }
}

INSTANTIATE_TEST_SUITE_P(Encodings, StlSlicing, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& encoding) { return encoding.param ? "Binary" : "Ascii"; });

// A damaged copy of a clean mesh: in 2 % of the triangles one vertex copy is
// moved by 0.001 mm in a random direction (the triangle comes unwelded from
// its neighbours; no vertex is moved in more than one triangle), and 1 % of
// the triangles have their winding reversed.
struct DamagedMesh {
    std::vector<Triangle> triangles;
    std::size_t unwelded = 0;
    std::size_t flipped = 0;
};

using PointKey = std::tuple<double, double, double>;
PointKey key(Vec3 p) { return {p.x, p.y, p.z}; }

DamagedMesh damaged(std::vector<Triangle> triangles, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(-1, 1);
    std::uniform_int_distribution<std::size_t> pick(0, triangles.size() - 1);
    std::uniform_int_distribution<int> corner(0, 2);
    DamagedMesh out;
    std::set<PointKey> moved;
    const std::size_t gaps = triangles.size() / 50, flips = triangles.size() / 100;
    while (out.unwelded < gaps) {
        Triangle& t = triangles[pick(random)];
        Vec3* v[3] = {&t.a, &t.b, &t.c};
        Vec3& p = *v[corner(random)];
        if (!moved.insert(key(p)).second) continue;
        Vec3 direction;
        do direction = {unit(random), unit(random), unit(random)};
        while (norm(direction) < 0.1 || norm(direction) > 1);
        p = p + direction * (kGap / norm(direction));
        moved.insert(key(p));
        ++out.unwelded;
    }
    std::set<std::size_t> turned;
    while (turned.size() < flips) {
        const std::size_t i = pick(random);
        if (is_degenerate(triangles[i]) || !turned.insert(i).second) continue;  // dropped, not turned
        std::swap(triangles[i].b, triangles[i].c);
    }
    out.flipped = turned.size();
    out.triangles = std::move(triangles);
    return out;
}

TEST(StlSlicingDamaged, GapsAndFlippedTrianglesKeepTheTopologyAndAreCounted) {
    for (const RoundSolid& solid : {sphere(), torus()}) {
        SCOPED_TRACE(solid.example);
        const DamagedMesh mesh = damaged(tessellated(solid), 7);
        const std::vector<Triangle> read = parse_stl(binary_stl(mesh.triangles), solid.example + ".stl");
        const MeshImport imported = mesh_to_model(read, solid.example);
        EXPECT_EQ(counted(imported.warnings, "facets whose winding disagreed"), static_cast<long long>(mesh.flipped))
            << joined(imported.warnings);
        EXPECT_EQ(counted(imported.warnings, "facet corners moved"), static_cast<long long>(mesh.unwelded))
            << joined(imported.warnings);
        // The bound is the damaged mesh's own distance from the surface.
        expect_slices_like_the_solid(imported, solid, measured_chord_error(read, solid));
    }
}

TEST(StlSlicingDamaged, DuplicatedTrianglesAreDroppedAndCounted) {
    const RoundSolid solid = torus();
    std::vector<Triangle> mesh = tessellated(solid);
    const std::size_t clean = mesh.size();
    std::size_t added = 0;
    for (std::size_t i = 0; i < clean; i += 37, ++added) {
        Triangle copy = mesh[i];
        if (added % 2) std::swap(copy.b, copy.c);  // some duplicates face the other way
        mesh.push_back(copy);
    }
    const MeshImport imported = mesh_to_model(parse_stl(ascii_stl(mesh), "torus.stl"), "torus");
    EXPECT_EQ(imported.triangle_count, clean);
    EXPECT_EQ(counted(imported.warnings, "duplicated facets"), static_cast<long long>(added))
        << joined(imported.warnings);
    expect_slices_like_the_solid(imported, solid, measured_chord_error(mesh, solid));
}

// The triangle of the mesh with an edge closest to the sphere's equator on
// the +x side, as that edge's two ends.
std::pair<Vec3, Vec3> equator_edge(const std::vector<Triangle>& mesh) {
    std::pair<Vec3, Vec3> best;
    double best_score = 1e300;
    for (const Triangle& t : mesh)
        for (auto [a, b] : {std::pair{t.a, t.b}, std::pair{t.b, t.c}, std::pair{t.c, t.a}}) {
            if (a.z >= 20 || b.z < 20 || a.x < 15) continue;  // an edge crossing z = 20 upwards
            const double score = std::abs(a.y) + std::abs(b.y);
            if (score < best_score) best_score = score, best = {a, b};
        }
    return best;
}

TEST(StlSlicingDamaged, FinsGluedOntoOneEdgeLeaveTheSphereSectionAndCountTheEdge) {
    // Five triangles sharing one equator edge of the sphere, sticking out
    // 3 mm: the edge belongs to seven facets.
    const RoundSolid solid = sphere();
    std::vector<Triangle> mesh = tessellated(solid);
    const auto [a, b] = equator_edge(mesh);
    ASSERT_LT(a.z, 20);
    const Vec3 middle = (a + b) / 2, out = Vec3{middle.x, middle.y, 0} / norm(Vec3{middle.x, middle.y, 0});
    for (int k = 0; k < 5; ++k) {
        const double angle = (k - 2) * 0.3;  // fanned about the edge
        const Vec3 tip = middle + (out * std::cos(angle) + Vec3{0, 1, 0} * std::sin(angle)) * 3;
        mesh.push_back({a, b, tip});
    }
    const MeshImport imported = mesh_to_model(parse_stl(binary_stl(mesh), "finned.stl"), "finned");
    EXPECT_EQ(counted(imported.warnings, "edges are shared by more than two facets"), 1) << joined(imported.warnings);
    EXPECT_EQ(counted(imported.warnings, "facets of open sheets hanging off"), 5) << joined(imported.warnings);
    EXPECT_EQ(counted(imported.warnings, "edges belong to one facet only"), -1) << joined(imported.warnings);
    const SliceSettings settings{kTau, kLayerHeight};
    const PatchIndex index = PatchIndex::build(imported.model, settings);
    const ChordError chord = measured_chord_error(tessellated(solid), solid);
    for (double z : {20.0, middle.z, 10.0}) {
        SCOPED_TRACE("z = " + std::to_string(z));
        const Layer layer = slice_layer(index, z, settings);
        // The fins bound no material: the section is the sphere's disc alone.
        const double bound = planar_chord_error(solid, chord, z) + kTau;
        const std::vector<std::string> problems =
            testing::compare_layer(layer, testing::exact_section(SolidKind::sphere, z), bound);
        EXPECT_TRUE(problems.empty()) << joined(problems);
        EXPECT_EQ(layer.regions.size(), 1u);
    }
}

// The 12 triangles of an axis-aligned box, wound outward.
std::vector<Triangle> box_triangles(Vec3 lo, Vec3 hi) {
    auto at = [&](int i) { return Vec3{i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z}; };
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    std::vector<Triangle> out;
    for (const auto& q : quads) {
        out.push_back({at(q[0]), at(q[1]), at(q[2])});
        out.push_back({at(q[0]), at(q[2]), at(q[3])});
    }
    return out;
}

TEST(StlSlicingDamaged, TwoBoxesSharingAnEdgeSliceToTheirTwoSquares) {
    // [0, 10]³ and [10, 20] × [10, 20] × [0, 10]: the edge x = y = 10 is shared
    // by four facets; the section is two squares meeting at a corner.
    std::vector<Triangle> mesh = box_triangles({0, 0, 0}, {10, 10, 10});
    for (const Triangle& t : box_triangles({10, 10, 0}, {20, 20, 10})) mesh.push_back(t);
    std::swap(mesh[3].b, mesh[3].c);  // and one of them wound the wrong way
    const MeshImport imported = mesh_to_model(parse_stl(ascii_stl(mesh), "bowtie.stl"), "bowtie");
    EXPECT_GE(counted(imported.warnings, "edges are shared by more than two facets"), 1) << joined(imported.warnings);
    EXPECT_EQ(counted(imported.warnings, "facets whose winding disagreed"), 1) << joined(imported.warnings);
    const SliceSettings settings{kTau, kLayerHeight};
    const PatchIndex index = PatchIndex::build(imported.model, settings);
    for (double z : {5.0, 0.1, 9.9}) {
        SCOPED_TRACE("z = " + std::to_string(z));
        const Layer layer = slice_layer(index, z, settings);
        ExactSection exact;
        exact.z = z;
        for (Vec2 lo : {Vec2{0, 0}, Vec2{10, 10}}) {
            testing::ExactRegion square;
            square.outer = testing::ExactLoop::rectangle(lo, lo + Vec2{10, 10});
            square.description = "square from " + std::to_string(lo.x);
            exact.regions.push_back(square);
        }
        exact.regions_may_merge = true;  // they meet at one point
        const std::vector<std::string> problems = testing::compare_layer(layer, exact, kTau);
        EXPECT_TRUE(problems.empty()) << joined(problems);
    }
}

}  // namespace
}  // namespace lamina
