// Merging, chaining, bridging and orienting exact crossings.
#include "core/slice/contour_chains.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/slice/material_side.hpp"

namespace lamina {
namespace {

// Crossings closer than this are the same point of the intersection (mm).
constexpr double merge_distance_mm = 1e-7;
// A closed chain whose area / perimeter is below this encloses nothing (mm).
constexpr double degenerate_width_mm = 1e-9;
// An on-plane chain whose area / perimeter is below this fraction of τ is a touch.
constexpr double touch_sliver_width = 1e-3;
// Nodes of a closed chain whose normals decide its orientation.
constexpr std::size_t orientation_nodes = 64;

// std::llround without the library call: the same value (halves away from
// zero) for |v| < 2⁵², where v − trunc(v) is exact.
long long round_to_integer(double v) {
    auto r = static_cast<long long>(v);
    const double fraction = v - static_cast<double>(r);
    if (fraction >= 0.5) ++r;
    else if (fraction <= -0.5) --r;
    return r;
}

std::uint64_t bucket_key(long long bx, long long by) {
    std::uint64_t k = static_cast<std::uint64_t>(bx) * 0x9E3779B97F4A7C15ULL ^
                      static_cast<std::uint64_t>(by) * 0xC2B2AE3D27D4EB4FULL;
    return k ^ (k >> 29);
}

double length_of(Vec2 v) { return std::sqrt(dot(v, v)); }

double perimeter(const std::vector<Vec2>& points, bool closed) {
    double length = 0;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) length += length_of(points[i + 1] - points[i]);
    if (closed && points.size() > 1) length += length_of(points.front() - points.back());
    return length;
}

}  // namespace

