// tagging/resolve_project.hpp — the tagging stage: a project file (a model file that may also import CAD,
// select parts and give them roles, and place joints, supports and loads on parts) resolved into an explicit
// model::Spec: every beam, body, joint, support and load as the solver's model has them.
//
// Passes over what has been found so far (ProjectItems), each in its own file: parameters substituted,
// import_geometry, select_parts (make_beams, make_bodies), place_joints, place_supports, place_loads
// (bending_actuation). Beams, bodies and joints made from parts are built as Spec structs; what the user wrote
// in the model's own form is read by the model reader with its YAML marks, so every problem is reported at the
// project file's line and column.
#pragma once
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/diagnostics.hpp"
#include "model/spec.hpp"
#include "tagging/project_items.hpp"
#include "topology/extract_beam.hpp"

namespace rf::tagging {

struct ResolvedProject {
  std::string file;                                        // the project file
  model::Spec spec;                                        // the explicit model (marks: the project file's)
  std::map<std::string, double> parameters;                // final values
  std::vector<std::pair<std::string, topology::ExtractedBeam>> beams;  // beam name, extraction (reports)
  std::vector<ProjectSurface> surfaces;                    // the parts' surfaces, for the model's `surfaces:`
  std::vector<std::string> choices;                        // what was decided, one line each (joint frames,
                                                           // mass sources, supports found in regions)
  std::vector<std::string> left_out_parts;                 // ResolveOptions::leave_out_failed_parts: soft parts
  std::vector<Diagnostic> left_out_problems;               // that became no beam, and their errors
  std::vector<std::string> input_files;                    // the project file and every geometry file read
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

}  // namespace rf::tagging
