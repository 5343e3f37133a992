// cli/output_folder.hpp — the output folder of a command (solve, run, build, export): one rodforge writes it
// at a time, temporaries that ended processes left are removed, and a new run clears the results of an
// earlier one before writing its own, so that old and new are never mistaken for one result.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rf::cli {

/// An advisory lock (flock) on DIR/.rodforge.lock, held until destroyed. The kernel releases it when the
/// process ends, however it ends, so a killed run never leaves the folder locked. The file holds the
/// holder's process id and command line, for the message another rodforge gives.
class OutputLock {
 public:
  OutputLock(OutputLock&& other) noexcept;
  OutputLock& operator=(OutputLock&& other) noexcept;
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock();

  /// Whether rodforge wrote into the folder before: it held a summary.json or a lock file when locked (a
  /// run that was killed leaves its lock file but no summary). Only then are earlier results cleared.
  bool used_before() const { return used_before_; }

 private:
  friend std::optional<OutputLock> lock_output_folder(const std::string& dir, std::string& error);
  OutputLock(int fd, bool used_before) : fd_(fd), used_before_(used_before) {}
  int fd_ = -1;
  bool used_before_ = false;
};

/// Creates `dir` when missing and locks it for this process. nullopt with `error` set when another process
/// holds the lock (its process id and command named) or the folder cannot be made or locked. Once locked,
/// removes the temporary files (NAME.tmp.PID) under `dir` whose process has ended.
std::optional<OutputLock> lock_output_folder(const std::string& dir, std::string& error);

/// Removes, in `dir`, every temporary file NAME.tmp.PID (at any depth) whose process PID no longer runs;
/// returns how many. Temporaries of running processes are kept.
int remove_stale_temporaries(const std::filesystem::path& dir);

/// Removes what a solve writes (docs/outputs.md: summary.json first, then tables/, vtk/, beams.pvd,
/// surfaces.pvd, modes.pvd, animation.glb, meshes/, plots/, report.html and geometry/) from `dir`; other files, such as
/// the model that `run` builds in DIR/model/, stay. For a folder rodforge used before (OutputLock::used_before:
/// a folder of the user's own that happens to hold a tables/ is left alone). Returns whether there was
/// anything to remove; throws exporter::OutputError naming the entry that cannot be removed.
bool clear_previous_results(const std::filesystem::path& dir);

/// The first of `inputs` that writing `outputs` (files, or folders written anywhere below) would overwrite,
/// comparing paths with symbolic links resolved; empty when none would.
std::string input_among_outputs(const std::vector<std::string>& inputs,
                                const std::vector<std::filesystem::path>& outputs);

}  // namespace rf::cli
