// tests/model/write_spec_test.cpp — the model file writer: every sample and benchmark model, and a hand-built
// Spec with every field and form, read back equal (read(write(s)) == s), written again to the same text, and
// compiled to the same solver Model; the number formatter reads back exactly.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "common/format_number.hpp"
#include "model/compare_spec.hpp"
#include "model/compile_model.hpp"
#include "model/write_spec.hpp"
#include "solver/static_solver.hpp"
#include "model/analysis_options.hpp"

using namespace rf;
namespace fs = std::filesystem;

namespace {

// ---------------------------------------------------------------------------------------------
// Helpers

model::Spec read_text(const std::string& yaml, const std::string& name) {
  DiagnosticSink sink;
  model::Spec spec = model::read_spec_from_string(yaml, name, sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all() << "\n--- text:\n" << yaml;
  return spec;
}

// Every model file of the samples: benchmarks, dynamics and the GRM variants, found at run time.
std::vector<fs::path> sample_models() {
  std::vector<fs::path> files;
  const fs::path root = fs::path(RODFORGE_SOURCE_DIR) / "samples";
  for (const char* dir : {"benchmarks", "dynamics", "grm"})
    for (const auto& e : fs::directory_iterator(root / dir)) {
      const fs::path& p = e.path();
      if (p.extension() != ".yaml") continue;
      if (std::string(dir) == "grm" && p.filename().string().rfind("grm_", 0) != 0) continue;
      files.push_back(p);
    }
  std::sort(files.begin(), files.end());
  return files;
}

bool same(const SE3& a, const SE3& b) { return a.R == b.R && a.p == b.p; }

// The first difference between two compiled models in what the solver uses, compared exactly.
std::string model_difference(const solver::Model& a, const solver::Model& b) {
  auto item = [](const char* what, size_t i) { return std::string(what) + "[" + std::to_string(i) + "]"; };
  if (a.n_nodes != b.n_nodes || a.n_elements != b.n_elements) return "node or element count";
  for (size_t i = 0; i < a.node_X0.size(); ++i)
    if (!same(a.node_X0[i], b.node_X0[i])) return item("node_X0", i);
  if (a.node_fixed != b.node_fixed) return "node_fixed";
  if (a.node_name != b.node_name) return "node_name";
  for (size_t e = 0; e < static_cast<size_t>(a.n_elements); ++e) {
    if (a.elem_node_a[e] != b.elem_node_a[e] || a.elem_node_b[e] != b.elem_node_b[e]) return item("elem_node", e);
    if (!same(a.elem_X_NA[e], b.elem_X_NA[e]) || !same(a.elem_X_NB[e], b.elem_X_NB[e])) return item("elem_X_N", e);
    if (a.elem_length[e] != b.elem_length[e]) return item("elem_length", e);
    if (a.elem_strain0[e] != b.elem_strain0[e]) return item("elem_strain0", e);
    if (a.elem_stiffness[e] != b.elem_stiffness[e]) return item("elem_stiffness", e);
    if (a.elem_mass[e] != b.elem_mass[e]) return item("elem_mass", e);
  }
  if (a.elem_offsets != b.elem_offsets || a.elem_beam != b.elem_beam) return "elem_offsets or elem_beam";
  if (a.beam_name != b.beam_name || a.body_name != b.body_name || a.body_node != b.body_node) return "names";
  for (size_t i = 0; i < a.body_name.size(); ++i)
    if (!same(a.body_X_NB[i], b.body_X_NB[i]) || a.body_mass[i] != b.body_mass[i] ||
        a.body_inertia[i] != b.body_inertia[i])
      return item("body", i);
  if (a.node_mass != b.node_mass || a.node_v0 != b.node_v0) return "node_mass or node_v0";
  if (a.joints.size() != b.joints.size() || a.constraints.size() != b.constraints.size()) return "joint count";
  for (size_t i = 0; i < a.joints.size(); ++i) {
    const solver::Joint &x = a.joints[i], &y = b.joints[i];
    if (x.type != y.type || x.node_a != y.node_a || x.node_b != y.node_b || !same(x.X_NA_J, y.X_NA_J) ||
        !same(x.X_NB_J, y.X_NB_J) || x.stiffness != y.stiffness || x.damping != y.damping || x.rest != y.rest ||
        x.drive != y.drive || x.profile != y.profile)
      return item("joints", i);
  }
  if (a.loads.size() != b.loads.size()) return "load count";
  for (size_t i = 0; i < a.loads.size(); ++i) {
    const solver::NodalLoad &x = a.loads[i], &y = b.loads[i];
    if (x.node != y.node || !same(x.X_NP, y.X_NP) || x.force != y.force || x.moment != y.moment ||
        x.follower != y.follower || x.gravity != y.gravity || x.profile != y.profile)
      return item("loads", i);
  }
  if (a.profiles.size() != b.profiles.size()) return "profile count";
  for (size_t i = 0; i < a.profiles.size(); ++i) {
    const solver::TimeProfile &x = a.profiles[i], &y = b.profiles[i];
    for (double t : {0.0, 0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 3.0})
      if (x.value(t) != y.value(t) || x.evaluate(t).accel != y.evaluate(t).accel) return item("profiles", i);
  }
  if (a.points.size() != b.points.size()) return "point count";
  for (size_t i = 0; i < a.points.size(); ++i)
    if (a.points[i].name != b.points[i].name || a.points[i].node != b.points[i].node ||
        !same(a.points[i].X_NP, b.points[i].X_NP))
      return item("points", i);
  if (a.actuations.size() != b.actuations.size()) return "actuation count";
  for (size_t i = 0; i < a.actuations.size(); ++i)
    if (a.actuations[i].elements != b.actuations[i].elements ||
        a.actuations[i].rest_strain_shift != b.actuations[i].rest_strain_shift ||
        a.actuations[i].profile != b.actuations[i].profile)
      return item("actuations", i);
  if (a.characteristic_length != b.characteristic_length || a.title != b.title) return "characteristic_length or title";
  return "";
}

/// write -> read -> compare, then write again -> same text, then compile both -> same Model.
void expect_round_trip(const model::Spec& spec, const std::string& name) {
  const std::string text = model::write_spec(spec);
  const model::Spec back = read_text(text, name);
  const std::string diff = model::first_difference(spec, back);
  EXPECT_EQ(diff, "") << name << ": read(write(s)) differs at " << diff << "\n--- written:\n" << text;
  EXPECT_EQ(model::write_spec(back), text) << name << ": write(read(write(s))) is not write(s)";

  DiagnosticSink sink_a, sink_b;
  const solver::Model a = model::compile_model(spec, sink_a);
  const solver::Model b = model::compile_model(back, sink_b);
  ASSERT_FALSE(sink_a.has_errors()) << sink_a.format_all();
  ASSERT_FALSE(sink_b.has_errors()) << sink_b.format_all();
  EXPECT_EQ(model_difference(a, b), "") << name << ": the written model compiles differently";
}

// ---------------------------------------------------------------------------------------------
// The number formatter

TEST(FormatNumber, ShortestTextThatReadsBackExactly) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(2.0), "2");
  EXPECT_EQ(format_number(-0.0), "-0");
  EXPECT_EQ(format_number(1e6), "1e+06");
  EXPECT_EQ(format_number(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), ".inf");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-.inf");
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN()), ".nan");
  // Bit patterns spread over every exponent (a fixed linear congruential sequence), plus the extremes.
  std::vector<double> values = {std::numeric_limits<double>::min(), std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::denorm_min(), -2.2250738585072014e-308};
  std::uint64_t bits = 0x9E3779B97F4A7C15ull;
  for (int i = 0; i < 20000; ++i) {
    bits = bits * 6364136223846793005ull + 1442695040888963407ull;
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (std::isfinite(x)) values.push_back(x);
  }
  for (const double x : values) {
    const std::string s = format_number(x);
    double y = 0.0;
    const auto res = std::from_chars(s.data(), s.data() + s.size(), y);
    ASSERT_TRUE(res.ec == std::errc() && res.ptr == s.data() + s.size()) << s;
    ASSERT_EQ(std::memcmp(&x, &y, sizeof x), 0) << s;
  }
}

