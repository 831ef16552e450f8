// Volume of a trimmed body (see trimmed_volume.hpp).
#include "core/import/trimmed_volume.hpp"

#include <array>
#include <cmath>

#include "core/nurbs/surface_eval.hpp"

namespace lamina {

bool inside_trim(const std::vector<TrimLoop>& trim, Vec2 uv) {
    if (trim.empty()) return true;
    bool inside = false;
    for (const TrimLoop& loop : trim) {
        for (std::size_t i = 0, n = loop.size(), j = n - 1; i < n; j = i++) {
            const Vec2 a = loop[i], b = loop[j];
            if ((a.y > uv.y) != (b.y > uv.y) &&
                uv.x < (b.x - a.x) * (uv.y - a.y) / (b.y - a.y) + a.x)
                inside = !inside;
        }
    }
    return inside;
}

double trimmed_body_volume(const Body& body, int cells) {
    // Two-point Gauss-Legendre nodes on [0, 1].
    const double g = 0.5 / std::sqrt(3.0);
    const std::array<double, 2> nodes{0.5 - g, 0.5 + g};
    double volume = 0;
    for (const Face& face : body.faces) {
        const NurbsSurface& s = face.surface;
        const double u0 = s.u_min(), u1 = s.u_max(), v0 = s.v_min(), v1 = s.v_max();
        const double du = (u1 - u0) / cells, dv = (v1 - v0) / cells;
        double face_sum = 0;
        for (int i = 0; i < cells; ++i) {
            for (int j = 0; j < cells; ++j) {
                for (double a : nodes) {
                    for (double b : nodes) {
                        const double u = u0 + (i + a) * du, v = v0 + (j + b) * dv;
                        if (!inside_trim(face.trim, {u, v})) continue;
                        const SurfacePoint p = evaluate(s, u, v);
                        face_sum += dot(p.point, cross(p.du, p.dv));
                    }
                }
            }
        }
        face_sum *= du * dv / 4 / 3;
        volume += face.reversed ? -face_sum : face_sum;
    }
    return volume;
}

}  // namespace lamina
