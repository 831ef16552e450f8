// Mesh repair for triangle meshes (see mesh_orientation.hpp).
#include "core/import/mesh_orientation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <unordered_map>

#include "core/import/mesh_welding.hpp"

namespace lamina {
namespace {

using VertexKey = std::tuple<long long, long long, long long>;
using Facet = std::array<int, 3>;

VertexKey key_of(Vec3 p) {
    constexpr double grid = 1e6;  // 1e-6 mm
    return {std::llround(p.x * grid), std::llround(p.y * grid), std::llround(p.z * grid)};
}

struct EdgeHash {
    std::size_t operator()(const std::pair<int, int>& e) const {
        return std::hash<long long>()((static_cast<long long>(e.first) << 32) ^ e.second);
    }
};

// Undirected edge (smaller vertex id first) → the facets using it.
using EdgeFacets = std::unordered_map<std::pair<int, int>, std::vector<int>, EdgeHash>;

std::pair<int, int> edge_key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

EdgeFacets edge_facets(const std::vector<Facet>& faces) {
    EdgeFacets edges;
    for (int i = 0; i < static_cast<int>(faces.size()); ++i)
        for (int k = 0; k < 3; ++k) edges[edge_key(faces[i][k], faces[i][(k + 1) % 3])].push_back(i);
    return edges;
}

// Vertex ids; degenerate and duplicated facets dropped (and counted).
std::vector<Facet> index_facets(std::vector<Triangle>& triangles, MeshRepair& repair) {
    std::map<VertexKey, int> ids;
    auto id_of = [&](Vec3 p) { return ids.emplace(key_of(p), static_cast<int>(ids.size())).first->second; };
    std::vector<Triangle> kept;
    std::vector<Facet> faces;
    std::set<Facet> seen;
    for (const Triangle& t : triangles) {
        const Facet f{id_of(t.a), id_of(t.b), id_of(t.c)};
        if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2] || norm(cross(t.b - t.a, t.c - t.a)) < 1e-14) {
            ++repair.degenerate_dropped;
            continue;
        }
        Facet sorted = f;
        std::sort(sorted.begin(), sorted.end());
        if (!seen.insert(sorted).second) {
            ++repair.duplicates_dropped;
            continue;
        }
        kept.push_back(t);
        faces.push_back(f);
    }
    triangles = std::move(kept);
    return faces;
}

// Connected components of facets joined across manifold edges (two users).
std::vector<int> manifold_components(const std::vector<Facet>& faces, const EdgeFacets& edges, int& count) {
    std::vector<int> component(faces.size(), -1);
    count = 0;
    for (std::size_t seed = 0; seed < faces.size(); ++seed) {
        if (component[seed] >= 0) continue;
        std::vector<int> stack{static_cast<int>(seed)};
        component[seed] = count;
        while (!stack.empty()) {
            const int f = stack.back();
            stack.pop_back();
            for (int k = 0; k < 3; ++k) {
                const auto& users = edges.at(edge_key(faces[f][k], faces[f][(k + 1) % 3]));
                if (users.size() != 2) continue;
                const int g = users[0] == f ? users[1] : users[0];
                if (component[g] >= 0) continue;
                component[g] = count;
                stack.push_back(g);
            }
        }
        ++count;
    }
    return component;
}

