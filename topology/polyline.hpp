// topology/polyline.hpp — arc length and sampling of a centerline polyline (shared by the fast path and the
// station placement).
#pragma once
#include <vector>

#include "common/types.hpp"

namespace rf::topology {

/// Cumulative arc length at each point (first 0, last the length).
std::vector<double> cumulative_length(const std::vector<Vec3>& P);

/// Position `p` and unit tangent `t` at arc length s (clamped to the polyline). The tangent blends the
/// directions of neighbouring segments across each vertex, so it turns continuously; at the ends it is the
/// tangent of the circle through the three end points (exact for points on a circle, however spaced).
void sample_polyline(const std::vector<Vec3>& P, const std::vector<double>& cum, double s, Vec3& p, Vec3& t);

}  // namespace rf::topology
