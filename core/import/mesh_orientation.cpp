// Winding repair for triangle meshes (see mesh_orientation.hpp).
#include "core/import/mesh_orientation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <unordered_map>

namespace lamina {
namespace {

using VertexKey = std::tuple<long long, long long, long long>;

VertexKey key_of(Vec3 p) {
    constexpr double grid = 1e6;  // 1e-6 mm
    return {std::llround(p.x * grid), std::llround(p.y * grid), std::llround(p.z * grid)};
}

struct KeyHash {
    std::size_t operator()(const std::pair<int, int>& e) const {
        return std::hash<long long>()((static_cast<long long>(e.first) << 32) ^ e.second);
    }
};

}  // namespace

MeshRepair repair_mesh(std::vector<Triangle>& triangles) {
    MeshRepair repair;
    // Vertex ids, degenerate and duplicate facets.
    std::map<VertexKey, int> ids;
    auto id_of = [&](Vec3 p) {
        auto [it, inserted] = ids.emplace(key_of(p), static_cast<int>(ids.size()));
        return it->second;
    };
    std::vector<Triangle> kept;
    std::vector<std::array<int, 3>> faces;
    std::set<std::array<int, 3>> seen;
    for (const Triangle& t : triangles) {
        std::array<int, 3> f{id_of(t.a), id_of(t.b), id_of(t.c)};
        if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2] || norm(cross(t.b - t.a, t.c - t.a)) < 1e-14) {
            ++repair.degenerate_dropped;
            continue;
        }
        std::array<int, 3> sorted = f;
        std::sort(sorted.begin(), sorted.end());
        if (!seen.insert(sorted).second) {
            ++repair.duplicates_dropped;
            continue;
        }
        kept.push_back(t);
        faces.push_back(f);
    }
    triangles = std::move(kept);

    // Undirected edge → facets using it.
    std::unordered_map<std::pair<int, int>, std::vector<int>, KeyHash> edge_faces;
    for (int i = 0; i < static_cast<int>(faces.size()); ++i)
        for (int k = 0; k < 3; ++k) {
            int a = faces[i][k], b = faces[i][(k + 1) % 3];
            edge_faces[{std::min(a, b), std::max(a, b)}].push_back(i);
        }
    for (const auto& [edge, users] : edge_faces) {
        if (users.size() == 1) ++repair.open_edges;
        if (users.size() > 2) ++repair.non_manifold_edges;
    }
    auto directed = [&](int f, int a, int b) {  // does facet f traverse a→b?
        for (int k = 0; k < 3; ++k)
            if (faces[f][k] == a && faces[f][(k + 1) % 3] == b) return true;
        return false;
    };

    // Flood each component, flipping neighbours that traverse a shared edge
    // the same way; then orient the component by its signed volume.
    std::vector<int> component(faces.size(), -1);
    std::vector<bool> flip(faces.size(), false);
    int components = 0;
    std::vector<double> volume;
    for (int seed = 0; seed < static_cast<int>(faces.size()); ++seed) {
        if (component[seed] >= 0) continue;
        std::vector<int> stack{seed};
        component[seed] = components;
        volume.push_back(0);
        while (!stack.empty()) {
            const int f = stack.back();
            stack.pop_back();
            for (int k = 0; k < 3; ++k) {
                int a = faces[f][k], b = faces[f][(k + 1) % 3];
                if (flip[f]) std::swap(a, b);
                const auto& users = edge_faces[{std::min(a, b), std::max(a, b)}];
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
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        Triangle t = triangles[i];
        if (flip[i]) std::swap(t.b, t.c);
        volume[static_cast<std::size_t>(component[i])] += dot(t.a, cross(t.b, t.c)) / 6;
    }
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const bool outward_flip = volume[static_cast<std::size_t>(component[i])] < 0;
        if (flip[i] != outward_flip) {
            std::swap(triangles[i].b, triangles[i].c);
            ++repair.flipped;
        }
    }
    // A component turned over as a whole is not a repair of single facets.
    std::vector<std::size_t> size(static_cast<std::size_t>(components), 0), turned(static_cast<std::size_t>(components), 0);
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        ++size[static_cast<std::size_t>(component[i])];
        if (flip[i] != (volume[static_cast<std::size_t>(component[i])] < 0)) ++turned[static_cast<std::size_t>(component[i])];
    }
    repair.flipped = 0;
    for (std::size_t c = 0; c < size.size(); ++c) repair.flipped += std::min(turned[c], size[c] - turned[c]);
    return repair;
}

}  // namespace lamina
