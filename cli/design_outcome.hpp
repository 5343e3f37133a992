// cli/design_outcome.hpp — how one design of a study ended: the facts its worker records when the design's
// process ends (DIR/designs/ID/run.json), and the outcome built from them and from the design's files. Every
// executor (the local pool, a Slurm task) records the same facts, and results.csv is made from them alone,
// so that the executors' tables are the same.
#pragma once
#include <filesystem>
#include <optional>
#include <string>

#include "study/study_results.hpp"
#include "study/study_spec.hpp"

namespace rf::cli {

/// What the worker saw of a design's process.
struct DesignRun {
  int exit_code = -1;        // the process's exit code; -1 when a signal ended it
  int signal = 0;            // the signal that ended it
  bool timed_out = false;    // stopped at the study's timeout
  bool interrupted = false;  // stopped because the study was interrupted
  double wall_seconds = 0.0;
};

/// Writes DIR/run.json atomically (throws exporter::OutputError).
void write_design_run(const std::filesystem::path& dir, const DesignRun& run);
/// DIR/run.json; nullopt when absent or unreadable (the design never ended under a worker).
std::optional<DesignRun> read_design_run(const std::filesystem::path& dir);

/// The outcome of design `index`, run into `dir`: its status, message, model hash, and its criteria taken from
/// its files. An interrupted run is not run (status empty).
study::DesignOutcome design_outcome(const study::StudySpec& s, size_t index, const std::filesystem::path& dir,
                                    const DesignRun& run);

}  // namespace rf::cli
