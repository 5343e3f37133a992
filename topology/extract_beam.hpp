// topology/extract_beam.hpp — a soft part to a beam: centerline (fast path or given), stations along it with
// pose, section shape, section properties and stiffness, ready to be written as a beam of the model file.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostics.hpp"
#include "importer/assembly.hpp"
#include "topology/centerline.hpp"
#include "topology/fast_path_centerline.hpp"
#include "topology/section_properties.hpp"
#include "topology/section_stiffness.hpp"

namespace rf::topology {

struct BeamExtractionOptions {
  int n_stations = 20;                      // >= 2, evenly spaced in arc length, the first and last at the ends
  std::optional<Centerline> centerline;     // user-given (first branch used); fast path when empty
  FastPathOptions fast_path;
  TorsionOptions torsion;
  BeamMaterial material;
  double round_tolerance = 0.1;             // |I_1 - I_2| / I_max below which principal axes are too ill-defined
                                            // to follow, and frames are rotation-minimising
  double end_inset = 0.01;                  // end stations are cut this fraction of the length inside the part
                                            // (their tangent comes from a one-sided fit: a cut right at the end
                                            // face could catch the face)
};

/// One station: X_WS sits on the centerline with x along it and y, z on the section's principal axes (for
/// nearly round sections carried along without twist); `shape` and `properties` are in that frame. The
/// fast-path centerline is a smooth fit through the section centroids, so properties.centroid is the (small)
/// offset of this section's centroid from it, e.g. at a notch; the stiffness accounts for it.
struct BeamStation {
  double s = 0.0;                           // arc length from the start [m]
  SE3 X_WS;
  SectionShape shape;
  CrossSectionProperties properties;
  SectionStiffness stiffness;
};

struct ExtractedBeam {
  std::string part;
  Centerline centerline;                    // as used (one branch)
  std::vector<BeamStation> stations;
  double length = 0.0;
  double slenderness = 0.0;
  double mesh_volume = 0.0;                 // of the closed surface
  double section_volume = 0.0;              // integral of the section areas along the stations (trapezoid rule)
};

/// Extracts a beam from a closed part. Problems go to `sink` naming the part and the station: an open mesh,
/// a part too stocky for a beam (suggesting a rigid body), a cut that misses or does not close. Returns
/// nullopt when no beam came out; the caller goes on with other parts.
std::optional<ExtractedBeam> extract_beam(const importer::Part& part, const BeamExtractionOptions& options,
                                          DiagnosticSink& sink);

}  // namespace rf::topology
