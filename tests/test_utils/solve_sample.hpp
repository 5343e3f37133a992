// tests/test_utils/solve_sample.hpp — load a model file (usually a sample), optionally edit its Spec,
// compile and solve it statically; for validation tests.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>

#include "solver/static_solver.hpp"
#include "model/analysis_options.hpp"
#include "model/compile_model.hpp"
#include "tests/test_utils/paths.hpp"

namespace rf::test {

struct Solved {
  model::Spec spec;
  solver::Model model;
  solver::StaticResult result;

  SE3 pose(const std::string& point) const {
    for (const auto& p : model.points)
      if (p.name == point) return solver::point_pose(model, result.X_WN, p);
    ADD_FAILURE() << "no point " << point;
    return {};
  }
};

using model::static_options;


/// Solves `file` after `edit` changed its Spec (e.g. the element count). Fails the test on bad input.
inline Solved solve_file(const std::filesystem::path& file,
                         const std::function<void(model::Spec&)>& edit = {}) {
  Solved s;
  DiagnosticSink sink;
  s.spec = model::read_spec(file.string(), sink);
  if (edit) edit(s.spec);
  if (!sink.has_errors()) s.model = model::compile_model(s.spec, sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  if (sink.has_errors()) return s;
  s.result = solver::solve_static(s.model, static_options(s.spec.analysis.statics));
  EXPECT_TRUE(s.result.converged) << s.result.message;
  return s;
}

inline std::function<void(model::Spec&)> with_elements(int n) {
  return [n](model::Spec& spec) {
    for (auto& b : spec.beams) b.elements = n;
  };
}

}  // namespace rf::test
