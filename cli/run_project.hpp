// cli/run_project.hpp — project files: `rodforge build project.yaml` (resolve into an explicit model file and
// per-part reports) and `rodforge run project.yaml` (build, solve and export in one go).
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "common/diagnostics.hpp"

namespace rf::tagging {
struct ResolvedProject;
}
namespace rf::solver {
struct Inputs;
struct Model;
struct State;
struct Workspace;
}  // namespace rf::solver

namespace rf::cli {

struct ProjectOptions {
  std::string project_path;
  std::string out_dir;
  std::vector<std::string> set;   // NAME=VALUE parameter overrides
  bool quiet = false;
  bool allow_large = false;  // past the size limits of cli/run_size_check.hpp
  std::vector<std::string> outputs;  // run: --outputs, as for solve
  bool reuse = false;  // run: keep OUT's results when they are of the same model (its hash) instead of solving
  std::function<void(solver::State&, const solver::Workspace&)> control;  // run: SolveOptions::control
  const solver::Inputs* inputs = nullptr;                                 // run: SolveOptions::inputs
  double realtime = 0.0;                                                  // run: SolveOptions::realtime
  // A file built in code: its content, read instead of project_path's (which then names it in messages and is
  // where its relative paths start), how its diagnostics are printed, and model.yaml's first comment line.
  std::string text;
  std::function<std::string(const Diagnostic&)> describe;  // default: Diagnostic::format
  std::string header;
};

/// `--set NAME=VALUE` texts into values; false (with the message in `error`) for one that is not NAME=NUMBER.
bool parse_overrides(const std::vector<std::string>& set, std::map<std::string, double>& out, std::string& error);

/// The project or model file at `path` resolved into a Spec as `rodforge run` does it: a project through the
/// tagging passes with `values` as its parameters, a model file with `values` set by path
/// (model/number_at_path.hpp); then checked against the run size limits (allow_large, the output folder's disk)
/// and compiled (into *compiled when given), so that every problem is in `sink` before anything is written. With
/// `text`, that is the file's content and nothing is read at `path`, which names the file in messages and is where
/// its relative paths start.
tagging::ResolvedProject resolve_input(const std::string& path, const std::map<std::string, double>& values,
                                       bool allow_large, const std::string& out_dir, DiagnosticSink& sink,
                                       solver::Model* compiled = nullptr, const std::string* text = nullptr);

/// Writes OUT/model.yaml, OUT/choices.txt (what was decided) and OUT/parts/<beam>/{stations.csv,outline.svg}.
/// Nothing is written when the project has errors. Exit codes as for solve.
int run_build_project(const ProjectOptions& options);

/// The files of `build` for a resolved project without errors (model.yaml, choices.txt, parts/, bodies/), as
/// run_build_project writes them; the choices go to stderr unless `quiet`. Locks out_dir for the writing
/// (cli/output_folder.hpp) unless the caller holds a lock already; `header`, when given, is model.yaml's first
/// comment line. kOk; kInputError, with nothing written, when one of project.input_files is where it would write
/// (symbolic links followed); or kOutputError.
int write_built_project(tagging::ResolvedProject& project, const std::string& out_dir, bool quiet,
                        bool output_locked = false, const std::string& header = "");

/// Builds into OUT/model/, then solves OUT/model/model.yaml into OUT (tables, VTK, GLB, plots, report). With
/// `reuse`, a finished run in OUT (summary.json converged or failed, not interrupted) of a model.yaml with the
/// same content hash is kept as it is: nothing is solved, and the exit code is that run's (kOk, kSolveFailed).
int run_project(const ProjectOptions& options);

/// `validate` of a project file: resolves and compiles it, prints every problem; writes nothing.
int run_validate_project(const std::string& path, bool allow_large = false);

/// Whether a YAML file is a project file (has a parameters, geometry or parts section) rather than a model.
bool is_project_file(const std::string& path);

}  // namespace rf::cli
