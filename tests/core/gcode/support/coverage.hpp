// Coverage by rasterising: lay a grid of sample points over a box, mark the
// points within half a line width of any extruded segment, and count how many
// of the points a test cares about (a predicate, e.g. "inside the exact
// section and inside the skin zone") are marked. Independent of Clipper and
// of the toolpath code.
#pragma once

#include <functional>
#include <vector>

#include "core/geometry/box.hpp"

namespace lamina::testing {

struct Segment {
    Vec2 a, b;
};

struct Coverage {
    std::size_t wanted = 0;
    std::size_t covered = 0;
    double fraction() const { return wanted == 0 ? 1.0 : static_cast<double>(covered) / static_cast<double>(wanted); }
    Coverage& operator+=(const Coverage& o) {
        wanted += o.wanted;
        covered += o.covered;
        return *this;
    }
};

Coverage measure_coverage(const std::vector<Segment>& segments, double radius, const Box2& box,
                          double pitch, const std::function<bool(Vec2)>& wanted);

}  // namespace lamina::testing
