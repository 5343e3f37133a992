// study/evaluate_criteria.hpp — a design's criteria (docs/studies.md) from the files of its run: the
// measures read from summary.json and tables/*.csv, the expressions evaluated, the margins and pass/fail.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "study/study_spec.hpp"

namespace rf::study {

/// The number `m` stands for in the run written to `run_dir` (a `rodforge run` output folder); nullopt with
/// `error` set when the run has no such output (a point that is not in points.csv: the names it has listed).
std::optional<double> measure_run(const Measure& m, const std::filesystem::path& run_dir, std::string& error);

struct CriterionResult {
  std::optional<double> value;   // nullopt: could not be taken (error says why)
  std::optional<double> margin;  // with a requirement: >= 0 passes
  bool passed = false;           // value taken and margin >= 0 (or no requirement)
  std::string error;
};

struct DesignEvaluation {
  std::vector<CriterionResult> criteria;  // as StudySpec::criteria
  bool all_taken = true;                  // every value could be taken
  bool all_passed = true;
  std::string message;  // the failed requirements ("tip_angle = 0.31 < min 0.5"), or what could not be taken
};

/// Every criterion of `s` for `design`, whose run is in `run_dir`.
DesignEvaluation evaluate_criteria(const StudySpec& s, const Design& design, const std::filesystem::path& run_dir);

}  // namespace rf::study