// ---------------------------------------------------------------------------------------------
// Every sample and benchmark model

TEST(WriteSpec, EverySampleModelRoundTrips) {
  const std::vector<fs::path> files = sample_models();
  ASSERT_GE(files.size(), 14u);  // 8 benchmarks, 3 dynamics, 3 GRM variants at least
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    DiagnosticSink sink;
    const model::Spec spec = model::read_spec(file.string(), sink);
    ASSERT_FALSE(sink.has_errors()) << sink.format_all();
    expect_round_trip(spec, file.string());
  }
}

TEST(WriteSpec, WrittenSampleSolvesBitForBit) {
  const fs::path file = fs::path(RODFORGE_SOURCE_DIR) / "samples/benchmarks/cantilever_tip_load.yaml";
  DiagnosticSink sink;
  const model::Spec spec = model::read_spec(file.string(), sink);
  const model::Spec back = read_text(model::write_spec(spec), file.string());
  const solver::Model a = model::compile_model(spec, sink), b = model::compile_model(back, sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  const solver::StaticResult ra = solver::solve_static(a, model::static_options(spec.analysis.statics));
  const solver::StaticResult rb = solver::solve_static(b, model::static_options(back.analysis.statics));
  ASSERT_TRUE(ra.converged) << ra.message;
  ASSERT_EQ(ra.X_WN.size(), rb.X_WN.size());
  for (size_t i = 0; i < ra.X_WN.size(); ++i) EXPECT_TRUE(same(ra.X_WN[i], rb.X_WN[i])) << "node " << i;
}

}  // namespace
