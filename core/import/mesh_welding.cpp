// Vertex welding (see mesh_welding.hpp): distinct positions are found first
// (exact copies are the common case), then clustered greedily with a hash
// grid of cells one weld distance wide, so each seed looks at 27 cells.
#include "core/import/mesh_welding.hpp"

#include <cmath>
#include <map>
#include <tuple>
#include <unordered_map>

namespace lamina {
namespace {

// Corners closer than this were the same point before rounding (the repair
// treats them as one vertex anyway): moving them is not closing a gap.
constexpr double kSamePoint = 1e-6;

using Cell = std::tuple<long long, long long, long long>;

struct CellHash {
    std::size_t operator()(const Cell& c) const {
        const auto [x, y, z] = c;
        return std::hash<long long>()(x * 73856093LL ^ y * 19349663LL ^ z * 83492791LL);
    }
};

struct Position {
    Vec3 point;
    std::size_t copies = 0;
    int cluster = -1;
};

}  // namespace

WeldResult weld_vertices(std::vector<Triangle>& triangles, double weld_distance_mm) {
    // Distinct positions, in order of first appearance, with their copy counts.
    std::map<std::tuple<double, double, double>, int> index_of;
    std::vector<Position> positions;
    std::vector<int> corner_position;
    corner_position.reserve(triangles.size() * 3);
    for (const Triangle& t : triangles)
        for (const Vec3& p : {t.a, t.b, t.c}) {
            auto [it, inserted] = index_of.emplace(std::tuple{p.x, p.y, p.z}, static_cast<int>(positions.size()));
            if (inserted) positions.push_back({p, 0, -1});
            ++positions[static_cast<std::size_t>(it->second)].copies;
            corner_position.push_back(it->second);
        }

    WeldResult result;
    std::vector<Vec3> cluster_point;
    if (weld_distance_mm > 0) {
        const double cell = weld_distance_mm;
        auto cell_of = [cell](Vec3 p) {
            return Cell{static_cast<long long>(std::floor(p.x / cell)), static_cast<long long>(std::floor(p.y / cell)),
                        static_cast<long long>(std::floor(p.z / cell))};
        };
        std::unordered_map<Cell, std::vector<int>, CellHash> grid;
        for (std::size_t i = 0; i < positions.size(); ++i) grid[cell_of(positions[i].point)].push_back(static_cast<int>(i));
        for (Position& seed : positions) {
            if (seed.cluster >= 0) continue;
            const int cluster = static_cast<int>(cluster_point.size());
            const auto [cx, cy, cz] = cell_of(seed.point);
            const Position* best = &seed;
            for (long long dx = -1; dx <= 1; ++dx)
                for (long long dy = -1; dy <= 1; ++dy)
                    for (long long dz = -1; dz <= 1; ++dz) {
                        const auto found = grid.find(Cell{cx + dx, cy + dy, cz + dz});
                        if (found == grid.end()) continue;
                        for (int j : found->second) {
                            Position& other = positions[static_cast<std::size_t>(j)];
                            if (other.cluster >= 0 || distance(other.point, seed.point) > weld_distance_mm) continue;
                            other.cluster = cluster;
                            if (other.copies > best->copies) best = &other;
                        }
                    }
            seed.cluster = cluster;
            cluster_point.push_back(best->point);
        }
    } else {
        for (std::size_t i = 0; i < positions.size(); ++i) {
            positions[i].cluster = static_cast<int>(i);
            cluster_point.push_back(positions[i].point);
        }
    }
    result.vertex_count = cluster_point.size();

    std::size_t corner = 0;
    for (Triangle& t : triangles)
        for (Vec3* p : {&t.a, &t.b, &t.c}) {
            const Position& at = positions[static_cast<std::size_t>(corner_position[corner++])];
            const Vec3 welded = cluster_point[static_cast<std::size_t>(at.cluster)];
            if (distance(welded, *p) > kSamePoint) ++result.corners_moved;
            *p = welded;
        }
    return result;
}

}  // namespace lamina
