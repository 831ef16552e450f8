// STL input: both encodings parse, bad facets are named, and the winding is
// repaired so the slicer's normals point out of the solid.
#include "core/import/stl_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

#include "core/error.hpp"

namespace lamina {
namespace {

// A UV-sphere of radius r, counter-clockwise seen from outside.
std::vector<Triangle> uv_sphere(double r, int rings, int segments) {
    auto at = [&](int i, int j) {
        const double theta = std::numbers::pi * i / rings, phi = 2 * std::numbers::pi * j / segments;
        return Vec3{r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi), r * std::cos(theta)};
    };
    std::vector<Triangle> out;
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const Vec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            if (i != 0) out.push_back({a, b, d});
            if (i != rings - 1) out.push_back({b, c, d});
        }
    return out;
}

std::string binary_stl(const std::vector<Triangle>& triangles) {
    std::string bytes(80, ' ');
    const auto n = static_cast<std::uint32_t>(triangles.size());
    bytes.append(reinterpret_cast<const char*>(&n), 4);
    for (const Triangle& t : triangles) {
        float values[12] = {0, 0, 0};
        const Vec3 v[3] = {t.a, t.b, t.c};
        for (int k = 0; k < 3; ++k) {
            values[3 + 3 * k] = static_cast<float>(v[k].x);
            values[4 + 3 * k] = static_cast<float>(v[k].y);
            values[5 + 3 * k] = static_cast<float>(v[k].z);
        }
        bytes.append(reinterpret_cast<const char*>(values), sizeof values);
        bytes.append(2, '\0');
    }
    return bytes;
}

double signed_volume(const std::vector<Face>& faces) {
    double v = 0;
    for (const Face& f : faces) {
        // Control points a, b, c, c; outward winding is a, b, c when reversed.
        const Vec3 a = f.surface.control_points[0].point, b = f.surface.control_points[1].point,
                   c = f.surface.control_points[2].point;
        v += (f.reversed ? 1 : -1) * dot(a, cross(b, c)) / 6;
    }
    return v;
}

TEST(StlReader, BinarySphereBecomesOneBodyOfOutwardFlatFaces) {
    const auto triangles = uv_sphere(20, 40, 80);
    const MeshImport mesh = mesh_to_model(parse_stl(binary_stl(triangles), "sphere.stl"), "sphere");
    ASSERT_EQ(mesh.model.bodies.size(), 1u);
    EXPECT_EQ(mesh.triangle_count, triangles.size());
    EXPECT_TRUE(mesh.warnings.empty()) << mesh.warnings.front();
    const double exact = 4.0 / 3 * std::numbers::pi * 8000;
    EXPECT_NEAR(signed_volume(mesh.model.bodies[0].faces), exact, 0.01 * exact);
}

TEST(StlReader, AsciiFacetsParse) {
    const std::string text =
        "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
        "   vertex 0 1 0\n  endloop\n endfacet\nendsolid t\n";
    const auto triangles = parse_stl(text, "t.stl");
    ASSERT_EQ(triangles.size(), 1u);
    EXPECT_EQ(triangles[0].b, (Vec3{1, 0, 0}));
}

TEST(StlReader, FlippedAndDuplicatedFacetsAreRepairedAndCounted) {
    auto triangles = uv_sphere(20, 30, 60);
    std::mt19937 random(3);
    std::size_t flipped = 0;
    for (std::size_t i = 0; i < triangles.size(); i += 97, ++flipped) std::swap(triangles[i].b, triangles[i].c);
    triangles.push_back(triangles[5]);
    const MeshImport mesh = mesh_to_model(triangles, "sphere");
    EXPECT_GT(signed_volume(mesh.model.bodies[0].faces), 0);
    EXPECT_EQ(mesh.triangle_count, triangles.size() - 1);
    bool counted_flips = false, counted_duplicates = false;
    for (const auto& w : mesh.warnings) {
        counted_flips |= w.find("turned " + std::to_string(flipped) + " facets") != std::string::npos;
        counted_duplicates |= w.find("dropped 1 duplicated") != std::string::npos;
    }
    EXPECT_TRUE(counted_flips);
    EXPECT_TRUE(counted_duplicates);
}

TEST(StlReader, InsideOutMeshIsTurnedOutward) {
    auto triangles = uv_sphere(10, 20, 40);
    for (auto& t : triangles) std::swap(t.b, t.c);
    const MeshImport mesh = mesh_to_model(triangles, "inverted");
    EXPECT_GT(signed_volume(mesh.model.bodies[0].faces), 0);
}

TEST(StlReader, EmptyAndNanAndTruncatedFilesAreRefusedWithTheReason) {
    auto message = [](const std::string& bytes) {
        try {
            parse_stl(bytes, "bad.stl");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_EQ(message(""), "bad.stl: the file is empty");
    std::vector<Triangle> nan{{{0, 0, 0}, {1, 0, 0}, {0, std::nan(""), 0}}};
    EXPECT_EQ(message(binary_stl(nan)), "bad.stl: facet 0 has a coordinate that is not a finite number");
    EXPECT_EQ(message("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"),
              "bad.stl: the file ends inside facet 0 (truncated)");
    EXPECT_EQ(message("solid x\nendsolid x\n"), "bad.stl: the mesh has no facets");
    EXPECT_NE(message(std::string(100, '\x01')).find("neither a binary STL"), std::string::npos);
}

}  // namespace
}  // namespace lamina
