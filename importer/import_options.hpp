// importer/import_options.hpp — every user-controllable setting of the importer, with defaults and units.
#pragma once
#include <map>
#include <optional>
#include <string>

#include "common/types.hpp"

namespace rf::importer {

enum class OpenPartFallback {
  None,       // report the open part; no mass properties
  ThinShell,  // treat the surface as a shell of thickness `shell_thickness` (m)
  Given,      // use `given_mass` (kg), the surface centroid, and the thin-shell inertia scaled to that mass
};

enum class UrdfGeometry { Visual, Collision, Both };

struct ImportOptions {
  /// Metres per file unit (1 for metres, 0.001 for millimetres). When unset, files are read as metres and
  /// a warning is given for any part larger than `mm_warning_size` (a hint that the file is in millimetres).
  std::optional<double> unit;
  double mm_warning_size = 3.0;       // m: bounding-box diagonal above which a part looks like millimetres

  /// COLLADA declares an up axis; assimp rotates Z-up files to Y-up by default. Keeping the file's axes is
  /// what URDF (and this project) expects.
  bool keep_file_axes = true;

  /// STEP tessellation: chord deflection, relative to each solid's size when `step_relative_deflection`,
  /// otherwise absolute in file units; angular deflection in rad.
  double step_linear_deflection = 1e-3;
  bool step_relative_deflection = true;
  double step_angular_deflection = 0.5;
  /// Solids of one STEP part that share faces: keep them as separate parts (default) so welding cannot join
  /// them into a non-manifold surface, or fuse them into one solid first (BRepAlgoAPI_Fuse).
  bool step_fuse_solids = false;

  /// URDF: which link geometries become parts; extra `package://` roots (package name -> folder).
  UrdfGeometry urdf_geometry = UrdfGeometry::Both;
  std::map<std::string, std::string> package_dirs;

  /// Repair: weld tolerance relative to the part's bounding-box diagonal.
  bool repair = true;
  double weld_relative_tolerance = 1e-6;

  /// Mass properties.
  bool mass_properties = true;
  double density = 1000.0;            // kg/m^3
  OpenPartFallback open_part = OpenPartFallback::None;
  double shell_thickness = 1e-3;      // m, for OpenPartFallback::ThinShell
  double given_mass = 0.0;            // kg, for OpenPartFallback::Given
  /// What the calling command offers when an open part has no mass properties, for its warning: `inspect`
  /// names its --open-part fallbacks; "" (build, run) when the command has none to offer.
  std::string open_part_advice;
  /// Closed shells that overlap: integrate their union instead of summing their volumes (exact for up to
  /// `union_max_slabs` + 1 slab levels; above, slabs are merged and the result is said to be approximate;
  /// importer/union_mass_properties.cpp). URDF links with an <inertial> use that instead (with a warning).
  int union_max_slabs = 1024;
  bool prefer_urdf_inertials = true;

  /// Mesh and scene files are read by assimp in a child process (importer/read_in_child.hpp), stopped after
  /// `read_time_limit` seconds (<= 0: never), so that a corrupted file that crashes assimp or makes it loop
  /// gives a message instead of ending or hanging the program.
  bool isolate_reader = true;
  double read_time_limit = 120.0;

  /// Largest coordinate magnitude accepted (file units); beyond it a part is rejected as corrupt.
  double max_coordinate = 1e9;
};

}  // namespace rf::importer
