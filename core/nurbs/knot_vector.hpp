// Knot vectors of clamped B-splines: validation with a message that names the
// offending field, the knot span containing a parameter, and multiplicities.
// Pure functions; any thread may call them.
#pragma once

#include <string>
#include <vector>

namespace lamina {

// The highest degree the kernel accepts (as OpenCASCADE's B-spline surfaces);
// evaluation keeps per-degree scratch arrays on the stack up to this size.
inline constexpr int kMaxDegree = 25;

// Checks that `knots` is a valid clamped knot vector for `control_point_count`
// control points of the given degree: 1 <= degree <= kMaxDegree, at least degree + 1 control
// points, size == control_point_count + degree + 1, every knot finite,
// non-decreasing, the first and last knots repeated degree + 1 times (clamped),
// no interior knot repeated more than degree times, and a non-empty domain.
// Throws InputError whose message starts with `what` and names the index of
// the bad knot, e.g. "body 'b' face 2 knots_u[3]: 0.25 is less than knots_u[2] = 0.5".
// `what` names the vector itself ("body 'b' face 2 knots_u"); indices are appended.
void validate_knot_vector(const std::vector<double>& knots, int degree, int control_point_count,
                          const std::string& what);

// The index i of the knot span [knots[i], knots[i+1]) that contains t, with
// degree <= i <= control_point_count - 1 (NURBS Book A2.1). t is clamped to the
// domain [knots[degree], knots[control_point_count]]; t at the end of the
// domain belongs to the last non-empty span.
int find_span(const std::vector<double>& knots, int degree, int control_point_count, double t);

// How many knots equal t exactly (0 if t is not a knot).
int knot_multiplicity(const std::vector<double>& knots, double t);

// The distinct knot values of the domain [knots[degree], knots[control_point_count]],
// in increasing order (the breakpoints between Bezier segments).
std::vector<double> distinct_knots(const std::vector<double>& knots, int degree,
                                   int control_point_count);

}  // namespace lamina
