// Clipper-backed region operations (see region_ops.hpp). Coordinates are
// scaled to integers at 1e5 per millimetre, far below any printable detail
// and far inside Clipper's 64-bit range for any printer bed.
#include "core/toolpath/region_ops.hpp"

#include <cmath>

#include <polyclipping/clipper.hpp>

namespace lamina::toolpath {

namespace {

constexpr double kScale = 1e5;          // integer units per millimetre
constexpr double kMiterLimit = 3.0;     // mitred corners up to 3 × delta

ClipperLib::Path to_path(const Ring& ring) {
    ClipperLib::Path path;
    path.reserve(ring.size());
    for (Vec2 p : ring) {
        path.emplace_back(static_cast<ClipperLib::cInt>(std::llround(p.x * kScale)),
                          static_cast<ClipperLib::cInt>(std::llround(p.y * kScale)));
    }
    return path;
}

Ring to_ring(const ClipperLib::Path& path) {
    Ring ring;
    ring.reserve(path.size());
    for (const ClipperLib::IntPoint& p : path) {
        ring.push_back({static_cast<double>(p.X) / kScale, static_cast<double>(p.Y) / kScale});
    }
    return ring;
}

// Each region's outer ring counter-clockwise and holes clockwise, so that
// non-zero filling gives the union of the regions.
ClipperLib::Paths to_paths(const Regions& regions) {
    ClipperLib::Paths paths;
    for (const Region& region : regions) {
        if (region.outer.size() < 3) continue;
        ClipperLib::Path outer = to_path(region.outer);
        if (!ClipperLib::Orientation(outer)) ClipperLib::ReversePath(outer);
        paths.push_back(std::move(outer));
        for (const Ring& hole : region.holes) {
            if (hole.size() < 3) continue;
            ClipperLib::Path path = to_path(hole);
            if (ClipperLib::Orientation(path)) ClipperLib::ReversePath(path);
            paths.push_back(std::move(path));
        }
    }
    return paths;
}

void collect_regions(const ClipperLib::PolyNode& node, Regions& out) {
    for (const ClipperLib::PolyNode* child : node.Childs) {
        // Children of the tree root and of holes are outer rings.
        Region region;
        region.outer = to_ring(child->Contour);
        for (const ClipperLib::PolyNode* hole : child->Childs) {
            region.holes.push_back(to_ring(hole->Contour));
            collect_regions(*hole, out);
        }
        out.push_back(std::move(region));
    }
}

Regions from_tree(const ClipperLib::PolyTree& tree) {
    Regions out;
    collect_regions(tree, out);
    return out;
}

Regions run_clipper(const ClipperLib::Paths& subject, const ClipperLib::Paths* clip,
                    ClipperLib::ClipType type) {
    ClipperLib::Clipper clipper;
    clipper.AddPaths(subject, ClipperLib::ptSubject, true);
    if (clip != nullptr) clipper.AddPaths(*clip, ClipperLib::ptClip, true);
    ClipperLib::PolyTree tree;
    clipper.Execute(type, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    return from_tree(tree);
}

}  // namespace

Regions offset_regions(const Regions& regions, double delta_mm) {
    // Union first so that overlapping input regions offset as one area.
    ClipperLib::Paths united;
    {
        ClipperLib::Clipper clipper;
        clipper.AddPaths(to_paths(regions), ClipperLib::ptSubject, true);
        clipper.Execute(ClipperLib::ctUnion, united, ClipperLib::pftNonZero,
                        ClipperLib::pftNonZero);
    }
    ClipperLib::ClipperOffset offset(kMiterLimit);
    offset.AddPaths(united, ClipperLib::jtMiter, ClipperLib::etClosedPolygon);
    ClipperLib::PolyTree tree;
    offset.Execute(tree, delta_mm * kScale);
    return from_tree(tree);
}

Regions open_regions(const Regions& regions, double width_mm) {
    return offset_regions(offset_regions(regions, -width_mm), width_mm);
}

Regions unite_regions(const Regions& regions) {
    return run_clipper(to_paths(regions), nullptr, ClipperLib::ctUnion);
}

Regions intersect_regions(const Regions& a, const Regions& b) {
    ClipperLib::Paths clip = to_paths(b);
    return run_clipper(to_paths(a), &clip, ClipperLib::ctIntersection);
}

Regions subtract_regions(const Regions& a, const Regions& b) {
    ClipperLib::Paths clip = to_paths(b);
    return run_clipper(to_paths(a), &clip, ClipperLib::ctDifference);
}

double regions_area(const Regions& regions) {
    double area = 0;
    for (const Region& region : regions) {
        area += std::abs(signed_area(region.outer));
        for (const Ring& hole : region.holes) area -= std::abs(signed_area(hole));
    }
    return area;
}

}  // namespace lamina::toolpath
