// Inside-out bodies turned outward (see body_orientation.hpp).
#include "core/import/body_orientation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/import/trimmed_volume.hpp"
#include "core/model/model_checks.hpp"
#include "core/nurbs/transform.hpp"

namespace lamina {
namespace {

// A closed surface's divergence volume does not depend on where the origin
// is: moving the body by d adds d · ∮ n dA / 3, and ∮ n dA = 0 when nothing
// is missing. Measured about the body's own centre (so that a body far out
// on the bed does not magnify the quadrature error), then moved by half its
// size along each axis. The allowance is well above the quadrature's error on
// rational faces (~0.2 % of the volume) and well below what a missing face
// of any size worth noticing leaks.
constexpr double kClosedRelative = 0.05;

struct BoundedVolume {
    double volume = 0;
    bool closed = false;
};

BoundedVolume bounded_volume(const Body& body) {
    const Box3 bounds = body_bounds(body);
    const Vec3 size = bounds.max - bounds.min;
    const Body centred = translated(body, (bounds.min + bounds.max) * -0.5);
    BoundedVolume result;
    result.volume = trimmed_body_volume(centred);
    const double allowed = kClosedRelative * std::abs(result.volume);
    result.closed = std::abs(result.volume) > 0;
    for (const Vec3 step : {Vec3{size.x / 2, 0, 0}, Vec3{0, size.y / 2, 0}, Vec3{0, 0, size.z / 2}}) {
        if (!result.closed) break;
        result.closed = std::abs(trimmed_body_volume(translated(centred, step)) - result.volume) <= allowed;
    }
    return result;
}

std::string turn_inside_out_body(Body& body, std::size_t index, double bounded_volume) {
    for (Face& face : body.faces) face.reversed = !face.reversed;
    std::ostringstream message;
    message << "body " << index << " '" << body.name << "' is inside out: its faces' normals point into the "
            << "material (it bounds " << bounded_volume << " mm³); every face was turned, and it is "
            << "sliced as the solid it bounds (" << -bounded_volume << " mm³)";
    return message.str();
}

}  // namespace

std::vector<std::string> turn_inverted_bodies_outward(Model& model) {
    std::vector<std::string> warnings;
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
        Body& body = model.bodies[b];
        if (body.faces.empty()) continue;
        const BoundedVolume bounded = bounded_volume(body);
        if (bounded.closed && bounded.volume < 0)
            warnings.push_back(turn_inside_out_body(body, b, bounded.volume));
    }
    return warnings;
}

}  // namespace lamina
