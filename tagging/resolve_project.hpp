// tagging/resolve_project.hpp — the tagging stage: a project file (a model file that may also import CAD,
// select parts and give them roles, and place joints, supports and loads on parts) resolved into an explicit
// model: every beam, body, joint, support and load written out as the solver's model file has them.
//
// The work happens on the YAML tree: parameters are substituted, geometry imported, parts turned into beams
// (topology::extract_beam) and rigid bodies (importer mass properties or URDF inertials), and every item that
// names a part is rewritten into the model form (points, positions, axes). What the user wrote keeps its
// YAML marks, so model::read_spec_from_node then reports any remaining problem at the project file's line
// and column.
#pragma once
#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostics.hpp"
#include "importer/assembly.hpp"
#include "topology/extract_beam.hpp"
#include "model/spec.hpp"

namespace rf::tagging {

/// A surface carried into the model: a part's mesh in world coordinates at the reference state, with the
/// beam or body it moves with.
struct ProjectSurface {
  std::string name;     // the part's name in the CAD file
  std::string item;     // beam or body name, or "ground" (a static part)
  bool on_beam = false;
  importer::TriMesh mesh_W;
  std::vector<std::string> branches;  // a branched soft part: all its beams (item is the first), else empty
};

struct ResolvedProject {
  std::string file;                                        // the project file
  YAML::Node model;                                        // the explicit model tree
  model::Spec spec;                                     // the same, read (with the project's marks)
  std::map<std::string, double> parameters;                // final values
  std::vector<std::pair<std::string, topology::ExtractedBeam>> beams;  // beam name, extraction (reports)
  std::vector<ProjectSurface> surfaces;
  std::vector<std::string> choices;                        // what was decided, one line each (joint frames,
                                                           // mass sources, supports found in regions)
  std::vector<std::string> left_out_parts;                 // ResolveOptions::leave_out_failed_parts: soft parts
  std::vector<Diagnostic> left_out_problems;               // that became no beam, and their errors
};

struct ResolveOptions {
  std::map<std::string, double> parameter_overrides;       // name -> value (`--set`)
  /// A soft part that cannot become a beam is left out (its errors go to ResolvedProject::left_out_problems,
  /// not the sink), and so are the supports and loads that name it; the other parts still make the model.
  bool leave_out_failed_parts = false;
};

/// Resolves a project file. Problems go to `sink` with the project file's line and column (or the part's name);
/// the result is complete only when the sink has no errors.
ResolvedProject resolve_project(const std::string& path, const ResolveOptions& options, DiagnosticSink& sink);
/// Same, from text (tests); `name` is the file name in messages, and relative paths start from its folder.
ResolvedProject resolve_project_text(const std::string& yaml, const std::string& name, const ResolveOptions& options,
                                     DiagnosticSink& sink);

/// The explicit model as YAML text, for `out_dir`/model.yaml: relative file references (profile tables) are
/// rewritten to stay valid from `out_dir`.
std::string emit_model(const ResolvedProject& project, const std::string& out_dir);

}  // namespace rf::tagging
