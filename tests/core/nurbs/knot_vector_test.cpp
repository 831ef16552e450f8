// Specification of core/nurbs/knot_vector: what a valid clamped knot vector
// is, how bad ones are reported, span search and multiplicities.
#include "core/nurbs/knot_vector.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.hpp"

namespace lamina {
namespace {

std::string validation_message(const std::vector<double>& knots, int degree, int count) {
    try {
        validate_knot_vector(knots, degree, count, "body 'b' face 2 knots_u");
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

TEST(KnotVector, AcceptsClampedVectorsWithInteriorKnotsUpToTheDegree) {
    EXPECT_NO_THROW(validate_knot_vector({0, 0, 0, 0.25, 0.25, 0.5, 0.5, 1, 1, 1}, 2, 7, "k"));
    EXPECT_NO_THROW(validate_knot_vector({0, 0, 1, 1}, 1, 2, "k"));
    EXPECT_NO_THROW(validate_knot_vector({-2, -2, -2, -2, 3, 3, 3, 3}, 3, 4, "k"));
}

TEST(KnotVector, WrongCountNamesTheFieldAndBothNumbers) {
    const std::string message = validation_message({0, 0, 0, 1, 1, 1}, 2, 4);
    EXPECT_EQ(message.rfind("body 'b' face 2 knots_u: ", 0), 0u) << message;
    EXPECT_NE(message.find("has 6 knots"), std::string::npos) << message;
    EXPECT_NE(message.find("need 7"), std::string::npos) << message;
}

TEST(KnotVector, DecreasingKnotNamesItsIndex) {
    const std::string message = validation_message({0, 0, 0, 0.6, 0.4, 1, 1, 1}, 2, 5);
    EXPECT_EQ(message.rfind("body 'b' face 2 knots_u[4]: ", 0), 0u) << message;
    EXPECT_NE(message.find("must not decrease"), std::string::npos) << message;
}

TEST(KnotVector, UnclampedStartOrEndNamesTheKnot) {
    const std::string start = validation_message({0, 0.1, 0.2, 0.5, 1, 1, 1}, 2, 4);
    EXPECT_EQ(start.rfind("body 'b' face 2 knots_u[1]: ", 0), 0u) << start;
    EXPECT_NE(start.find("clamped"), std::string::npos) << start;
    const std::string end = validation_message({0, 0, 0, 0.5, 0.9, 1, 1}, 2, 4);
    EXPECT_EQ(end.rfind("body 'b' face 2 knots_u[4]: ", 0), 0u) << end;
    EXPECT_NE(end.find("clamped"), std::string::npos) << end;
}

TEST(KnotVector, InteriorKnotAboveTheDegreeIsRefused) {
    const std::string message = validation_message({0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1}, 2, 6);
    EXPECT_EQ(message.rfind("body 'b' face 2 knots_u[5]: ", 0), 0u) << message;
    EXPECT_NE(message.find("repeated more than the degree"), std::string::npos) << message;
}

TEST(KnotVector, EndKnotRepeatedTooOftenIsRefused) {
    const std::string message = validation_message({0, 0, 0, 0, 0.5, 1, 1, 1}, 2, 5);
    EXPECT_EQ(message.rfind("body 'b' face 2 knots_u[3]: ", 0), 0u) << message;
    EXPECT_NE(message.find("first knot"), std::string::npos) << message;
}

TEST(KnotVector, EmptyDomainNonFiniteKnotAndBadDegreeAreRefused) {
    EXPECT_NE(validation_message({1, 1, 1, 1}, 1, 2).find("is empty"), std::string::npos);
    const std::string nan_message =
        validation_message({0, 0, std::numeric_limits<double>::quiet_NaN(), 1, 1}, 1, 3);
    EXPECT_EQ(nan_message.rfind("body 'b' face 2 knots_u[2]: is not a finite", 0), 0u)
        << nan_message;
    EXPECT_NE(validation_message({0, 1}, 0, 1).find("degree 0"), std::string::npos);
    EXPECT_NE(validation_message({0, 0, 0, 1, 1, 1}, 2, 2).find("too few"), std::string::npos);
}

TEST(KnotVector, FindSpanReturnsTheHalfOpenSpanContainingT) {
    // The NURBS Book example 2.3: U = {0,0,0,1,2,3,4,4,5,5,5}, p = 2, 8 control points.
    const std::vector<double> knots{0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5};
    EXPECT_EQ(find_span(knots, 2, 8, 2.5), 4);
    EXPECT_EQ(find_span(knots, 2, 8, 0.0), 2);
    EXPECT_EQ(find_span(knots, 2, 8, 1.0), 3);  // a knot starts the next span
    EXPECT_EQ(find_span(knots, 2, 8, 4.0), 7);  // the double knot: span [4, 5)
    EXPECT_EQ(find_span(knots, 2, 8, 3.999), 5);
}

TEST(KnotVector, FindSpanAtOrBeyondTheEndsClampsToTheDomain) {
    const std::vector<double> knots{0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5};
    EXPECT_EQ(find_span(knots, 2, 8, 5.0), 7);
    EXPECT_EQ(find_span(knots, 2, 8, 7.0), 7);
    EXPECT_EQ(find_span(knots, 2, 8, -1.0), 2);
}

TEST(KnotVector, MultiplicityCountsEqualKnots) {
    const std::vector<double> knots{0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5};
    EXPECT_EQ(knot_multiplicity(knots, 0.0), 3);
    EXPECT_EQ(knot_multiplicity(knots, 4.0), 2);
    EXPECT_EQ(knot_multiplicity(knots, 2.0), 1);
    EXPECT_EQ(knot_multiplicity(knots, 2.5), 0);
}

TEST(KnotVector, DistinctKnotsAreTheBreakpointsOfTheDomain) {
    const std::vector<double> knots{0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5};
    EXPECT_EQ(distinct_knots(knots, 2, 8), (std::vector<double>{0, 1, 2, 3, 4, 5}));
}

}  // namespace
}  // namespace lamina
