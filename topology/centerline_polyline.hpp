// topology/centerline_polyline.hpp — length, resampling and smoothing of the open polylines a centerline is
// made of (small, dependency-free helpers for the skeleton and any other extraction method).
#pragma once
#include <vector>

#include "common/types.hpp"

namespace rf::topology {

/// Sum of the segment lengths.
double polyline_length(const std::vector<Vec3>& points);

/// `n` >= 2 points equally spaced along the arc length of `points` (same ends). A polyline with fewer than
/// two points, or of zero length, is returned as n copies of its first point (or empty when it is empty).
std::vector<Vec3> resample_polyline(const std::vector<Vec3>& points, int n);

/// Taubin lambda/mu smoothing (Taubin 1995, "A signal processing approach to fair surface design"):
/// alternating shrinking (lambda = 0.5) and inflating (mu = -0.53) umbrella steps, so that noise is removed
/// without the curve shrinking as plain Laplacian smoothing does. The two end points stay fixed.
void taubin_smooth(std::vector<Vec3>& points, int passes);

/// Unit tangent at the end of `points` (towards the end), averaged over the last `window` of arc length
/// so that skeleton noise does not tilt it; zero when the polyline has no length.
Vec3 end_tangent(const std::vector<Vec3>& points, double window);

}  // namespace rf::topology
