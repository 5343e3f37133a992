// study/study_results.hpp — what a study writes when its designs have run (docs/studies.md): results.csv,
// one row per design, and junit.xml, one test case per design and criterion.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "study/evaluate_criteria.hpp"
#include "study/study_spec.hpp"

namespace rf::study {

/// How one design ended.
struct DesignOutcome {
  std::string status;           // passed, failed, error, timeout; empty: not run (the study was interrupted first)
  DesignEvaluation evaluation;  // when the run left results to evaluate
  double wall_seconds = 0.0;
  std::string model_hash;
  std::string message;
  bool reused = false;  // its results were there already, for the same model
};

/// The table of every design (StudySpec::designs order; `outcomes` in the same order).
std::string results_csv(const StudySpec& s, const std::vector<DesignOutcome>& outcomes);
/// JUnit XML: a test suite per design (its parameters as properties), a test case per criterion.
std::string junit_xml(const StudySpec& s, const std::vector<DesignOutcome>& outcomes);

}  // namespace rf::study
