// Measuring a slicer's layer against the exact section of exact_sections.hpp:
// ring orientation (signed area), hole containment, the symmetric Hausdorff
// distance between the output rings and the exact curves (the exact curves
// sampled at a spacing far below τ, distances measured to the polylines both
// ways), region areas against the area of the τ-band around the exact curves,
// and the whole comparison of topology, touches and geometry as a list of
// human-readable differences (empty: the layer is right).
#pragma once

#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/geometry/ring_area.hpp"
#include "core/slice/layer.hpp"
#include "tests/core/slice/support/exact_sections.hpp"

namespace lamina::testing {

// Material area of a region: |outer| − Σ|holes| (independent of orientation).
double region_area(const Region& region);
bool point_in_ring(Vec2 p, const Ring& ring);

// The distance from a point to a set of polylines, with a bucket grid so that
// queries cost a few segments rather than all of them.
class PolylineDistance {
public:
    explicit PolylineDistance(double cell_size);
    void add(const std::vector<Vec2>& points, bool closed);
    bool empty() const { return segments_.empty(); }
    double distance(Vec2 p) const;

private:
    struct Segment {
        Vec2 a, b;
    };
    static long long key(long long ix, long long iy) { return ix * 4000037LL + iy; }
    long long cell_of(double v) const { return static_cast<long long>(std::floor(v / cell_)); }
    double brute_force(Vec2 p) const;
    double cell_;
    std::vector<Segment> segments_;
    std::unordered_map<long long, std::vector<std::size_t>> buckets_;  // cell → segments crossing it
};

struct Hausdorff {
    double output_to_exact = 0;  // farthest output point from the exact curves
    double exact_to_output = 0;  // farthest exact point from the output rings
    Vec2 worst_output_point, worst_exact_point;
    double value() const { return output_to_exact > exact_to_output ? output_to_exact : exact_to_output; }
};

// Both ways, sampling the exact curves and the output edges every `spacing`.
Hausdorff hausdorff(const std::vector<const Ring*>& output_rings, const std::vector<const ExactLoop*>& exact,
                    double spacing);

// Area of the band of half-width τ around the curves: Σ length · 2τ.
double band_area(const std::vector<const ExactLoop*>& exact, double tolerance);

// Every way in which `layer` differs from `exact` at tolerance τ, each one
// sentence saying what was expected and what was got. Empty: they agree.
std::vector<std::string> compare_layer(const Layer& layer, const ExactSection& exact, double tolerance);

}  // namespace lamina::testing
