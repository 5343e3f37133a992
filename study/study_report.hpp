// study/study_report.hpp — DIR/report.html of a study (offline, inline SVG, as the run report): the designs
// worst first, parallel coordinates of parameters and criteria, each criterion's sensitivity to each
// parameter, and the worst designs' deformed shapes.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "study/study_results.hpp"
#include "study/study_spec.hpp"

namespace rf::study {

/// Spearman's rank correlation of y with x (ties take their mean rank); nullopt with fewer than 3 pairs or
/// when either has no spread.
std::optional<double> rank_correlation(const std::vector<double>& x, const std::vector<double>& y);

/// The main effect of a grid parameter on y: the range (largest minus smallest) of y's mean over the designs at
/// each of x's levels; nullopt with fewer than 2 levels.
std::optional<double> main_effect(const std::vector<double>& x, const std::vector<double>& y);

/// The designs' order in the report, worst first: not run to their end, then failed by their smallest relative
/// margin (margin over the requirement's magnitude, or the margin itself for a requirement of 0), then passed
/// the same way.
std::vector<size_t> worst_first(const StudySpec& s, const std::vector<DesignOutcome>& outcomes);

/// The report; the deformed shapes of the `shapes` worst designs that ran are read from
/// DIR/designs/ID/tables/nodes.csv.
std::string study_report_html(const StudySpec& s, const std::vector<DesignOutcome>& outcomes,
                              const std::filesystem::path& out, int shapes = 3);

}  // namespace rf::study
