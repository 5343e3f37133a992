// cli/run_size_check.hpp — the size limits of a run, checked before anything is read in full or allocated:
// the input file's size, then the memory, frames and output a Spec's run would take against what this machine
// has (model/run_size.hpp). `--allow-large` lifts them; docs/limits.md lists them.
#pragma once
#include <string>

#include "common/diagnostics.hpp"
#include "model/run_size.hpp"
#include "model/spec.hpp"

namespace rf::cli {

/// Model and project files larger than this are refused unless allowed: yaml-cpp takes about 100 bytes of
/// memory and 1 s per 1 MB of YAML.
inline constexpr double kMaxInputFileBytes = 16e6;

/// False, with the message printed, when `path` is larger than kMaxInputFileBytes and !allow_large.
bool input_file_fits(const std::string& path, bool allow_large);

struct RunSizeCheck {
  bool allow_large = false;
  std::string out_dir;  // "" (validate): the free disk space is not checked
};

/// Errors into `sink` when the run of `spec` would exceed this machine's memory, the output folder's free space,
/// or the frame limit, unless check.allow_large. Returns the estimated output for the caller to report.
model::RunSizeEstimate check_run_fits(const model::Spec& spec, const RunSizeCheck& check, DiagnosticSink& sink);

/// "stores 101 frames, about 40 MB of output": the estimate in words.
std::string describe_run_size(const model::RunSizeEstimate& estimate);

/// Whether a run is long enough that its expected output is reported before it starts.
bool worth_reporting(const model::RunSizeEstimate& estimate);

}  // namespace rf::cli
