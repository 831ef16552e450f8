// Clipper conversions (see clipper_rings.hpp).
#include "bench/compare/lib/clipper_rings.hpp"

#include <cmath>

namespace lamina::compare {
namespace {

void collect(const ClipperLib::PolyNode& node, std::vector<Region>& out) {
    for (const ClipperLib::PolyNode* outer : node.Childs) {
        Region region;
        region.outer = from_clipper(outer->Contour);
        for (const ClipperLib::PolyNode* hole : outer->Childs) region.holes.push_back(from_clipper(hole->Contour));
        out.push_back(std::move(region));
        for (const ClipperLib::PolyNode* hole : outer->Childs) collect(*hole, out);
    }
}

}  // namespace

ClipperLib::Path to_clipper(const std::vector<Vec2>& ring, Vec2 shift) {
    ClipperLib::Path path;
    path.reserve(ring.size());
    for (Vec2 p : ring)
        path.emplace_back(static_cast<ClipperLib::cInt>(std::llround((p.x + shift.x) * kClipperScale)),
                          static_cast<ClipperLib::cInt>(std::llround((p.y + shift.y) * kClipperScale)));
    return path;
}

Ring from_clipper(const ClipperLib::Path& path) {
    Ring ring;
    ring.reserve(path.size());
    for (const ClipperLib::IntPoint& p : path)
        ring.push_back({static_cast<double>(p.X) / kClipperScale, static_cast<double>(p.Y) / kClipperScale});
    return ring;
}

std::vector<Region> regions_of(const ClipperLib::PolyNode& tree) {
    std::vector<Region> out;
    collect(tree, out);
    return out;
}

}  // namespace lamina::compare
