// An open contour closed along an in-plane face's ring.
#include "core/slice/planar_closure.hpp"

#include <algorithm>
#include <limits>

namespace lamina {
namespace {

// The nearest point of a closed ring to p: its segment (from ring[index] to
// ring[index + 1]), the fraction along it, and the distance.
struct RingPoint {
    std::size_t index = 0;
    double fraction = 0;
    double distance = std::numeric_limits<double>::infinity();
    Vec2 point;
};

RingPoint nearest_on_ring(const Ring& ring, Vec2 p) {
    RingPoint best;
    for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
        const Vec2 a = ring[i], b = ring[(i + 1) % n];
        const Vec2 ab = b - a;
        const double length2 = dot(ab, ab);
        const double f = length2 > 0 ? std::clamp(dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
        const Vec2 q = a + ab * f;
        const double d = distance(p, q);
        if (d < best.distance) best = {i, f, d, q};
    }
    return best;
}

}  // namespace

std::optional<Ring> close_along_planar_face(const std::vector<Vec2>& chain,
                                            const std::vector<std::vector<Ring>>& face_rings,
                                            double tolerance) {
    if (chain.size() < 2) return std::nullopt;
    for (const std::vector<Ring>& face : face_rings)
        for (const Ring& ring : face) {
            if (ring.size() < 3) continue;
            const RingPoint from = nearest_on_ring(ring, chain.back());
            const RingPoint to = nearest_on_ring(ring, chain.front());
            if (from.distance > tolerance || to.distance > tolerance) continue;
            Ring closed = chain;
            closed.push_back(from.point);
            // Along the ring from `from` to `to`: the vertices after from's
            // segment start, up to to's segment start (none when `to` lies
            // ahead on the same segment).
            const std::size_t n = ring.size();
            const bool same_segment = from.index == to.index && from.fraction <= to.fraction;
            if (!same_segment)
                for (std::size_t k = (from.index + 1) % n;; k = (k + 1) % n) {
                    closed.push_back(ring[k]);
                    if (k == to.index) break;
                }
            closed.push_back(to.point);
            return closed;
        }
    return std::nullopt;
}

}  // namespace lamina
