// B-spline basis functions (The NURBS Book A2.2) and their derivatives (A2.3).
#include "core/nurbs/basis.hpp"

#include <array>
#include <cstddef>

#include "core/nurbs/knot_vector.hpp"

namespace lamina {
namespace {

double knot(const std::vector<double>& knots, int index) {
    return knots[static_cast<std::size_t>(index)];
}

}  // namespace

void basis_functions_into(const std::vector<double>& knots, int degree, int span, double t,
                          double* values) {
    std::array<double, kMaxDegree + 1> left{};
    std::array<double, kMaxDegree + 1> right{};
    values[0] = 1.0;
    for (int j = 1; j <= degree; ++j) {
        const auto uj = static_cast<std::size_t>(j);
        left[uj] = t - knot(knots, span + 1 - j);
        right[uj] = knot(knots, span + j) - t;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            const auto ur = static_cast<std::size_t>(r);
            const double denominator = right[ur + 1] + left[uj - ur];
            const double temp = denominator == 0.0 ? 0.0 : values[r] / denominator;
            values[r] = saved + right[ur + 1] * temp;
            saved = left[uj - ur] * temp;
        }
        values[j] = saved;
    }
}

void basis_with_first_derivatives(const std::vector<double>& knots, int degree, int span, double t,
                                  double* values, double* derivatives) {
    basis_functions_into(knots, degree, span, t, values);
    if (derivatives == nullptr) return;
    // N'_{i,p} = p/(u_{i+p} - u_i) N_{i,p-1} - p/(u_{i+p+1} - u_{i+1}) N_{i+1,p-1};
    // the non-zero N_{., p-1} at this span are N_{span-p+1 .. span, p-1}.
    std::array<double, kMaxDegree + 1> lower{};
    basis_functions_into(knots, degree - 1, span, t, lower.data());
    for (int k = 0; k <= degree; ++k) {
        const int i = span - degree + k;
        double d = 0.0;
        if (k >= 1) {
            const double width = knot(knots, i + degree) - knot(knots, i);
            if (width > 0.0) d += degree * lower[static_cast<std::size_t>(k - 1)] / width;
        }
        if (k <= degree - 1) {
            const double width = knot(knots, i + degree + 1) - knot(knots, i + 1);
            if (width > 0.0) d -= degree * lower[static_cast<std::size_t>(k)] / width;
        }
        derivatives[k] = d;
    }
}

std::vector<double> basis_functions(const std::vector<double>& knots, int degree, int span,
                                    double t) {
    std::vector<double> values(static_cast<std::size_t>(degree + 1));
    basis_functions_into(knots, degree, span, t, values.data());
    return values;
}

std::vector<std::vector<double>> basis_derivatives(const std::vector<double>& knots, int degree,
                                                   int span, double t, int order) {
    const auto p = static_cast<std::size_t>(degree);
    const auto n = static_cast<std::size_t>(order < 0 ? 0 : order);
    // ndu: basis functions (upper triangle with the diagonal) and knot differences (lower).
    std::vector<std::vector<double>> ndu(p + 1, std::vector<double>(p + 1, 0.0));
    std::vector<double> left(p + 1, 0.0);
    std::vector<double> right(p + 1, 0.0);
    ndu[0][0] = 1.0;
    for (std::size_t j = 1; j <= p; ++j) {
        left[j] = t - knot(knots, span + 1 - static_cast<int>(j));
        right[j] = knot(knots, span + static_cast<int>(j)) - t;
        double saved = 0.0;
        for (std::size_t r = 0; r < j; ++r) {
            ndu[j][r] = right[r + 1] + left[j - r];
            const double temp = ndu[j][r] == 0.0 ? 0.0 : ndu[r][j - 1] / ndu[j][r];
            ndu[r][j] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        ndu[j][j] = saved;
    }
    std::vector<std::vector<double>> ders(n + 1, std::vector<double>(p + 1, 0.0));
    for (std::size_t j = 0; j <= p; ++j) ders[0][j] = ndu[j][p];
    std::vector<std::vector<double>> a(2, std::vector<double>(p + 1, 0.0));
    for (int r = 0; r <= degree; ++r) {
        std::size_t s1 = 0;
        std::size_t s2 = 1;
        a[0][0] = 1.0;
        for (int k = 1; k <= order && k <= degree; ++k) {
            double d = 0.0;
            const int rk = r - k;
            const int pk = degree - k;
            const auto upk = static_cast<std::size_t>(pk);
            if (r >= k) {
                const auto urk = static_cast<std::size_t>(rk);
                const double denominator = ndu[upk + 1][urk];
                a[s2][0] = denominator == 0.0 ? 0.0 : a[s1][0] / denominator;
                d = a[s2][0] * ndu[urk][upk];
            }
            const int j1 = rk >= -1 ? 1 : -rk;
            const int j2 = (r - 1 <= pk) ? k - 1 : degree - r;
            for (int j = j1; j <= j2; ++j) {
                const auto uj = static_cast<std::size_t>(j);
                const auto index = static_cast<std::size_t>(rk + j);
                const double denominator = ndu[upk + 1][index];
                a[s2][uj] = denominator == 0.0 ? 0.0 : (a[s1][uj] - a[s1][uj - 1]) / denominator;
                d += a[s2][uj] * ndu[index][upk];
            }
            if (r <= pk) {
                const auto ur = static_cast<std::size_t>(r);
                const double denominator = ndu[upk + 1][ur];
                a[s2][static_cast<std::size_t>(k)] =
                    denominator == 0.0 ? 0.0
                                       : -a[s1][static_cast<std::size_t>(k - 1)] / denominator;
                d += a[s2][static_cast<std::size_t>(k)] * ndu[ur][upk];
            }
            ders[static_cast<std::size_t>(k)][static_cast<std::size_t>(r)] = d;
            std::swap(s1, s2);
        }
    }
    double factor = degree;
    for (int k = 1; k <= order && k <= degree; ++k) {
        for (std::size_t j = 0; j <= p; ++j) ders[static_cast<std::size_t>(k)][j] *= factor;
        factor *= degree - k;
    }
    return ders;
}

}  // namespace lamina
