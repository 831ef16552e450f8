// De Casteljau subdivision of rational Bezier patches on homogeneous points.
#include "core/nurbs/subdivision.hpp"

#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace lamina {
namespace {

// Splits the curve `points` at s in place: `left` and `right` receive the
// control points of [0, s] and [s, 1].
void split_curve(std::vector<Vec4>& points, double s, std::vector<Vec4>& left,
                 std::vector<Vec4>& right) {
    const std::size_t n = points.size() - 1;
    left.resize(n + 1);
    right.resize(n + 1);
    left[0] = points[0];
    right[n] = points[n];
    for (std::size_t level = 1; level <= n; ++level) {
        for (std::size_t i = 0; i + level <= n; ++i) {
            points[i] = points[i] * (1 - s) + points[i + 1] * s;
        }
        left[level] = points[0];
        right[n - level] = points[n - level];
    }
}

std::pair<BezierPatch, BezierPatch> split(const BezierPatch& patch, double at, bool along_u) {
    if (!(at > 0 && at < 1)) {
        throw InputError(std::string(along_u ? "split_u" : "split_v") +
                         ": the split parameter must lie strictly between 0 and 1, got " +
                         std::to_string(at));
    }
    BezierPatch first = patch;
    BezierPatch second = patch;
    const int lines = along_u ? patch.cols() : patch.rows();
    const int count = along_u ? patch.rows() : patch.cols();
    std::vector<Vec4> curve(static_cast<std::size_t>(count)), left, right;
    for (int line = 0; line < lines; ++line) {
        for (int m = 0; m < count; ++m) {
            curve[static_cast<std::size_t>(m)] = along_u ? patch.cp(m, line) : patch.cp(line, m);
        }
        split_curve(curve, at, left, right);
        for (int m = 0; m < count; ++m) {
            const auto um = static_cast<std::size_t>(m);
            (along_u ? first.cp(m, line) : first.cp(line, m)) = left[um];
            (along_u ? second.cp(m, line) : second.cp(line, m)) = right[um];
        }
    }
    if (along_u) {
        const double middle = patch.domain.u_at(at);
        first.domain.u1 = middle;
        second.domain.u0 = middle;
    } else {
        const double middle = patch.domain.v_at(at);
        first.domain.v1 = middle;
        second.domain.v0 = middle;
    }
    return {std::move(first), std::move(second)};
}

}  // namespace

std::pair<BezierPatch, BezierPatch> split_u(const BezierPatch& patch, double s) {
    return split(patch, s, true);
}

std::pair<BezierPatch, BezierPatch> split_v(const BezierPatch& patch, double t) {
    return split(patch, t, false);
}

}  // namespace lamina
