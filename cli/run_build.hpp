// cli/run_build.hpp — the `build` subcommand: a mesh file's soft parts to beams (fast path or skeleton; a branched
// part as one beam per branch, welded), written as a model file that `rodforge solve` runs, with a report folder
// per beam.
#pragma once
#include <string>

#include "topology/extract_beam.hpp"

namespace rf::cli {

struct BuildOptions {
  std::string part_file;             // any mesh file the importer reads
  std::string out_dir;               // gets model.yaml and parts/<beam>/{stations.csv, outline.svg}
  std::string part;                  // only this part ("" = every part)
  std::string material = "E=1e6,nu=0.45,rho=1100";  // E [Pa], nu or G [Pa], rho [kg/m^3]
  std::string unit;                  // file unit (m, mm, cm, in or metres per unit); "" = metres
  std::string clamp = "start";       // start | end | none: support written at that end of each beam
  std::string centerline;            // auto | fast | skeleton ("" = auto), or "x,y,z;x,y,z;..." [m, world]: use this
                                     // polyline (needs --part when the file has several parts)
  int stations = 20;
  bool quiet = false;
};

/// Exit codes as for solve: 0 when every part became a beam; 2 (input error) when a part could not (the
/// others are still written) or nothing could be; 3 when outputs cannot be written.
int run_build(const BuildOptions& options);

}  // namespace rf::cli
