// Clipper union and PolyTree → Region conversion.
#include "core/slice/region_union.hpp"

#include <algorithm>
#include <cmath>
#include <polyclipping/clipper.hpp>

#include "core/slice/contour_chains.hpp"
#include "core/slice/shared_boundary.hpp"

namespace lamina {
namespace {

constexpr double scale = 1e9;        // integer units per mm
constexpr double min_area_mm2 = 1e-14;  // results with less area are no region

ClipperLib::Path to_path(const Ring& ring, bool make_ccw) {
    ClipperLib::Path path;
    path.reserve(ring.size());
    for (const Vec2& p : ring)
        path.emplace_back(static_cast<ClipperLib::cInt>(std::llround(p.x * scale)),
                          static_cast<ClipperLib::cInt>(std::llround(p.y * scale)));
    if (make_ccw && !ClipperLib::Orientation(path)) ClipperLib::ReversePath(path);
    return path;
}

Ring to_ring(const ClipperLib::Path& path) {
    Ring ring;
    ring.reserve(path.size());
    for (const auto& p : path)
        ring.push_back({static_cast<double>(p.X) / scale, static_cast<double>(p.Y) / scale});
    return ring;
}

double perimeter(const Ring& ring) {
    double length = 0;
    for (std::size_t i = 0, n = ring.size(); i < n; ++i) length += distance(ring[i], ring[(i + 1) % n]);
    return length;
}

// A hole narrower on average than `min_width` is a sliver between faces.
bool is_sliver(const Ring& hole, double min_width) {
    if (min_width <= 0) return false;
    const double p = perimeter(hole);
    return p > 0 && 2 * std::abs(signed_area(hole)) / p < min_width;
}

// A region narrower on average than `min_width` and of less area than a
// square of that side is a sliver too: a lobe where a fitted ring overshoots
// its neighbour by 1e-4 mm (boxed_sphere at z = -3.5232, τ = 0.05, where its
// box's flat side meets a blend: 6e-8 mm², 2.5e-6 mm wide). A real section
// that thin and small is a strip under τ/50 wide (τ/10 the sliver width) or
// a speck, whose touch stands in for it.
bool is_sliver_region(const Ring& outer, double min_width) {
    return is_sliver(outer, min_width) && std::abs(signed_area(outer)) < min_width * min_width;
}

void collect(const ClipperLib::PolyNode& node, double min_hole_width, std::vector<Region>& out) {
    for (const ClipperLib::PolyNode* outer : node.Childs) {
        Region region;
        region.outer = to_ring(outer->Contour);
        if (std::abs(signed_area(region.outer)) >= min_area_mm2 && !is_sliver_region(region.outer, min_hole_width)) {
            for (const ClipperLib::PolyNode* hole : outer->Childs) {
                Ring ring = to_ring(hole->Contour);
                if (std::abs(signed_area(ring)) >= min_area_mm2 && !is_sliver(ring, min_hole_width))
                    region.holes.push_back(std::move(ring));
            }
            out.push_back(std::move(region));
        }
        for (const ClipperLib::PolyNode* hole : outer->Childs) collect(*hole, min_hole_width, out);
    }
}

}  // namespace

int winding_number(const Ring& ring, Vec2 p) {
    int winding = 0;
    for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
        Vec2 a = ring[i], b = ring[(i + 1) % n];
        if (a.y <= p.y) {
            if (b.y > p.y && cross(b - a, p - a) > 0) ++winding;
        } else if (b.y <= p.y && cross(b - a, p - a) < 0) {
            --winding;
        }
    }
    return winding;
}

