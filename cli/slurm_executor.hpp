// cli/slurm_executor.hpp — a study's designs submitted to Slurm as one job array (`sbatch --array`): each task
// runs its share of the designs with the same rodforge, through the local pool with one worker, into the
// study's folder, which the cluster's nodes share. What was submitted is recorded under DIR/slurm/, so that
// `rodforge study --collect DIR` can tell a task that vanished from a design not yet run.
#pragma once
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cli/interrupt.hpp"
#include "study/study_spec.hpp"

namespace rf::cli {

struct SlurmOptions {
  std::string partition;   // sbatch --partition; empty: the cluster's default
  std::string time;        // sbatch --time (per task); empty: the partition's default
  int array_throttle = 0;  // at most this many tasks at once (--array=...%K); 0: no limit
};

/// Where a design was sent: its array job and task.
struct SlurmTask {
  std::string job;
  int task = 0;
};

/// The first of `program` on PATH; empty when there is none.
std::string find_on_path(const std::string& program);

/// Submits the designs `indices` as one array of at most 1000 tasks (several designs per task beyond that),
/// each task `rodforge study STUDY -o DIR --task-list LIST --task-index $SLURM_ARRAY_TASK_ID`. Removes the
/// designs' earlier run.json first, so that no earlier run passes for this one. Returns the job id; nullopt
/// with `error` set when sbatch is missing or refuses.
std::optional<std::string> submit_design_array(const std::string& study_path, const std::filesystem::path& out,
                                               const study::StudySpec& s, const std::vector<size_t>& indices,
                                               const SlurmOptions& options, std::string& error);

/// Waits until the job's tasks have left Slurm's queue, calling `tick` about twice a second. On an interrupt,
/// cancels the job (scancel) and waits for its tasks to end. False with `error` set when squeue fails.
bool wait_for_array(const std::string& job, const InterruptHandler& interrupt, const std::function<void()>& tick,
                    std::string& error);

/// The design ids of DIR's submissions, each with the task it was last sent to.
std::map<std::string, SlurmTask> submitted_designs(const std::filesystem::path& out);

/// What Slurm says of a task ("FAILED, NonZeroExitCode, exit code 3:0"); empty when it no longer knows it.
std::string slurm_task_state(const SlurmTask& t);

/// The design ids of one array's task `index` (the task side of submit_design_array).
std::vector<std::string> task_designs(const std::filesystem::path& list, int index, std::string& error);

}  // namespace rf::cli
