// topology/separate_bodies.hpp — a part's mesh split into the bodies it holds: groups of shells that touch.
// A soft part of two bodies cut as one beam would weld them into one section; each body is a beam of its own.
#pragma once
#include <vector>

#include "importer/assembly.hpp"

namespace rf::topology {

/// The bodies of `part`: its shells (connected through shared edges) grouped where they touch. A cavity (a
/// closed shell repair_mesh turned inward) belongs to the smallest closed shell around it. Two bodies are one
/// when an edge of one crosses a shell of the other, or a vertex of one lies in the other's material (inside
/// its outer shell, outside its cavities) or within `touch_relative_tolerance` x the part's bounding-box
/// diagonal of one of its shells (faces in contact, an open shell against a solid). Bodies come largest volume
/// first (surface area for open ones), each a Part of the same pose, scale, source and URDF link holding only
/// its faces, repaired again (importer::repair_mesh) so that its report counts its own shells and holes, and
/// without mass properties.
/// A part of one body is returned as it is, in a list of one; its name is kept. Several bodies are named
/// "<part>/body_<k>", k from 1.
std::vector<importer::Part> separate_bodies(const importer::Part& part, double touch_relative_tolerance = 1e-4);

}  // namespace rf::topology
