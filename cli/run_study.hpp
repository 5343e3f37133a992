// cli/run_study.hpp — `rodforge study STUDY.yaml -o DIR`: every design of a study run by a pool of worker
// processes (each design a `rodforge run` of its own), its criteria evaluated, results.csv and junit.xml
// written (docs/studies.md).
#pragma once
#include <string>

namespace rf::cli {

struct StudyOptions {
  std::string study_path;
  std::string out_dir;
  int jobs = 0;  // designs at a time; 0: the machine's cores
  bool quiet = false;
};

/// Exit codes (docs/studies.md): 0 every design passed, 1 one failed a criterion, 2 a bad study file, 3 a
/// design could not run (or DIR could not be written), 128 + signal when interrupted.
int run_study(const StudyOptions& options);

/// `validate` of a study file: reads it and its base project's parameters, prints the designs' count; runs nothing.
int run_validate_study(const std::string& path);

}  // namespace rf::cli
