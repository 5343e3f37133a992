// cli/run_study.hpp — `rodforge study STUDY.yaml -o DIR`: every design of a study run, locally by a pool of
// worker processes (cli/design_pool.hpp) or on Slurm as one job array (cli/slurm_executor.hpp), its criteria
// evaluated, results.csv and junit.xml written (docs/studies.md).
#pragma once
#include <string>

#include "cli/slurm_executor.hpp"

namespace rf::cli {

struct StudyOptions {
  std::string study_path;
  std::string out_dir;
  int jobs = 0;  // local: designs at a time; 0: the machine's cores
  bool quiet = false;
  std::string executor = "local";  // local or slurm
  SlurmOptions slurm;
  bool no_wait = false;       // slurm: submit and return; `--collect DIR` later
  std::string collect_dir;    // --collect DIR: tabulate what the designs in DIR have, run nothing
  bool retry_failed = false;  // run only the designs without a result, or with status error or timeout
  std::string keep;           // full outputs for: worst:K, failed or all designs (empty: none)
  std::string task_list;      // a Slurm task: the array's list of designs (DIR/slurm/array_N.txt)
  int task_index = -1;        // and this task's index in it
};

/// Exit codes (docs/studies.md): 0 every design passed, 1 one failed a criterion, 2 a bad study file, 3 a
/// design could not run (or DIR could not be written, or Slurm could not be used), 128 + signal when interrupted.
int run_study(const StudyOptions& options);

/// `validate` of a study file: reads it and its base project's parameters, prints the designs' count; runs nothing.
int run_validate_study(const std::string& path);

}  // namespace rf::cli
