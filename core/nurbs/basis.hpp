// B-spline basis functions and their derivatives at one parameter value
// (The NURBS Book, algorithms A2.2 and A2.3). Pure functions; any thread.
#pragma once

#include <vector>

namespace lamina {

// The degree + 1 non-zero basis functions N[span-degree .. span] at t, where
// span = find_span(...) for t. Result[k] is N_{span-degree+k, degree}(t).
// They are non-negative and sum to 1 inside the domain.
std::vector<double> basis_functions(const std::vector<double>& knots, int degree, int span,
                                    double t);

// Derivatives up to `order` of the non-zero basis functions at t:
// result[d][k] = d-th derivative of N_{span-degree+k, degree} at t, for
// d = 0 .. order (derivatives above the degree are zero).
std::vector<std::vector<double>> basis_derivatives(const std::vector<double>& knots, int degree,
                                                   int span, double t, int order);

// Allocation-free forms for the evaluators: `values` receives degree + 1
// numbers; `derivatives` (if not null) the first derivatives of the same functions.
void basis_functions_into(const std::vector<double>& knots, int degree, int span, double t,
                          double* values);
void basis_with_first_derivatives(const std::vector<double>& knots, int degree, int span, double t,
                                  double* values, double* derivatives);

}  // namespace lamina
