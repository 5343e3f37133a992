// cli/run_inspect.hpp — the `inspect` subcommand: import a CAD/mesh/URDF file and print its parts, frames,
// joints, repair reports and mass properties (text or --json); exit 2 when the file has errors.
#pragma once
#include <map>
#include <string>

namespace rf::cli {

struct InspectOptions {
  std::string path;
  bool json = false;
  std::string unit;               // "" (metres, with a millimetre warning), "m", "mm", "cm", "in", or a number
  double density = 1000.0;        // kg/m^3
  std::string open_part = "none"; // none | thin-shell | given
  double thickness = 1e-3;        // m, for thin-shell
  double mass = 0.0;              // kg, for given
  double deflection = 1e-3;       // STEP chord deflection, relative to each solid's size
  bool fuse_solids = false;
  std::string urdf_geometry = "both";  // visual | collision | both
  std::map<std::string, std::string> packages;  // package name -> folder
  bool no_repair = false;
  int union_slabs = 1024;         // overlapping shells: slab levels integrated exactly (ImportOptions)
};

int run_inspect(const InspectOptions& options);

}  // namespace rf::cli
