// Random clamped NURBS surfaces for property tests (see sample_surfaces.hpp).
#include "tests/core/nurbs/support/sample_surfaces.hpp"

#include <algorithm>
#include <vector>

namespace lamina::test {
namespace {

std::vector<double> random_knots(SeededRandom& random, int degree, int count) {
    const int interior = count - degree - 1;
    std::vector<double> inner;
    for (int k = 0; k < interior; ++k) inner.push_back(random.uniform(0.05, 0.95));
    std::sort(inner.begin(), inner.end());
    if (interior >= 2 && degree >= 2) inner[1] = inner[0];  // a double knot
    std::vector<double> knots(static_cast<std::size_t>(degree + 1), 0.0);
    knots.insert(knots.end(), inner.begin(), inner.end());
    knots.insert(knots.end(), static_cast<std::size_t>(degree + 1), 1.0);
    return knots;
}

}  // namespace

NurbsSurface random_surface(SeededRandom& random, int degree_u, int degree_v, int rows, int cols) {
    NurbsSurface surface;
    surface.degree_u = degree_u;
    surface.degree_v = degree_v;
    surface.rows = rows;
    surface.cols = cols;
    surface.knots_u = random_knots(random, degree_u, rows);
    surface.knots_v = random_knots(random, degree_v, cols);
    for (int k = 0; k < rows * cols; ++k) {
        WeightedPoint cp;
        cp.point = {random.unit(), random.unit(), random.unit()};
        cp.weight = random.uniform(0.3, 3.0);
        surface.control_points.push_back(cp);
    }
    return surface;
}

}  // namespace lamina::test
