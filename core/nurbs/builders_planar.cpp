// The planar solids of builders.hpp: the box and the stepped block, made of
// bilinear rectangles each oriented to face out of the solid.
#include <cmath>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "core/nurbs/builders.hpp"

namespace lamina {
namespace {

bool finite(Vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// A flat rectangle corner, corner + a, corner + b, corner + a + b as a degree
// 1 × 1 face whose Su × Sv points along `outward` (a and b are swapped if not).
Face rectangle(Vec3 corner, Vec3 a, Vec3 b, Vec3 outward) {
    if (dot(cross(a, b), outward) < 0) std::swap(a, b);
    Face face;
    NurbsSurface& s = face.surface;
    s.degree_u = 1;
    s.degree_v = 1;
    s.rows = 2;
    s.cols = 2;
    s.knots_u = {0, 0, 1, 1};
    s.knots_v = {0, 0, 1, 1};
    s.control_points = {{corner, 1}, {corner + b, 1}, {corner + a, 1}, {corner + a + b, 1}};
    return face;
}

// The six sides of [min, max], in the order −z, +z, −x, +x, −y, +y; `with_bottom`
// and `with_top` drop the horizontal ones the stepped block replaces.
void add_block_sides(std::vector<Face>& faces, Vec3 min, Vec3 max, bool with_bottom,
                     bool with_top) {
    const Vec3 size = max - min;
    const Vec3 dx{size.x, 0, 0}, dy{0, size.y, 0}, dz{0, 0, size.z};
    if (with_bottom) faces.push_back(rectangle(min, dx, dy, {0, 0, -1}));
    if (with_top) faces.push_back(rectangle(min + dz, dx, dy, {0, 0, 1}));
    faces.push_back(rectangle(min, dy, dz, {-1, 0, 0}));
    faces.push_back(rectangle(min + dx, dy, dz, {1, 0, 0}));
    faces.push_back(rectangle(min, dx, dz, {0, -1, 0}));
    faces.push_back(rectangle(min + dy, dx, dz, {0, 1, 0}));
}

void require_size(Vec3 size, const std::string& builder, const std::string& field) {
    if (!(finite(size) && size.x > 0 && size.y > 0 && size.z > 0)) {
        throw InputError(builder + ": every component of " + field + " must be a positive number");
    }
}

}  // namespace

Body make_box(Vec3 min, Vec3 max, std::string name) {
    if (!finite(min)) throw InputError("make_box: min must be finite");
    if (!finite(max)) throw InputError("make_box: max must be finite");
    require_size(max - min, "make_box", "max - min");
    Body body{std::move(name), {}};
    add_block_sides(body.faces, min, max, true, true);
    return body;
}

Body make_stepped_block(Vec3 base_min, Vec3 base_size, Vec3 top_size, std::string name) {
    const std::string builder = "make_stepped_block";
    if (!finite(base_min)) throw InputError(builder + ": base_min must be finite");
    require_size(base_size, builder, "base_size");
    require_size(top_size, builder, "top_size");
    if (!(top_size.x < base_size.x && top_size.y < base_size.y)) {
        throw InputError(builder + ": top_size must be smaller than base_size in x and y");
    }
    const Vec3 base_max = base_min + base_size;
    const double step_z = base_max.z;
    const Vec3 top_min{base_min.x + 0.5 * (base_size.x - top_size.x),
                       base_min.y + 0.5 * (base_size.y - top_size.y), step_z};
    const Vec3 top_max = top_min + top_size;

    Body body{std::move(name), {}};
    add_block_sides(body.faces, base_min, base_max, true, false);
    // The step: the base's top minus the upper block's footprint, as a strip
    // in front, one behind, and one on each side between them.
    const Vec3 up{0, 0, 1};
    const double front = top_min.y - base_min.y;
    const double back = base_max.y - top_max.y;
    const double middle = top_size.y;
    body.faces.push_back(
        rectangle({base_min.x, base_min.y, step_z}, {base_size.x, 0, 0}, {0, front, 0}, up));
    body.faces.push_back(
        rectangle({base_min.x, top_max.y, step_z}, {base_size.x, 0, 0}, {0, back, 0}, up));
    body.faces.push_back(rectangle({base_min.x, top_min.y, step_z}, {top_min.x - base_min.x, 0, 0},
                                   {0, middle, 0}, up));
    body.faces.push_back(rectangle({top_max.x, top_min.y, step_z}, {base_max.x - top_max.x, 0, 0},
                                   {0, middle, 0}, up));
    add_block_sides(body.faces, top_min, top_max, false, true);
    return body;
}

}  // namespace lamina
