// Scoring against a polygon section (see polygon_score.hpp).
#include "bench/compare/lib/polygon_score.hpp"

#include "bench/compare/lib/clipper_rings.hpp"
#include "bench/compare/lib/segment_distance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <polyclipping/clipper.hpp>

#include "tests/core/slice/support/section_metrics.hpp"

namespace lamina::compare {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}

// How far the vertices of `ring` get from the exact outer ring (coarse: for pairing).
double farthest_vertex(const Ring& ring, const SegmentDistance& exact_outer) {
    double worst = 0;
    const std::size_t step = std::max<std::size_t>(1, ring.size() / 64);
    for (std::size_t k = 0; k < ring.size(); k += step) worst = std::max(worst, exact_outer.distance(ring[k]));
    return worst;
}

// Whether every point of the polygon is within tolerance/2 of its outline:
// thinner than the manufacturing resolution, it may be dropped (as the
// analytic oracle lets a slicer drop regions and holes thinner than τ).
bool thinner_than(const Ring& ring, double tolerance) {
    ClipperLib::Path path = to_clipper(ring);
    if (!ClipperLib::Orientation(path)) ClipperLib::ReversePath(path);
    ClipperLib::ClipperOffset shrink;
    shrink.AddPath(path, ClipperLib::jtMiter, ClipperLib::etClosedPolygon);
    ClipperLib::Paths inner;
    shrink.Execute(inner, -tolerance / 2 * kClipperScale);
    return inner.empty();
}

void pair_regions(const Layer& layer, const PolygonSection& exact, double tolerance, std::vector<std::string>& out) {
    std::vector<SegmentDistance> outers(exact.regions.size());
    for (std::size_t j = 0; j < exact.regions.size(); ++j) {
        outers[j].add(exact.regions[j].outer, true);
        outers[j].build();
    }
    // A region belongs to the exact region whose outline its own follows;
    // farther than this from every exact outline, it is spurious.
    const double reach = 4 * tolerance + 0.1;
    std::vector<std::vector<std::size_t>> assigned(exact.regions.size());
    for (std::size_t i = 0; i < layer.regions.size(); ++i) {
        double best = kInf;
        std::size_t best_j = 0;
        for (std::size_t j = 0; j < outers.size(); ++j) {
            const double d = farthest_vertex(layer.regions[i].outer, outers[j]);
            if (d < best) best = d, best_j = j;
        }
        if (best > reach) {
            out.push_back("spurious region " + std::to_string(i) + " (area " + fmt(testing::region_area(layer.regions[i])) +
                          "): no exact region has this outline");
            continue;
        }
        assigned[best_j].push_back(i);
    }
    for (std::size_t j = 0; j < exact.regions.size(); ++j) {
        const Region& want = exact.regions[j];
        const std::string what = "region of area " + fmt(testing::region_area(want));
        if (assigned[j].empty()) {
            if (!thinner_than(want.outer, tolerance)) out.push_back("missing " + what + ": no output region follows it");
            continue;
        }
        if (assigned[j].size() > 1) {
            out.push_back(what + " came out as " + std::to_string(assigned[j].size()) + " regions");
            continue;
        }
        const Region& got = layer.regions[assigned[j].front()];
        std::size_t thin = 0;
        for (const Ring& h : want.holes) thin += thinner_than(h, tolerance) ? 1 : 0;
        const std::size_t required = want.holes.size() - thin;
        if (got.holes.size() < required || got.holes.size() > want.holes.size())
            out.push_back(what + ": expected " + std::to_string(required) +
                          (thin > 0 ? " to " + std::to_string(want.holes.size()) : std::string()) + " hole(s), got " +
                          std::to_string(got.holes.size()));
        if (got.planar != want.planar)
            out.push_back(what + ": planar flag expected " + (want.planar ? "true" : "false") + ", got " +
                          (got.planar ? "true" : "false"));
    }
}

std::vector<const Ring*> rings_of(const std::vector<Region>& regions) {
    std::vector<const Ring*> rings;
    for (const Region& r : regions) {
        rings.push_back(&r.outer);
        for (const Ring& h : r.holes) rings.push_back(&h);
    }
    return rings;
}

}  // namespace

LayerScore score_against_polygons(const Layer& layer, const PolygonSection& exact, double tolerance) {
    LayerScore score;
    std::size_t thin = 0;
    for (const Region& r : exact.regions) thin += thinner_than(r.outer, tolerance) ? 1 : 0;
    if (layer.regions.size() + thin < exact.regions.size() || layer.regions.size() > exact.regions.size())
        score.topology_errors.push_back("expected " + std::to_string(exact.regions.size()) + " region(s), got " +
                                        std::to_string(layer.regions.size()));
    pair_regions(layer, exact, tolerance, score.topology_errors);
    double area = 0;
    for (const Region& r : layer.regions) area += testing::region_area(r);
    for (const Region& r : exact.regions) score.exact_area += testing::region_area(r);
    score.area_error = std::abs(area - score.exact_area);
    score.hausdorff = ring_hausdorff(rings_of(layer.regions), rings_of(exact.regions), tolerance / 10);
    return score;
}

}  // namespace lamina::compare
