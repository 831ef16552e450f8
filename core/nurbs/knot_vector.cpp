// Knot vector validation, span search and multiplicities (The NURBS Book A2.1).
#include "core/nurbs/knot_vector.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace lamina {
namespace {

std::string format_number(double value) {
    std::ostringstream out;
    out.precision(17);
    out << value;
    return out.str();
}

[[noreturn]] void fail(const std::string& what, const std::string& detail) {
    throw InputError(what + ": " + detail);
}

std::string at(const std::string& what, std::size_t index) {
    return what + "[" + std::to_string(index) + "]";
}

}  // namespace

void validate_knot_vector(const std::vector<double>& knots, int degree, int control_point_count,
                          const std::string& what) {
    if (degree < 1 || degree > kMaxDegree) {
        fail(what, "degree " + std::to_string(degree) + " must be between 1 and " +
                       std::to_string(kMaxDegree));
    }
    if (control_point_count < degree + 1) {
        fail(what, std::to_string(control_point_count) + " control points are too few for degree " +
                       std::to_string(degree) + " (need at least " + std::to_string(degree + 1) +
                       ")");
    }
    const std::size_t expected = static_cast<std::size_t>(control_point_count + degree + 1);
    if (knots.size() != expected) {
        fail(what, "has " + std::to_string(knots.size()) + " knots but " +
                       std::to_string(control_point_count) + " control points of degree " +
                       std::to_string(degree) + " need " + std::to_string(expected));
    }
    for (std::size_t i = 0; i < knots.size(); ++i) {
        if (!std::isfinite(knots[i])) fail(at(what, i), "is not a finite number");
        if (i > 0 && knots[i] < knots[i - 1]) {
            fail(at(what, i), format_number(knots[i]) + " is less than " + at(what, i - 1) + " = " +
                                  format_number(knots[i - 1]) + " (knots must not decrease)");
        }
    }
    const auto p = static_cast<std::size_t>(degree);
    for (std::size_t i = 1; i <= p; ++i) {
        if (knots[i] != knots[0]) {
            fail(at(what, i), "is " + format_number(knots[i]) +
                                  " but a clamped knot vector repeats " + "its first knot " +
                                  std::to_string(degree + 1) + " times");
        }
        const std::size_t j = knots.size() - 1 - i;
        if (knots[j] != knots.back()) {
            fail(at(what, j), "is " + format_number(knots[j]) +
                                  " but a clamped knot vector repeats " + "its last knot " +
                                  std::to_string(degree + 1) + " times");
        }
    }
    if (!(knots.back() > knots.front())) {
        fail(what, "the domain [" + format_number(knots.front()) + ", " +
                       format_number(knots.back()) + "] is empty");
    }
    const std::size_t after_start = p + 1;
    const std::size_t before_end = knots.size() - p - 2;
    if (after_start < knots.size() - p - 1 && knots[after_start] == knots.front()) {
        fail(at(what, after_start),
             "repeats the first knot more than " + std::to_string(degree + 1) + " times");
    }
    if (before_end > p && knots[before_end] == knots.back()) {
        fail(at(what, before_end),
             "repeats the last knot more than " + std::to_string(degree + 1) + " times");
    }
    std::size_t run_start = p + 1;
    for (std::size_t i = p + 1; i < knots.size() - p - 1; ++i) {
        if (knots[i] != knots[run_start]) run_start = i;
        if (i - run_start + 1 > p) {
            fail(at(what, i), format_number(knots[i]) + " is repeated more than the degree (" +
                                  std::to_string(degree) + ") times");
        }
    }
}

int find_span(const std::vector<double>& knots, int degree, int control_point_count, double t) {
    const int n = control_point_count - 1;
    const double lo = knots[static_cast<std::size_t>(degree)];
    const double hi = knots[static_cast<std::size_t>(n + 1)];
    if (!(t > lo)) t = lo;  // also maps NaN to the start of the domain
    if (t >= hi) {
        // The last non-empty span: knots[span] < knots[span + 1] == hi.
        int span = n;
        while (span > degree && knots[static_cast<std::size_t>(span)] >= hi) --span;
        return span;
    }
    // Largest span with knots[span] <= t, found by binary search over [degree, n].
    auto first = knots.begin() + degree;
    auto last = knots.begin() + n + 1;
    auto upper = std::upper_bound(first, last, t);
    return static_cast<int>(upper - knots.begin()) - 1;
}

int knot_multiplicity(const std::vector<double>& knots, double t) {
    return static_cast<int>(std::count(knots.begin(), knots.end(), t));
}

std::vector<double> distinct_knots(const std::vector<double>& knots, int degree,
                                   int control_point_count) {
    std::vector<double> result;
    for (std::size_t i = static_cast<std::size_t>(degree);
         i <= static_cast<std::size_t>(control_point_count); ++i) {
        if (result.empty() || knots[i] != result.back()) result.push_back(knots[i]);
    }
    return result;
}

}  // namespace lamina
