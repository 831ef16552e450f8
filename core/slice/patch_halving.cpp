// Allocation-free de Casteljau halving: see patch_halving.hpp.
#include "core/slice/patch_halving.hpp"

#include <cstddef>

#include "core/nurbs/knot_vector.hpp"

namespace lamina {

void halve_into(const BezierPatch& patch, bool along_s, BezierPatch& first, BezierPatch& second) {
    constexpr double at = 0.5;
    for (BezierPatch* half : {&first, &second}) {
        half->degree_u = patch.degree_u;
        half->degree_v = patch.degree_v;
        half->control_points.resize(patch.control_points.size());
        half->domain = patch.domain;
    }
    const int lines = along_s ? patch.cols() : patch.rows();
    const int count = along_s ? patch.rows() : patch.cols();
    Vec4 curve[kMaxDegree + 1];
    for (int line = 0; line < lines; ++line) {
        for (int m = 0; m < count; ++m) curve[m] = along_s ? patch.cp(m, line) : patch.cp(line, m);
        const int n = count - 1;
        (along_s ? first.cp(0, line) : first.cp(line, 0)) = curve[0];
        (along_s ? second.cp(n, line) : second.cp(line, n)) = curve[n];
        for (int level = 1; level <= n; ++level) {
            for (int i = 0; i + level <= n; ++i) curve[i] = curve[i] * (1 - at) + curve[i + 1] * at;
            (along_s ? first.cp(level, line) : first.cp(line, level)) = curve[0];
            (along_s ? second.cp(n - level, line) : second.cp(line, n - level)) = curve[n - level];
        }
    }
    if (along_s) {
        const double middle = patch.domain.u_at(at);
        first.domain.u1 = middle;
        second.domain.u0 = middle;
    } else {
        const double middle = patch.domain.v_at(at);
        first.domain.v1 = middle;
        second.domain.v0 = middle;
    }
}

}  // namespace lamina
