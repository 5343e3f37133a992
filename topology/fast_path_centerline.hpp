// topology/fast_path_centerline.hpp — the centerline of a straight or gently curved prismatic part from its
// principal axis and plane cuts, recentred on the section centroids and reaching the part's end faces.
#pragma once
#include <optional>
#include <string>

#include "common/diagnostics.hpp"
#include "importer/assembly.hpp"
#include "topology/centerline.hpp"
#include "topology/slice_section.hpp"

namespace rf::topology {

struct FastPathOptions {
  int n_slices = 24;               // cuts per pass along the part
  int passes = 3;                  // pass 1 cuts normal to the principal axis; later passes normal to the
                                   // centroid line found by the pass before
  double min_slenderness = 3.0;    // length / largest section size below which the part is not a beam
  double max_bend = 0.35;          // largest curvature x section radius for "gently curved"
};

/// The centerline and the figures that decided whether the fast path applies.
struct FastPathCenterline {
  Centerline centerline;           // one branch, from end face to end face, method "fast path"
  double length = 0.0;             // arc length [m]
  double max_section_size = 0.0;   // largest section width (extent along a principal axis)
  double slenderness = 0.0;        // length / max_section_size
  double max_bend = 0.0;           // largest curvature x local section radius
  bool applicable = false;         // slender and gently curved enough, every cut closed
};

/// @param mesh  the part's closed surface in world coordinates (importer::world_mesh(part)).
/// @param part  name used in messages. A part that is not slender enough is an error that suggests a rigid
///              body; one that bends too much for the fast path suggests the skeleton or a user centerline;
///              cuts that miss or do not close name their station. Returns nullopt when no centerline came out.
std::optional<FastPathCenterline> compute_fast_path_centerline(const importer::TriMesh& mesh,
                                                               const MeshSlicer& slicer, const std::string& part,
                                                               const FastPathOptions& options, DiagnosticSink& sink);

/// Where a centerline leaving its last section along unit `dir` meets the part's end: the distance from `from`
/// to the farthest crossing of that ray with the surface at most `reach` ahead, or when there is none (a
/// tube's bore) to the farthest vertex within `radius` of the ray.
double distance_to_end(const importer::TriMesh& mesh, const Vec3& from, const Vec3& dir, double radius,
                       double reach);

}  // namespace rf::topology