// Sheets hanging off a closed surface: an open component (it has an edge of
// one facet only) that meets a non-manifold edge where at least two facets of
// closed components meet. It bounds no volume — a fin, a flap — and a plane
// through it would branch the closed surface's contour, so it is dropped.
void drop_hanging_sheets(std::vector<Triangle>& triangles, std::vector<Facet>& faces, MeshRepair& repair) {
    const EdgeFacets edges = edge_facets(faces);
    int count = 0;
    const std::vector<int> component = manifold_components(faces, edges, count);
    std::vector<bool> open(static_cast<std::size_t>(count), false);
    for (const auto& [edge, users] : edges)
        if (users.size() == 1) open[static_cast<std::size_t>(component[static_cast<std::size_t>(users[0])])] = true;
    std::vector<bool> hanging(static_cast<std::size_t>(count), false);
    for (const auto& [edge, users] : edges) {
        if (users.size() <= 2) continue;
        std::size_t closed_users = 0;
        for (int f : users) closed_users += open[static_cast<std::size_t>(component[static_cast<std::size_t>(f)])] ? 0 : 1;
        if (closed_users < 2) continue;
        for (int f : users) {
            const auto c = static_cast<std::size_t>(component[static_cast<std::size_t>(f)]);
            if (open[c]) hanging[c] = true;
        }
    }
    std::vector<Triangle> kept_triangles;
    std::vector<Facet> kept_faces;
    for (std::size_t i = 0; i < faces.size(); ++i) {
        if (hanging[static_cast<std::size_t>(component[i])]) {
            ++repair.hanging_dropped;
            continue;
        }
        kept_triangles.push_back(triangles[i]);
        kept_faces.push_back(faces[i]);
    }
    triangles = std::move(kept_triangles);
    faces = std::move(kept_faces);
}

// Flood each component, flipping neighbours that traverse a shared edge the
// same way; then turn each component outward by its signed volume. Returns
// how many facets disagreed with the majority of their component.
std::size_t orient(std::vector<Triangle>& triangles, const std::vector<Facet>& faces, const EdgeFacets& edges) {
    auto directed = [&](int f, int a, int b) {  // does facet f traverse a→b?
        for (int k = 0; k < 3; ++k)
            if (faces[f][k] == a && faces[f][(k + 1) % 3] == b) return true;
        return false;
    };
    std::vector<int> component(faces.size(), -1);
    std::vector<bool> flip(faces.size(), false);
    int components = 0;
    for (int seed = 0; seed < static_cast<int>(faces.size()); ++seed) {
        if (component[seed] >= 0) continue;
        std::vector<int> stack{seed};
        component[seed] = components;
        while (!stack.empty()) {
            const int f = stack.back();
            stack.pop_back();
            for (int k = 0; k < 3; ++k) {
                int a = faces[f][k], b = faces[f][(k + 1) % 3];
                if (flip[f]) std::swap(a, b);
                const auto& users = edges.at(edge_key(a, b));
                if (users.size() != 2) continue;  // open or non-manifold: no constraint
                const int g = users[0] == f ? users[1] : users[0];
                if (component[g] >= 0) continue;
                component[g] = components;
                flip[g] = directed(g, a, b);  // same direction as f → must flip
                stack.push_back(g);
            }
        }
        ++components;
    }
    const auto n = static_cast<std::size_t>(components);
    std::vector<double> volume(n, 0);
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        Triangle t = triangles[i];
        if (flip[i]) std::swap(t.b, t.c);
        volume[static_cast<std::size_t>(component[i])] += dot(t.a, cross(t.b, t.c)) / 6;
    }
    // A component turned over as a whole is not a repair of single facets.
    std::vector<std::size_t> size(n, 0), turned(n, 0);
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const auto c = static_cast<std::size_t>(component[i]);
        ++size[c];
        if (flip[i] != (volume[c] < 0)) {
            std::swap(triangles[i].b, triangles[i].c);
            ++turned[c];
        }
    }
    std::size_t flipped = 0;
    for (std::size_t c = 0; c < n; ++c) flipped += std::min(turned[c], size[c] - turned[c]);
    return flipped;
}

}  // namespace

MeshRepair repair_mesh(std::vector<Triangle>& triangles, double weld_distance_mm) {
    MeshRepair repair;
    repair.corners_welded = weld_vertices(triangles, weld_distance_mm).corners_moved;
    std::vector<Facet> faces = index_facets(triangles, repair);
    for (const auto& [edge, users] : edge_facets(faces))
        if (users.size() > 2) ++repair.non_manifold_edges;
    drop_hanging_sheets(triangles, faces, repair);
    const EdgeFacets edges = edge_facets(faces);
    for (const auto& [edge, users] : edges)
        if (users.size() == 1) ++repair.open_edges;
    repair.flipped = orient(triangles, faces, edges);
    return repair;
}

}  // namespace lamina
