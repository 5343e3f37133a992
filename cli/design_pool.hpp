// cli/design_pool.hpp — the designs of a study run by a pool of worker processes: each design one `rodforge run
// BASE --set ... --outputs csv --reuse -o DIR/designs/ID` in a process group of its own, so that a crash, a
// divergence or a hang stops only that design. Used by the local executor and by each Slurm task.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "cli/design_outcome.hpp"
#include "cli/interrupt.hpp"
#include "study/study_spec.hpp"

namespace rf::cli {

/// The folder of a design's run.
std::filesystem::path design_folder(const std::filesystem::path& out, const study::Design& d);

/// This program's own path (/proc/self/exe), which the designs' processes and Slurm's tasks run.
std::string rodforge_executable();

/// Runs `args` (args[0] a path) with its output appended to `log`, and waits: its exit code, or 128 + the signal
/// that ended it.
int run_and_wait(const std::vector<std::string>& args, const std::filesystem::path& log);

/// Runs the designs `indices` of `s`, `jobs` at a time, into design_folder(out, ...). As each ends, its
/// DesignRun is written to its folder's run.json and `on_end(index, run)` is called. A design past the study's
/// timeout gets SIGTERM (it stops at its step and keeps its frames), then SIGKILL 5 s later. Once `interrupt`
/// has caught a signal, no design starts and those in flight are stopped the same way (recorded interrupted).
/// Throws exporter::OutputError when a run.json cannot be written.
void run_design_pool(const study::StudySpec& s, const std::filesystem::path& out, const std::vector<size_t>& indices,
                     int jobs, const InterruptHandler& interrupt,
                     const std::function<void(size_t, const DesignRun&)>& on_end);

}  // namespace rf::cli
