// Volume of a trimmed body (see trimmed_volume.hpp).
#include "core/import/trimmed_volume.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/nurbs/surface_eval.hpp"
#include "core/slice/trim_region.hpp"

namespace lamina {

namespace {

// ⅓ S · (Su × Sv) at (u, v), or 0 outside the trim.
double integrand(const Face& face, double u, double v) {
    if (!inside_trim(face.trim, {u, v})) return 0;
    const SurfacePoint p = evaluate(face.surface, u, v);
    return dot(p.point, cross(p.du, p.dv)) / 3;
}

// The part of the domain the trim can reach: the box of its loops.
void integration_box(const Face& face, double& u0, double& u1, double& v0, double& v1) {
    const NurbsSurface& s = face.surface;
    u0 = s.u_min(), u1 = s.u_max(), v0 = s.v_min(), v1 = s.v_max();
    if (face.trim.empty()) return;
    double a = u1, b = u0, c = v1, d = v0;
    for (const TrimLoop& loop : face.trim)
        for (Vec2 p : loop) a = std::min(a, p.x), b = std::max(b, p.x), c = std::min(c, p.y), d = std::max(d, p.y);
    u0 = std::max(u0, a), u1 = std::min(u1, b), v0 = std::max(v0, c), v1 = std::min(v1, d);
}

}  // namespace

double trimmed_body_volume(const Body& body, int cells) {
    // Two-point Gauss-Legendre nodes on [0, 1] in cells wholly inside or
    // outside the trim; cells the trim boundary crosses are split 8 × 8.
    const double g = 0.5 / std::sqrt(3.0);
    const std::array<double, 2> nodes{0.5 - g, 0.5 + g};
    constexpr int kSplit = 8;
    double volume = 0;
    for (const Face& face : body.faces) {
        double u0, u1, v0, v1;
        integration_box(face, u0, u1, v0, v1);
        if (!(u1 > u0 && v1 > v0)) continue;
        const double du = (u1 - u0) / cells, dv = (v1 - v0) / cells;
        double face_sum = 0;
        for (int i = 0; i < cells; ++i) {
            for (int j = 0; j < cells; ++j) {
                const double ua = u0 + i * du, va = v0 + j * dv;
                const bool c00 = inside_trim(face.trim, {ua, va}), c10 = inside_trim(face.trim, {ua + du, va});
                const bool c01 = inside_trim(face.trim, {ua, va + dv}), c11 = inside_trim(face.trim, {ua + du, va + dv});
                if (c00 == c10 && c00 == c01 && c00 == c11) {
                    if (!c00 && !face.trim.empty()) continue;
                    double cell = 0;
                    for (double a : nodes)
                        for (double b : nodes) {
                            const SurfacePoint p = evaluate(face.surface, ua + a * du, va + b * dv);
                            cell += dot(p.point, cross(p.du, p.dv)) / 3;
                        }
                    face_sum += cell * du * dv / 4;
                } else {
                    double cell = 0;
                    for (int a = 0; a < kSplit; ++a)
                        for (int b = 0; b < kSplit; ++b)
                            cell += integrand(face, ua + (a + 0.5) * du / kSplit, va + (b + 0.5) * dv / kSplit);
                    face_sum += cell * du * dv / (kSplit * kSplit);
                }
            }
        }
        volume += face.reversed ? -face_sum : face_sum;
    }
    return volume;
}

}  // namespace lamina
