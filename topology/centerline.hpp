// topology/centerline.hpp — the centerline of a soft part, as every extraction method hands it on:
// the fast path (principal axis and slicing), CGAL skeletonization, or a user-given polyline.
// Section properties and the beam built from it come later in the topology stage.
#pragma once
#include <string>
#include <vector>

#include "common/types.hpp"

namespace rf::topology {

/// One unbranched piece of a centerline: ordered points in world coordinates (metres), from one end
/// (or junction) to the other.
struct CenterlineBranch {
  std::vector<Vec3> points;
  int start_junction = -1;  // index in Centerline::junctions, -1 at a free end of the part
  int end_junction = -1;
};

/// A part's centerline: one branch for a simple part, several joined at junctions for a branched one.
struct Centerline {
  std::vector<CenterlineBranch> branches;
  std::vector<Vec3> junctions;
  std::string method;  // "fast path", "skeleton", "user"
};

}  // namespace rf::topology
