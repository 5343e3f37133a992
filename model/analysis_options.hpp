// model/analysis_options.hpp — the analysis section of a Spec as the solvers' option structs (one
// place for the CLI, tests and benchmarks).
#pragma once
#include "solver/dynamic_solver.hpp"
#include "solver/static_solver.hpp"
#include "model/spec.hpp"

namespace rf::model {

inline solver::StaticOptions static_options(const StaticAnalysisSpec& s) {
  solver::StaticOptions o;
  o.load_steps = s.load_steps;
  o.max_load_steps = s.max_load_steps;
  o.min_step = s.min_step;
  o.max_iterations = s.max_iterations;
  o.residual_tolerance = s.residual_tolerance;
  o.increment_tolerance = s.increment_tolerance;
  return o;
}

inline solver::DynamicOptions dynamic_options(const DynamicAnalysisSpec& d) {
  solver::DynamicOptions o;
  o.duration = d.duration;
  o.step = d.step;
  o.output_interval = d.output_interval;
  o.rho_inf = d.rho_inf;
  o.max_iterations = d.max_iterations;
  o.tolerance = d.tolerance;
  o.adaptive = d.adaptive;
  o.min_step = d.min_step;
  o.error_tolerance = d.error_tolerance;
  return o;
}

}  // namespace rf::model
