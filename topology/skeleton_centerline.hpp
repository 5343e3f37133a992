// topology/skeleton_centerline.hpp — the centerline of a general (curved, branched) soft part from CGAL's
// mean curvature flow skeleton. CGAL stays inside skeleton_centerline.cpp; this header does not include it.
#pragma once
#include <string>

#include "common/diagnostics.hpp"
#include "importer/assembly.hpp"
#include "topology/centerline.hpp"

namespace rf::topology {

struct SkeletonOptions {
  /// Largest shell only: an open surface's holes (a vessel's ends) are closed first when true; a hole whose
  /// boundary is longer than max_hole_perimeter x the bounding-box diagonal is a missing side, not a hole.
  bool fill_holes = true;
  double max_hole_perimeter = 1.0;
  /// Isotropic remeshing to this edge length x the bounding-box diagonal before the flow (sliver triangles
  /// collapse the skeleton, CAD tessellations are far from isotropic); <= 0 skips it.
  double remesh_relative_edge = 0.01;
  int remesh_iterations = 3;
  /// A side branch (free at one end) shorter than prune_factor x the local section size at its junction
  /// (twice the largest distance from it to the surface points that collapsed into it) is a ridge or a
  /// corner, not an arm (the PneuNet's chambers give such branches).
  double prune_factor = 1.0;
  /// The part is a beam only if its centerline (all branches) is at least min_slenderness x the median
  /// section size of its longest branch; otherwise it is reported as not slender (model it as rigid).
  double min_slenderness = 3.0;
  /// Taubin smoothing passes on the finely resampled skeleton (fixed ends and junctions).
  int smoothing_passes = 10;
  /// Extend free ends along their end tangent to the part surface (skeletons stop about a radius short).
  bool extend_ends = true;
  /// Resampling of each branch: points_per_branch points when >= 2, else points `spacing` apart (metres,
  /// or mesh units) when > 0, else points 1 % of the bounding-box diagonal apart.
  int points_per_branch = 0;
  double spacing = 0.0;
};

/// Extracts the centerline of `mesh` (in its own coordinates: pass a world-placed mesh for world points).
/// Steps: largest shell, hole filling, isotropic remeshing, CGAL::Mean_curvature_flow_skeletonization,
/// branches split at junctions (degree != 2), side branches pruned, loops broken (warning), branches
/// ordered from the longest (oriented from its thicker end), smoothed, pulled inside where they cut across
/// a notch (warning), ends extended to the surface (AABB ray cast) and resampled. Problems go to `sink` naming `part_name`; on an error the returned
/// centerline is empty, and nothing throws.
Centerline skeleton_centerline(const importer::TriMesh& mesh, const SkeletonOptions& options, DiagnosticSink& sink,
                               const std::string& part_name);

}  // namespace rf::topology
