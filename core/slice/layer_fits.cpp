// Coarse fits, the proximity sweep over their rings, and short-span refits.
#include "core/slice/layer_fits.hpp"

#include "core/slice/ring_proximity.hpp"

namespace lamina {

std::vector<FittedContour> fit_layer_contours(const std::vector<Contour>& contours,
                                              const std::vector<const Ring*>& fixed, double tolerance) {
    std::vector<FittedContour> fits;
    fits.reserve(contours.size());
    for (const Contour& contour : contours)
        fits.push_back(fit_contour(contour.points, contour.closed, tolerance,
                                   contour.closed ? SpanLength::by_curvature : SpanLength::short_spans));
    // The closed fits first (the ones checked), then the open ones and the
    // faces' outlines as obstacles.
    std::vector<std::size_t> checked;
    std::vector<ProximityRing> rings;
    for (std::size_t i = 0; i < contours.size(); ++i)
        if (contours[i].closed) {
            checked.push_back(i);
            rings.push_back({&fits[i].polyline, true});
        }
    if (checked.empty()) return fits;
    for (std::size_t i = 0; i < contours.size(); ++i)
        if (!contours[i].closed) rings.push_back({&fits[i].polyline, false});
    for (const Ring* ring : fixed) rings.push_back({ring, true});
    const double near_distance = 1.5 * tolerance;
    const std::vector<bool> near = rings_near_boundaries(rings, checked.size(), near_distance, 3 * near_distance);
    for (std::size_t k = 0; k < checked.size(); ++k) {
        if (!near[k]) continue;
        const Contour& contour = contours[checked[k]];
        fits[checked[k]] = fit_contour(contour.points, true, tolerance, SpanLength::short_spans);
    }
    return fits;
}

}  // namespace lamina
