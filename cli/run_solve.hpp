// cli/run_solve.hpp — the `solve` and `validate` subcommands: chain read_spec -> compile_model ->
// solve_static -> exporter, and map every failure to a message and an exit code.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "exporter/sink.hpp"
#include "solver/workspace.hpp"

namespace rf::cli {

/// Exit codes of the rodforge program (docs/outputs.md).
enum ExitCode : int {
  kOk = 0,
  kSolveFailed = 1,   // the solve did not converge; converged increments were written
  kInputError = 2,    // the model file is unusable (messages name file:line:col)
  kOutputError = 3,   // results could not be written
  kInternalError = 4,
  // 128 + SIGINT (130) or SIGTERM (143): interrupted; the frames computed so far were written
};

struct SolveOptions {
  std::string model_path;
  std::string out_dir;
  bool quiet = false;     // no progress line
  bool output_locked = false;  // the caller holds out_dir's lock already (`run`: for the build and the solve)
  bool output_used_before = false;  // with output_locked: the caller's OutputLock::used_before()
  bool allow_large = false;         // past the size limits of cli/run_size_check.hpp
  std::vector<std::string> outputs;  // --outputs: model::output_formats() names; empty: the model's outputs.formats
  // Dynamics: called at t = 0 and after every accepted step (solver::DynamicOptions::control); a controller sets
  // the state's inputs there. An exception from it propagates after the frames so far are written. Empty: none.
  std::function<void(solver::State&, const solver::Workspace&)> control;
  const solver::Inputs* inputs = nullptr;  // dynamics: inputs from t = 0 (solver::DynamicOptions::inputs); not owned
  // --realtime: a dynamic solve held back to the wall clock at this many simulated seconds per second
  // (cli/realtime_pacer.hpp); 0: as fast as it goes.
  double realtime = 0.0;
};

/// The output families `formats` (model::output_formats() names; empty: model::kDefaultOutputFormats) switch
/// on in `w`; `png_plots` adds PNG copies to a report.
void apply_output_formats(const std::vector<std::string>& formats, bool png_plots, exporter::WriterOptions& w);

int run_solve(const SolveOptions& options);
int run_validate(const std::string& path, bool allow_large = false);

}  // namespace rf::cli
