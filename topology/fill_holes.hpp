// topology/fill_holes.hpp — closes the small holes of an open part surface (a vessel's cut ends) so that plane
// cuts near them close; CGAL stays inside fill_holes.cpp.
#pragma once
#include <optional>
#include <string>

#include "common/diagnostics.hpp"
#include "importer/assembly.hpp"

namespace rf::topology {

/// `mesh` with every hole (boundary cycle) filled by a refined, fair patch (CGAL's
/// triangulate_and_refine_hole), as the skeleton fills them. A hole whose boundary is longer than
/// `max_hole_perimeter` x the bounding-box diagonal is a missing side, not a hole: an error naming `part`
/// (nullopt), as is a hole that cannot be filled.
std::optional<importer::TriMesh> fill_holes(const importer::TriMesh& mesh, double max_hole_perimeter,
                                            DiagnosticSink& sink, const std::string& part);

}  // namespace rf::topology
