// Vertex welding: corner copies within the weld distance become one vertex
// at the position most copies agree on, clusters do not chain, and only
// corners moved farther than 1e-6 mm count as gaps closed.
#include "core/import/mesh_welding.hpp"

#include <gtest/gtest.h>

namespace lamina {
namespace {

TEST(MeshWelding, AnUnweldedCornerMovesOntoThePositionItsNeighboursShare) {
    // Three triangles around (0, 0, 0); the third has its copy 0.001 mm off.
    std::vector<Triangle> mesh{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
                               {{0, 0, 0}, {0, 1, 0}, {-1, 0, 0}},
                               {{0.001, 0, 0}, {-1, 0, 0}, {0, -1, 0}}};
    const WeldResult result = weld_vertices(mesh, 0.005);
    EXPECT_EQ(result.corners_moved, 1u);
    EXPECT_EQ(mesh[2].a, (Vec3{0, 0, 0}));
    EXPECT_EQ(result.vertex_count, 5u);
}

TEST(MeshWelding, CornersFartherThanTheWeldDistanceStayApart) {
    std::vector<Triangle> mesh{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0.01, 0, 0}, {1, 0, 0}, {0, -1, 0}}};
    const WeldResult result = weld_vertices(mesh, 0.005);
    EXPECT_EQ(result.corners_moved, 0u);
    EXPECT_EQ(mesh[1].a, (Vec3{0.01, 0, 0}));
}

TEST(MeshWelding, ClustersDoNotChainAlongARowOfCloseCorners) {
    // Corners 0.004 mm apart in a row: each within the weld distance of its
    // neighbour, but no corner may move by more than twice the distance.
    std::vector<Triangle> mesh;
    for (int i = 0; i < 20; ++i) mesh.push_back({{0.004 * i, 0, 0}, {0.004 * i, 5, 0}, {0.004 * i, 0, 5}});
    const std::vector<Triangle> before = mesh;
    weld_vertices(mesh, 0.005);
    for (std::size_t i = 0; i < mesh.size(); ++i) EXPECT_LE(distance(mesh[i].a, before[i].a), 0.01 + 1e-12);
    EXPECT_GT(distance(mesh.front().a, mesh.back().a), 0.05);
}

TEST(MeshWelding, RoundingNoiseIsMergedButNotCountedAsAGap) {
    std::vector<Triangle> mesh{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{1e-12, 0, 0}, {0, 1, 0}, {-1, 0, 0}}};
    const WeldResult result = weld_vertices(mesh, 0.005);
    EXPECT_EQ(result.corners_moved, 0u);
    EXPECT_EQ(mesh[1].a, mesh[0].a);
}

TEST(MeshWelding, ZeroDistanceMergesOnlyEqualCorners) {
    std::vector<Triangle> mesh{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0.001, 0, 0}, {0, 1, 0}, {-1, 0, 0}}};
    const WeldResult result = weld_vertices(mesh, 0);
    EXPECT_EQ(result.corners_moved, 0u);
    EXPECT_EQ(result.vertex_count, 5u);
    EXPECT_EQ(mesh[1].a, (Vec3{0.001, 0, 0}));
}

}  // namespace
}  // namespace lamina
