// tests/test_utils/compile_yaml.hpp — a model file's text read and compiled in one step, for tests that write
// their model inline.
#pragma once
#include <gtest/gtest.h>

#include <string>

#include "model/compile_model.hpp"
#include "model/spec.hpp"

namespace rf::test {

struct Compiled {
  model::Spec spec;
  solver::Model model;
  std::string diagnostics;  // every message, formatted (warnings too)
  bool ok = false;          // no errors
};

enum class Expect { ok, errors_allowed };

/// Reads `yaml` as the model file `name` (relative paths in it resolve from there) and compiles it when it
/// reads without errors. Unless errors are allowed, an error fails the test.
inline Compiled compile_yaml(const std::string& yaml, const std::string& name = "inline.yaml",
                             Expect expect = Expect::ok) {
  Compiled c;
  DiagnosticSink sink;
  c.spec = model::read_spec_from_string(yaml, name, sink);
  if (!sink.has_errors()) c.model = model::compile_model(c.spec, sink);
  c.ok = !sink.has_errors();
  c.diagnostics = sink.format_all();
  if (expect == Expect::ok) EXPECT_TRUE(c.ok) << c.diagnostics;
  return c;
}

/// The compiled model of `yaml`; an error fails the test.
inline solver::Model compile(const std::string& yaml, const std::string& name = "inline.yaml") {
  return compile_yaml(yaml, name).model;
}

}  // namespace rf::test
