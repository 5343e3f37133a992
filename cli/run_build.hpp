// cli/run_build.hpp — the `build` subcommand: a project file, or a mesh file as a project with defaults (each
// soft part a beam, a branched part one beam per branch, welded), resolved into a model file that `rodforge
// solve` runs, with a report folder per beam.
#pragma once
#include <string>
#include <vector>


namespace rf::cli {

struct BuildOptions {
  std::string file;                  // a project file (.yaml, .yml), or any mesh file the importer reads
  std::string out_dir;               // gets model.yaml, choices.txt and parts/<beam>/{stations.csv, outline.svg}
  std::vector<std::string> set;      // project file: NAME=VALUE parameter overrides
  // A mesh file's project:
  std::string part;                  // only this part ("" = every part)
  std::string material = "E=1e6,nu=0.45,rho=1100";  // E [Pa], nu or G [Pa], rho [kg/m^3]
  std::string unit;                  // file unit (m, mm, cm, in or metres per unit); "" = metres
  std::string clamp = "start";       // start | end | none: support at each part's start (a branched part's
                                     // root) or its tips (an unbranched part's end)
  std::string centerline;            // auto | fast | skeleton ("" = auto), or "x,y,z;x,y,z;..." [m, world]: use this
                                     // polyline (needs --part when the file has several parts)
  int stations = 20;
  bool quiet = false;
  bool allow_large = false;  // project file: past the size limits of cli/run_size_check.hpp
};

/// Exit codes as for solve: 0 when every part became a beam; 2 (input error) when a part could not (the
/// others are still written) or nothing could be, or a project file has errors; 3 when outputs cannot be
/// written.
int run_build(const BuildOptions& options);

}  // namespace rf::cli