std::vector<Contour> ContourChainer::build(const LayerSamples& samples, int body, double tolerance,
                                           std::vector<Vec2>* degenerate_points) {
    // 1. Merge coinciding crossings into nodes (only shareable ones can
    // coincide): exact match of the position rounded to 1e-7 mm (open
    // addressing, reused). Two copies of one point that round differently
    // are joined by the gap bridging below.
    node_of_.assign(samples.crossings.size(), -1);
    next_crossing_.assign(samples.crossings.size(), -1);
    node_position_.clear();
    node_first_crossing_.clear();
    node_on_vertex_.clear();
    std::size_t capacity = 64;
    while (capacity < 2 * samples.crossings.size()) capacity *= 2;
    if (table_.size() != capacity || ++stamp_ == 0) {
        table_.assign(capacity, Slot{});
        stamp_ = 1;
    }
    // A node of its own for crossing c.
    auto new_node = [&](std::size_t c) {
        const Crossing& crossing = samples.crossings[c];
        node_position_.push_back(crossing.position);
        node_first_crossing_.push_back(static_cast<int>(c));
        node_on_vertex_.push_back(crossing.on_vertex ? 1 : 0);
        return static_cast<int>(node_position_.size()) - 1;
    };
    for (std::size_t c = 0; c < samples.crossings.size(); ++c) {
        const Crossing& crossing = samples.crossings[c];
        if (crossing.body != body) continue;
        if (!crossing.shareable) {  // no other crossing lies here
            node_of_[c] = new_node(c);
            continue;
        }
        const long long kx = round_to_integer(crossing.position.x / merge_distance_mm);
        const long long ky = round_to_integer(crossing.position.y / merge_distance_mm);
        std::size_t slot = static_cast<std::size_t>(bucket_key(kx, ky)) & (capacity - 1);
        while (table_[slot].stamp == stamp_ && (table_[slot].x != kx || table_[slot].y != ky))
            slot = (slot + 1) & (capacity - 1);
        Slot& entry = table_[slot];
        int found = entry.stamp == stamp_ ? entry.node : -1;
        if (found < 0) {
            found = new_node(c);
            entry = {kx, ky, found, stamp_};
        } else {
            auto f = static_cast<std::size_t>(found);
            next_crossing_[c] = node_first_crossing_[f];
            node_first_crossing_[f] = static_cast<int>(c);
            node_on_vertex_[f] = node_on_vertex_[f] && crossing.on_vertex;
        }
        node_of_[c] = found;
    }
    // 2. Edges between nodes, and each node's edges as one flat array
    // (compressed rows: node n's edges are edge_ids_[first_edge_[n] … first_edge_[n+1])).
    std::size_t node_count = node_position_.size();
    edges_.clear();
    for (const CrossingLink& link : samples.links) {
        int a = node_of_[static_cast<std::size_t>(link.a)], b = node_of_[static_cast<std::size_t>(link.b)];
        if (a < 0 || b < 0 || a == b) continue;
        edges_.emplace_back(a, b);
    }
    first_edge_.assign(node_count + 1, 0);
    for (auto [a, b] : edges_) {
        ++first_edge_[static_cast<std::size_t>(a) + 1];
        ++first_edge_[static_cast<std::size_t>(b) + 1];
    }
    for (std::size_t n = 0; n < node_count; ++n) first_edge_[n + 1] += first_edge_[n];
    edge_ids_.resize(2 * edges_.size());
    fill_.assign(first_edge_.begin(), first_edge_.end() - 1);
    for (std::size_t e = 0; e < edges_.size(); ++e) {
        edge_ids_[static_cast<std::size_t>(fill_[static_cast<std::size_t>(edges_[e].first)]++)] = static_cast<int>(e);
        edge_ids_[static_cast<std::size_t>(fill_[static_cast<std::size_t>(edges_[e].second)]++)] = static_cast<int>(e);
    }
    edge_used_.assign(edges_.size(), 0);
    // A ridge lying in the plane (the surface below it on both sides: a mesh's
    // ring of edges at a torus's top) is traced from both sides: every piece
    // of it is an edge twice over between two grid points on the plane. That
    // is a touch, not a boundary: both copies are left out of the chains
    // (walked, the two copies could make two loops round the ridge, of one
    // orientation, that filled what it encloses).
    ridge_.clear();
    for (std::size_t e = 0; e < edges_.size(); ++e) {
        auto [a, b] = edges_[e];
        if (node_on_vertex_[static_cast<std::size_t>(a)] && node_on_vertex_[static_cast<std::size_t>(b)])
            ridge_.push_back({std::min(a, b), std::max(a, b), static_cast<int>(e)});
    }
    std::sort(ridge_.begin(), ridge_.end());
    for (std::size_t k = 0; k + 1 < ridge_.size();) {
        std::size_t end = k + 1;
        while (end < ridge_.size() && ridge_[end][0] == ridge_[k][0] && ridge_[end][1] == ridge_[k][1]) ++end;
        if (end - k == 2) {
            for (std::size_t r = k; r < end; ++r) edge_used_[static_cast<std::size_t>(ridge_[r][2])] = 1;
            if (degenerate_points)
                for (int n : {ridge_[k][0], ridge_[k][1]})
                    degenerate_points->push_back(node_position_[static_cast<std::size_t>(n)]);
        }
        k = end;
    }
    // An unused edge at the node, or −1.
    auto unused_edge = [&](std::size_t node) {
        for (int k = first_edge_[node]; k < first_edge_[node + 1]; ++k) {
            int e = edge_ids_[static_cast<std::size_t>(k)];
            if (!edge_used_[static_cast<std::size_t>(e)]) return e;
        }
        return -1;
    };
    // 3. Walk chains: first from nodes of odd degree (open ends), then loops.
    struct Chain {
        std::vector<int> nodes;
        bool closed;
    };
    std::vector<Chain> chains;
    auto walk = [&](int start) {
        Chain chain{{start}, false};
        int current = start;
        for (;;) {
            int next_edge = unused_edge(static_cast<std::size_t>(current));
            if (next_edge < 0) break;
            edge_used_[static_cast<std::size_t>(next_edge)] = 1;
            auto [a, b] = edges_[static_cast<std::size_t>(next_edge)];
            current = a == current ? b : a;
            if (current == start) {
                chain.closed = true;
                break;
            }
            chain.nodes.push_back(current);
        }
        return chain;
    };
    for (std::size_t n = 0; n < node_count; ++n)
        if ((first_edge_[n + 1] - first_edge_[n]) % 2 == 1)
            while (unused_edge(n) >= 0) chains.push_back(walk(static_cast<int>(n)));
    for (std::size_t n = 0; n < node_count; ++n)
        while (unused_edge(n) >= 0) chains.push_back(walk(static_cast<int>(n)));
    // 4. Bridge open ends closer than τ (gaps between faces), nearest first.
    for (bool joined = true; joined;) {
        joined = false;
        double best = tolerance;
        std::size_t bi = 0, bj = 0;
        bool bi_end = false, bj_end = false;
        for (std::size_t i = 0; i < chains.size(); ++i) {
            if (chains[i].closed || chains[i].nodes.empty()) continue;
            for (std::size_t j = i; j < chains.size(); ++j) {
                if (chains[j].closed || chains[j].nodes.empty()) continue;
                for (int ei = 0; ei < 2; ++ei)
                    for (int ej = 0; ej < 2; ++ej) {
                        if (i == j && ei == ej) continue;
                        if (i == j && chains[i].nodes.size() < 3) continue;
                        int a = ei ? chains[i].nodes.back() : chains[i].nodes.front();
                        int b = ej ? chains[j].nodes.back() : chains[j].nodes.front();
                        double d = distance(node_position_[static_cast<std::size_t>(a)],
                                            node_position_[static_cast<std::size_t>(b)]);
                        if (d < best) {
                            best = d;
                            bi = i;
                            bj = j;
                            bi_end = ei;
                            bj_end = ej;
                            joined = true;
                        }
                    }
            }
        }
        if (!joined) break;
        if (bi == bj) {
            chains[bi].closed = true;
            continue;
        }
        std::vector<int> first = chains[bi].nodes, second = chains[bj].nodes;
        if (!bi_end) std::reverse(first.begin(), first.end());  // join at first's back
        if (bj_end) std::reverse(second.begin(), second.end());  // second starts at the join
        first.insert(first.end(), second.begin(), second.end());
        chains[bi].nodes = std::move(first);
        chains[bj].nodes.clear();
    }
    // How well the contour's direction agrees with material on its left: the
    // tangents at up to orientation_nodes nodes spread along it against the
    // sum of the horizontal outward normals of each node's crossings.
    auto material_alignment = [&](const std::vector<int>& nodes, const Contour& contour) {
        double alignment = 0;
        const std::size_t n = nodes.size();
        const std::size_t count = std::min(n, orientation_nodes);
        for (std::size_t k = 0; k < count; ++k) {
            const std::size_t i = k * n / count;
            const std::size_t next = contour.closed ? (i + 1) % n : std::min(i + 1, n - 1);
            const std::size_t previous = contour.closed ? (i + n - 1) % n : (i > 0 ? i - 1 : 0);
            const Vec2 tangent = contour.points[next] - contour.points[previous];
            Vec2 normal{0, 0};
            for (int c = node_first_crossing_[static_cast<std::size_t>(nodes[i])]; c >= 0;
                 c = next_crossing_[static_cast<std::size_t>(c)])
                normal = normal + outward_horizontal(samples.crossings[static_cast<std::size_t>(c)], tolerance);
            alignment += dot(tangent, Vec2{-normal.y, normal.x});
        }
        return alignment;
    };
    // 5. Contours: drop degenerate ones, orient the others from the normals.
    std::vector<Contour> contours;
    for (Chain& chain : chains) {
        if (chain.nodes.empty()) continue;
        Contour contour;
        contour.body = body;
        contour.closed = chain.closed;
        for (int n : chain.nodes) contour.points.push_back(node_position_[static_cast<std::size_t>(n)]);
        double length = perimeter(contour.points, contour.closed);
        bool degenerate = contour.points.size() < 2 || length <= merge_distance_mm ||
                          (contour.closed && (contour.points.size() < 3 ||
                                              std::abs(signed_area(contour.points)) <=
                                                  degenerate_width_mm * length));
        // A chain made only of grid points lying on the plane, enclosing a mere
        // sliver, is the plane touching the surface along a curve (traced
        // from both sides of it with different grids), not a contour.
        bool on_plane_only = std::all_of(chain.nodes.begin(), chain.nodes.end(), [&](int n) {
            return node_on_vertex_[static_cast<std::size_t>(n)];
        });
        if (!degenerate && on_plane_only && contour.closed &&
            std::abs(signed_area(contour.points)) <= touch_sliver_width * tolerance * length)
            degenerate = true;
        if (degenerate) {
            if (degenerate_points)
                degenerate_points->insert(degenerate_points->end(), contour.points.begin(),
                                          contour.points.end());
            continue;
        }
        // Open ones too: one that ends on a face in the plane is closed along
        // the face's edge (planar_closure.hpp), and keeps this direction.
        if (material_alignment(chain.nodes, contour) < 0) std::reverse(contour.points.begin(), contour.points.end());
        contours.push_back(std::move(contour));
    }
    return contours;
}

}  // namespace lamina
