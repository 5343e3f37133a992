// tests/model/read_spec_test_util.hpp — what the model-reader tests share: reading inline YAML, its errors as
// the user sees them, and a minimal valid model to append to or edit.
// The YAML texts start with a newline, so their first line is line 2.
#pragma once
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "model/spec.hpp"

namespace rf::model::read_spec_testing {

struct Loaded {
  Spec spec;
  DiagnosticSink sink;
};

inline Loaded load(const std::string& yaml) {
  Loaded l;
  l.spec = read_spec_from_string(yaml, "inline.yaml", l.sink);
  return l;
}

// Every error, formatted as the user sees it ("inline.yaml:5:5: error: ...").
inline std::vector<std::string> errors(const DiagnosticSink& sink) {
  std::vector<std::string> out;
  for (const auto& d : sink.errors()) out.push_back(d.format());
  return out;
}

// The single error of a model that has exactly one problem.
inline std::string single_error(const std::string& yaml) {
  const Loaded l = load(yaml);
  EXPECT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
  return l.sink.errors().empty() ? std::string() : l.sink.errors()[0].format();
}

// A minimal valid model that tests append to or edit.
inline constexpr char kMinimal[] = R"(
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 4
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
)";

}  // namespace rf::model::read_spec_testing
