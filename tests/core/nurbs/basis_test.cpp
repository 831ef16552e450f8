// Specification of core/nurbs/basis: B-spline basis functions and their
// derivatives (hand-computed values, partition of unity, finite differences).
#include "core/nurbs/basis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "core/nurbs/knot_vector.hpp"
#include "tests/core/nurbs/support/random.hpp"

namespace lamina {
namespace {

// The NURBS Book, example 2.3/2.4: U = {0,0,0,1,2,3,4,4,5,5,5}, p = 2.
const std::vector<double> kBookKnots{0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5};

TEST(Basis, BookExampleValuesAtFiveHalves) {
    const int span = find_span(kBookKnots, 2, 8, 2.5);
    ASSERT_EQ(span, 4);
    const std::vector<double> n = basis_functions(kBookKnots, 2, span, 2.5);
    ASSERT_EQ(n.size(), 3u);
    EXPECT_DOUBLE_EQ(n[0], 1.0 / 8);  // N_{2,2}
    EXPECT_DOUBLE_EQ(n[1], 6.0 / 8);  // N_{3,2}
    EXPECT_DOUBLE_EQ(n[2], 1.0 / 8);  // N_{4,2}
}

TEST(Basis, BookExampleDerivativesAtFiveHalves) {
    const auto d = basis_derivatives(kBookKnots, 2, 4, 2.5, 2);
    ASSERT_EQ(d.size(), 3u);
    EXPECT_DOUBLE_EQ(d[0][0], 1.0 / 8);
    EXPECT_DOUBLE_EQ(d[1][0], -0.5);
    EXPECT_DOUBLE_EQ(d[1][1], 0.0);
    EXPECT_DOUBLE_EQ(d[1][2], 0.5);
    EXPECT_DOUBLE_EQ(d[2][0], 1.0);
    EXPECT_DOUBLE_EQ(d[2][1], -2.0);
    EXPECT_DOUBLE_EQ(d[2][2], 1.0);
}

TEST(Basis, ClampedSingleSpanBasisIsBernstein) {
    // On {0,0,0,0,1,1,1,1} the cubic basis is (1-t)^3, 3t(1-t)^2, 3t^2(1-t), t^3.
    const std::vector<double> knots{0, 0, 0, 0, 1, 1, 1, 1};
    const double t = 0.3;
    const auto n = basis_functions(knots, 3, find_span(knots, 3, 4, t), t);
    EXPECT_NEAR(n[0], 0.343, 1e-15);
    EXPECT_NEAR(n[1], 0.441, 1e-15);
    EXPECT_NEAR(n[2], 0.189, 1e-15);
    EXPECT_NEAR(n[3], 0.027, 1e-15);
}

TEST(Basis, DerivativesAboveTheDegreeAreZero) {
    const auto d = basis_derivatives(kBookKnots, 2, 4, 2.5, 4);
    ASSERT_EQ(d.size(), 5u);
    for (int k = 3; k <= 4; ++k) {
        for (double value : d[static_cast<std::size_t>(k)]) EXPECT_EQ(value, 0.0);
    }
}

TEST(Basis, PartitionOfUnityAndNonNegativityAtRandomParameters) {
    test::SeededRandom random(11);
    const std::vector<double> knots{0, 0, 0, 0, 0.1, 0.35, 0.35, 0.6, 0.61, 0.9, 1, 1, 1, 1};
    const int count = static_cast<int>(knots.size()) - 4;
    for (int k = 0; k < 2000; ++k) {
        const double t = k == 0 ? 0.0 : (k == 1 ? 1.0 : random.unit());
        const int span = find_span(knots, 3, count, t);
        const auto n = basis_functions(knots, 3, span, t);
        EXPECT_NEAR(std::accumulate(n.begin(), n.end(), 0.0), 1.0, 1e-14) << t;
        for (double value : n) EXPECT_GE(value, 0.0);
        // The derivatives of a partition of unity sum to zero.
        const auto d = basis_derivatives(knots, 3, span, t, 2);
        EXPECT_NEAR(std::accumulate(d[1].begin(), d[1].end(), 0.0), 0.0, 1e-9) << t;
        EXPECT_NEAR(std::accumulate(d[2].begin(), d[2].end(), 0.0), 0.0, 1e-7) << t;
    }
}

TEST(Basis, DerivativesMatchCentralFiniteDifferences) {
    test::SeededRandom random(12);
    const std::vector<double> knots{0, 0, 0, 0, 0.2, 0.45, 0.7, 1, 1, 1, 1};
    const int count = 7;
    const double h = 1e-6;
    for (int k = 0; k < 1000; ++k) {
        const double t = random.uniform(0.001, 0.999);
        const int span = find_span(knots, 3, count, t);
        // Stay inside one span so the finite difference sees one polynomial.
        if (t - h < knots[static_cast<std::size_t>(span)] ||
            t + h >= knots[static_cast<std::size_t>(span + 1)]) {
            continue;
        }
        const auto d = basis_derivatives(knots, 3, span, t, 2);
        const auto plus = basis_derivatives(knots, 3, span, t + h, 1);
        const auto minus = basis_derivatives(knots, 3, span, t - h, 1);
        for (std::size_t j = 0; j < 4; ++j) {
            EXPECT_NEAR(d[1][j], (plus[0][j] - minus[0][j]) / (2 * h), 1e-7);
            EXPECT_NEAR(d[2][j], (plus[1][j] - minus[1][j]) / (2 * h), 1e-5);
        }
    }
}

TEST(Basis, AllocationFreeFormsAgreeWithTheGeneralAlgorithm) {
    const double t = 3.7;
    const int span = find_span(kBookKnots, 2, 8, t);
    const auto d = basis_derivatives(kBookKnots, 2, span, t, 1);
    double values[3];
    double derivatives[3];
    basis_with_first_derivatives(kBookKnots, 2, span, t, values, derivatives);
    for (std::size_t j = 0; j < 3; ++j) {
        EXPECT_NEAR(values[j], d[0][j], 1e-15);
        EXPECT_NEAR(derivatives[j], d[1][j], 1e-14);
    }
}

}  // namespace
}  // namespace lamina
