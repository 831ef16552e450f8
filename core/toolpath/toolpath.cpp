// Small helpers on the toolpath value types (see toolpath.hpp).
#include "core/toolpath/toolpath.hpp"

namespace lamina::toolpath {

const char* to_string(PathRole role) {
    switch (role) {
        case PathRole::skirt: return "SKIRT";
        case PathRole::outer_wall: return "WALL-OUTER";
        case PathRole::inner_wall: return "WALL-INNER";
        case PathRole::skin: return "SKIN";
        case PathRole::infill: return "FILL";
    }
    return "FILL";
}

double path_length(const ExtrusionPath& path) {
    double length = 0;
    for (std::size_t i = 1; i < path.points.size(); ++i) {
        length += distance(path.points[i - 1], path.points[i]);
    }
    if (path.closed && path.points.size() > 1) {
        length += distance(path.points.back(), path.points.front());
    }
    return length;
}

}  // namespace lamina::toolpath