namespace {

// The union of the in-plane material: each footprint (made counter-clockwise)
// and each face (its own rings, non-zero) filled on its own, then united.
ClipperLib::Paths planar_material(const std::vector<Ring>& planar_outlines,
                                  const std::vector<std::vector<Ring>>& planar_faces) {
    std::vector<ClipperLib::Paths> groups;
    ClipperLib::Paths footprints;
    for (const Ring& ring : planar_outlines)
        if (ring.size() >= 3) footprints.push_back(to_path(ring, true));
    if (!footprints.empty()) groups.push_back(std::move(footprints));
    for (const std::vector<Ring>& face : planar_faces) {
        ClipperLib::Paths rings, filled;
        for (const Ring& ring : face)
            if (ring.size() >= 3) rings.push_back(to_path(ring, false));
        // Filled under the non-zero rule (SimplifyPolygons without its
        // strictly-simple pass, which compares every vertex of an output
        // polygon with every other: a third of a cone's base layer).
        ClipperLib::Clipper fill;
        fill.AddPaths(rings, ClipperLib::ptSubject, true);
        fill.Execute(ClipperLib::ctUnion, filled, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
        if (!filled.empty()) groups.push_back(std::move(filled));
    }
    ClipperLib::Paths united;
    for (const ClipperLib::Paths& group : groups) {
        ClipperLib::Clipper clipper;
        clipper.AddPaths(united, ClipperLib::ptSubject, true);
        clipper.AddPaths(group, ClipperLib::ptClip, true);
        ClipperLib::Paths next;
        clipper.Execute(ClipperLib::ctUnion, next, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
        united = std::move(next);
    }
    return united;
}

}  // namespace

std::vector<Region> union_regions(const std::vector<Ring>& loops,
                                  const std::vector<Ring>& planar_outlines,
                                  double min_hole_width_mm) {
    return union_regions(loops, planar_outlines, {}, min_hole_width_mm);
}

std::vector<Region> union_regions(const std::vector<Ring>& loops,
                                  const std::vector<Ring>& planar_outlines,
                                  const std::vector<std::vector<Ring>>& planar_faces,
                                  double min_hole_width_mm) {
    ClipperLib::Paths subject;
    for (const Ring& ring : loops)
        if (ring.size() >= 3) subject.push_back(to_path(ring, false));
    const ClipperLib::Paths planar = planar_material(planar_outlines, planar_faces);
    // For the shared boundaries: footprints counter-clockwise, faces' rings as
    // oriented (a hole clockwise, antiparallel to a rod that fills it).
    std::vector<Ring> planar_ccw;
    for (const Ring& ring : planar_outlines)
        if (ring.size() >= 3) planar_ccw.push_back(signed_area(ring) < 0 ? Ring(ring.rbegin(), ring.rend()) : ring);
    for (const std::vector<Ring>& face : planar_faces)
        for (const Ring& ring : face)
            if (ring.size() >= 3) planar_ccw.push_back(ring);
    // Loops that share a piece of boundary (touching bodies) are joined by
    // strips over it: Clipper does not reliably unite polygons that only touch.
    std::vector<const Ring*> rings;
    for (const Ring& ring : loops)
        if (ring.size() >= 3) rings.push_back(&ring);
    for (const Ring& ring : planar_ccw) rings.push_back(&ring);
    // Within a thousandth of the sliver width (τ/10⁴ in the slicer: rounding,
    // not a gap) along 20 sliver widths (2τ): a point tangency between curves
    // of relative radius below (2τ)² / (8τ/10⁴) = 5000τ never qualifies.
    // Next to such a run, wedges thinner than the sliver width are covered too.
    const SharedBoundaryRule shared{min_hole_width_mm / 1000, 20 * min_hole_width_mm, min_hole_width_mm};
    ClipperLib::Paths strips;
    for (const Ring& strip : shared_boundary_strips(rings, shared)) strips.push_back(to_path(strip, true));
    // Loops and strips first (all the strips counter-clockwise), then the
    // in-plane material, so no strip or loop cancels a planar face's hole
    // winding (or the other way round).
    // Without in-plane material the first union is the answer.
    ClipperLib::PolyTree tree;
    ClipperLib::Clipper first;
    first.AddPaths(subject, ClipperLib::ptSubject, true);
    first.AddPaths(strips, ClipperLib::ptClip, true);
    if (planar.empty()) {
        first.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    } else {
        ClipperLib::Paths bodies;
        first.Execute(ClipperLib::ctUnion, bodies, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
        ClipperLib::Clipper clipper;
        clipper.AddPaths(bodies, ClipperLib::ptSubject, true);
        clipper.AddPaths(planar, ClipperLib::ptClip, true);
        clipper.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    }
    std::vector<Region> regions;
    collect(tree, min_hole_width_mm, regions);
    if (!planar.empty()) {
        // Planar where the union of the in-plane outlines overlaps the region.
        const ClipperLib::Paths& planar_union = planar;
        for (Region& region : regions) {
            const ClipperLib::Path outer = to_path(region.outer, false);
            for (const auto& path : planar_union) {
                if (!ClipperLib::Orientation(path) || path.empty()) continue;
                // A vertex of the planar union lies on or inside exactly one
                // region. On its boundary, rounding may put it a unit outside
                // (a contour through the same edge's exact points, between
                // them): a few vertices spread along the path are asked.
                const std::size_t probes = std::min<std::size_t>(path.size(), 16);
                bool inside = false;
                for (std::size_t k = 0; k < probes && !inside; ++k)
                    inside = ClipperLib::PointInPolygon(path[k * path.size() / probes], outer) != 0;
                if (inside) {
                    region.planar = true;
                    break;
                }
            }
        }
    }
    return regions;
}

}  // namespace lamina
