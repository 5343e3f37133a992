// topology/extract_beam.hpp — a soft part to beams: centerline (fast path, skeleton or given), stations along
// each branch with pose, section shape, section properties and stiffness, and the junctions where branches
// are welded, ready to be written as beams and fixed joints of the model file.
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
#include "topology/skeleton_centerline.hpp"

namespace rf::topology {

/// How the centerline is found. Auto: the fast path when it applies (slender, straight or gently curved,
/// every cut closed); otherwise the skeleton, unless the part is compact: too stocky for the fast path while
/// its centroid line bends no more than fast_path.max_bend (a block, a stocky finger; a curled or branched
/// part's line turns sharply). A given centerline (BeamExtractionOptions::centerline) always wins.
enum class CenterlineMethod { Auto, FastPath, Skeleton };

struct BeamExtractionOptions {
  int n_stations = 20;                      // >= 2 per beam, evenly spaced in arc length, the first and last at the ends
  static constexpr int kMaxStations = 10000;  // each is a slice of the whole mesh: more would take hours
  std::optional<Centerline> centerline;     // user-given (first branch used); overrides `method`
  CenterlineMethod method = CenterlineMethod::Auto;
  FastPathOptions fast_path;
  SkeletonOptions skeleton;
  /// Stations closer to a junction than junction_zone x the widest branch there (median section width) are
  /// cut through the junction's blob of material: they take the section of the branch's nearest station
  /// outside that zone.
  double junction_zone = 1.0;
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
  int section_from = -1;                    // -1: its own cut; else the station whose section it carries (near a
                                            // junction, where a plane cut is ill-defined)
  SE3 X_WS;
  SectionShape shape;
  CrossSectionProperties properties;
  SectionStiffness stiffness;
};

struct ExtractedBeam {
  std::string part;
  Centerline centerline;                    // as used (this beam's branch only; method says how it was found)
  std::vector<BeamStation> stations;
  double length = 0.0;
  double slenderness = 0.0;
  double mesh_volume = 0.0;                 // of the closed surface
  double section_volume = 0.0;              // integral of the section areas along the stations (trapezoid rule)
};

/// One end of a beam of an ExtractedPart.
struct BeamEnd {
  int beam = 0;                             // index in ExtractedPart::beams
  bool at_start = true;                     // its first station (else its last)
};

/// Where branches meet: these beam ends all sit at `position` and are welded (fixed joints) together.
struct BeamJunction {
  Vec3 position = Vec3::Zero();
  std::vector<BeamEnd> ends;
};

/// A part as beams: one for a simple part; one per branch for a branched one, the first starting at a free
/// end of the part (its root, where a clamp goes) and each other starting at the junction it shares with
/// the beams before it.
struct ExtractedPart {
  std::vector<ExtractedBeam> beams;
  std::vector<BeamJunction> junctions;
  std::string method;                       // "fast path", "skeleton" or "user"
};

/// Extracts a part's beams: the centerline by `options` (auto: fast path or skeleton), then stations along
/// each branch. A skeleton's plane cuts keep only the region the centerline passes through (a plane normal
/// to a curved or branched part cuts its other arms too). Problems go to `sink` naming the part and the
/// station, as for extract_beam; a beam that fails fails the part (nullopt).
std::optional<ExtractedPart> extract_part(const importer::Part& part, const BeamExtractionOptions& options,
                                          DiagnosticSink& sink);

/// One beam per part: the first beam of extract_part (a warning says so when the part has more branches).
/// Problems go to `sink` naming the part and the station: an open mesh (unless the skeleton closes it), a
/// part too stocky for a beam (suggesting a rigid body), a cut that misses or does not close. Returns
/// nullopt when no beam came out; the caller goes on with other parts.
std::optional<ExtractedBeam> extract_beam(const importer::Part& part, const BeamExtractionOptions& options,
                                          DiagnosticSink& sink);

}  // namespace rf::topology
