// topology/skeleton_graph.hpp — a curve skeleton as a plain graph, and its reduction to the branches of a
// centerline: split at junctions, side branches pruned, loops broken, ordered. Free of CGAL, so it is
// tested on hand-made graphs.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "common/diagnostics.hpp"
#include "common/types.hpp"

namespace rf::topology {

/// Vertices with the local section size (twice the largest distance from the vertex to the surface points
/// that collapsed into it: a diameter) and undirected edges.
/// Optionally, per vertex, the centroid of the surface points that collapsed into it: at a free end it lies
/// towards the tip, which tells where to extend the centerline.
struct SkeletonGraph {
  std::vector<Vec3> points;
  std::vector<double> section_size;
  std::vector<Vec3> surface_centroid;  // empty, or one per vertex
  std::vector<std::array<int, 2>> edges;
};

/// One branch: skeleton vertices from a junction or free end to the next.
struct SkeletonBranch {
  std::vector<Vec3> points;
  std::vector<double> section_size;  // per point
  std::vector<Vec3> surface_centroid;  // per point when the graph has them
  int start_junction = -1;           // index in SkeletonBranches::junctions, -1 at a free end
  int end_junction = -1;
};

struct SkeletonBranches {
  std::vector<SkeletonBranch> branches;
  std::vector<Vec3> junctions;
  int n_pruned = 0;        // side branches removed as shorter than prune_factor x section size
  int n_loops_broken = 0;  // branches dropped (or a closed curve cut open) to make the graph a tree
};

/// Splits `graph` into branches at vertices of degree != 2, prunes side branches (one end free, the other
/// at a junction of degree >= 3) shorter than prune_factor x the section size at their junction, shortest
/// first and never the last one at a junction, and merges branches that meet at a vertex left with degree 2.
/// Loops (a part with through holes) are broken, with a warning naming `part_name`: the shortest route between
/// the two free ends farthest apart is kept whole (the straighter side of each hole, no doubling back), the
/// other branches are added longest first as a spanning tree and those closing a loop dropped; a closed curve
/// without junctions is cut open.
/// Only the largest connected component is kept (a warning says so when there are others).
/// Branches are ordered from the longest one, oriented from its thicker end, then breadth first, each
/// starting at the junction it shares with the branches before it. No branch (no edge) gives an empty result.
SkeletonBranches skeleton_branches(const SkeletonGraph& graph, double prune_factor, DiagnosticSink& sink,
                                   const std::string& part_name);

}  // namespace rf::topology
