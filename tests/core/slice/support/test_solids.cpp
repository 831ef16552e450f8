// Building the test solids (see test_solids.hpp): the same dimensions as the
// exact sections, then the placement's rotation about z and translation.
#include "tests/core/slice/support/test_solids.hpp"

#include "core/nurbs/builders.hpp"
#include "core/nurbs/transform.hpp"

namespace lamina::testing {

namespace {

Model model_in_place(SolidKind kind) {
    Model m;
    switch (kind) {
        case SolidKind::sphere: m.bodies = {make_sphere({0, 0, 20}, 20)}; break;
        case SolidKind::torus: m.bodies = {make_torus({0, 0, 5}, 20, 5)}; break;
        case SolidKind::cone: m.bodies = {make_cone({0, 0, 0}, 20, 30)}; break;
        case SolidKind::cylinder: m.bodies = {make_cylinder({-30, 0, 10}, {30, 0, 10}, 10)}; break;
        case SolidKind::box: m.bodies = {make_box({-20, -15, 0}, {20, 15, 20})}; break;
        case SolidKind::stepped_two_bodies:
            m.bodies = {make_box({-20, -20, 0}, {20, 20, 10}, "base"), make_box({-10, -10, 10}, {10, 10, 20}, "top")};
            break;
        case SolidKind::stepped_one_body:
            m.bodies = {make_stepped_block({-20, -20, 0}, {40, 40, 10}, {20, 20, 10})};
            break;
        case SolidKind::two_spheres:
            m.bodies = {make_sphere({-10, 0, 15}, 15, "left"), make_sphere({10, 0, 15}, 15, "right")};
            break;
        case SolidKind::hollow_sphere: m.bodies = {make_hollow_sphere({0, 0, 20}, 20, 15)}; break;
    }
    return m;
}

}  // namespace

Model solid_model(SolidKind kind, const Placement& placement) {
    Model m = model_in_place(kind);
    if (placement.identity()) return m;
    if (placement.angle_radians != 0) m = rotated(std::move(m), {0, 0, 1}, placement.angle_radians);
    if (!(placement.offset == Vec3{})) m = translated(std::move(m), placement.offset);
    return m;
}

}  // namespace lamina::testing
