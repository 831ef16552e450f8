// The B-spline of a contour (ALGORITHM.md step 12): a uniform cubic
// B-spline (periodic when closed) interpolating a subset of the contour's
// exact points, chosen so that every point lies within τ/2 of the curve,
// and its discretisation into a ring or polyline at chord error ≤ τ/4.
// Where the section has a sharp corner (contour_corners.hpp: two faces
// meeting, as a box's walls) the corner point is an exact C0 vertex of the
// curve and of its ring, and the pieces between corners are fitted on their
// own (a straight side between two corners is its chord): no rounding and no
// overshoot there.
//
// Representation in ContourCurve (contour_spline.hpp): degree 3, uniform
// knots k_j = j − 3; closed: control points c_0 … c_{N+2} with the first
// three repeated at the end; open: N + 3 control points (N segments). The
// curve passes through the chosen points at integer parameters (without
// corners at 0, 1, …; a corner is a triple control point, and a span next to
// it two segments long).
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/slice/layer.hpp"

namespace lamina {

struct FittedContour {
    ContourCurve curve;
    std::vector<Vec2> polyline;  // the discretisation (a ring when closed)
    double max_deviation = 0;    // largest distance of an input point to the curve
};

// How far apart the interpolated points may lie. by_curvature: as far as
// the skipped points stay within τ/8 of the chord (on a circle of radius R,
// spans of about √(Rτ): a few hundred points for a ring of a 40 mm sphere at
// τ = 0.02), graded near corners; the curve is then within τ/2 of every
// point but between the chosen points may differ from the true section by a
// few hundredths of τ. short_spans: at most 2τ apart, the curve and its
// discretisation within a small fraction of that: for contours near another
// boundary, where the union's answer can hang on a thousandth of τ (two
// bodies overlapping by 1e-3 mm).
enum class SpanLength { by_curvature, short_spans };

// points: ordered, at least 2 (3 when closed). tolerance: τ.
FittedContour fit_contour(const std::vector<Vec2>& points, bool closed, double tolerance,
                          SpanLength spans_by = SpanLength::by_curvature);

// fit_contour by curvature, from chord_subset(points, closed, τ / 8, 0)
// already at hand.
FittedContour fit_contour_from_subset(const std::vector<Vec2>& points, bool closed, double tolerance,
                                      std::vector<std::size_t> chord_subset_of_points);

// A closed contour's fit that interpolates every point where it comes near
// another boundary: in span k of `chord_subset_of_points` (chord_subset(
// points, true, τ / 8, 0), from its k-th point to the next) when
// near_spans[k] or a neighbouring span's flag is set. There the ring runs
// through the exact points, as another contour along the same curve does, so
// the union leaves no notch between them (points within τ/4 of a corner
// count as the corner); the other spans follow the curvature, graded
// towards the short ones.
FittedContour fit_contour_exact_where(const std::vector<Vec2>& points, double tolerance,
                                      const std::vector<std::size_t>& chord_subset_of_points,
                                      const std::vector<bool>& near_spans);

// The curve at parameter u in [0, segments] (segments = number of spans).
Vec2 evaluate_curve(const ContourCurve& curve, double u);
int curve_segments(const ContourCurve& curve);

}  // namespace lamina
