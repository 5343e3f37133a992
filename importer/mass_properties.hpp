// importer/mass_properties.hpp — volume, centre of gravity and inertia of triangulated parts.
#pragma once
#include <vector>

#include "common/diagnostics.hpp"
#include "importer/assembly.hpp"
#include "importer/import_options.hpp"

namespace rf::importer {

/// Exact mass properties of the polyhedron bounded by the oriented closed surface (V, F), by the divergence
/// theorem (Eberly, "Polyhedral Mass Properties (Revisited)", 2002). Inner shells oriented inward subtract.
/// Coordinates are shifted to the box centre first so that far-from-origin parts keep their precision.
/// @param density kg/m^3.  The result is in the frame of V (world when V is world_mesh(part)).
MassProperties compute_polyhedron_mass_properties(const TriMesh& mesh, double density);

/// Mass properties of the surface as a thin shell of `thickness` (m): mass = density x thickness x area,
/// inertia from the exact second moments of each triangle (membrane approximation).
MassProperties compute_thin_shell_mass_properties(const TriMesh& mesh, double thickness, double density);

/// Mass properties of the union of closed shells that may overlap: the sum of the groups of nested shells
/// (a shell with its voids; polyhedron formula) minus what they count twice, which is integrated over slabs
/// between the y levels of the vertices and of the points where two groups' surfaces cross (Gauss-Legendre in
/// y and x, exact integrals in z): exact for polyhedra (importer/union_mass_properties.cpp says why), except
/// where faces of three groups meet inside a slab (third order in the slab width), and when there are more
/// than `max_slabs` + 1 levels (then slabs are merged, the error is second order, and `*exact` is false).
/// @param shell_of_face  shell index of each face (#F); @param group_of_shell  top-level shell of each shell.
MassProperties compute_union_mass_properties(const TriMesh& mesh, const std::vector<int>& shell_of_face,
                                             const std::vector<int>& group_of_shell, double density,
                                             int max_slabs = 1024, bool* exact = nullptr);

/// The part's mesh in world coordinates: p_W = X_WP (scale .* p_P); faces reversed for a mirroring scale.
TriMesh world_mesh(const Part& part);

/// Mass properties of a repaired part, choosing the method its repair report calls for:
/// closed -> polyhedron; closed shells overlapping -> the URDF inertial of its link when given (and
/// options.prefer_urdf_inertials), else the union integral; open -> options.open_part fallback or none.
/// Every choice that is not the exact polyhedron is reported as a warning naming the file and part.
std::optional<MassProperties> compute_part_mass_properties(const Part& part, const ImportOptions& options,
                                                           const LinkInertial* link_inertial,
                                                           DiagnosticSink& sink);

}  // namespace rf::importer
