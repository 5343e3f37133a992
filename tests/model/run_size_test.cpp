// tests/model/run_size_test.cpp — a run's size from its Spec (model/run_size.hpp): frames counted from the
// analysis, memory and output growing with the elements, and the limits' messages at the lines to change.
#include "model/run_size.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/model/read_spec_test_util.hpp"

namespace rf::model {
namespace {

using read_spec_testing::kMinimal;
using read_spec_testing::load;
using ::testing::HasSubstr;

Spec dynamic_spec(const std::string& duration, const std::string& step, const std::string& output_interval) {
  std::string yaml = kMinimal;
  yaml.replace(yaml.find("EI3: 1}"), 7, "EI3: 1, mass_per_length: 1, rotary_inertia: [1, 1, 1]}");
  yaml += "analysis: {type: dynamic, duration: " + duration + ", step: " + step +
          (output_interval.empty() ? "" : ", output_interval: " + output_interval) + "}\n";
  const auto l = load(yaml);
  EXPECT_FALSE(l.sink.has_errors()) << l.sink.format_all();
  return l.spec;
}

TEST(RunSize, FramesFollowTheAnalysis) {
  EXPECT_EQ(estimate_run_size(dynamic_spec("1", "0.01", "")).stored_frames, 101);
  EXPECT_EQ(estimate_run_size(dynamic_spec("1", "0.01", "0.1")).stored_frames, 11);
  EXPECT_EQ(estimate_run_size(dynamic_spec("1", "0.01", "0.001")).stored_frames, 101);  // never finer than a step
  const auto l = load(std::string(kMinimal) + "analysis: {type: static, load_steps: 5}\n");
  EXPECT_EQ(estimate_run_size(l.spec).stored_frames, 6);
}

TEST(RunSize, MemoryAndOutputGrowLinearlyWithTheElements) {
  const auto small = load(kMinimal);
  std::string yaml = kMinimal;
  yaml.replace(yaml.find("elements: 4"), 11, "elements: 4004");
  const auto large = load(yaml);
  const RunSizeEstimate a = estimate_run_size(small.spec), b = estimate_run_size(large.spec);
  EXPECT_EQ(a.elements, 4);
  EXPECT_EQ(b.nodes, 4005);
  const double per_element_memory = (b.memory_bytes - a.memory_bytes) / 4000.0;
  EXPECT_GT(per_element_memory, 10e3);  // the measured 26 kB per element, within the model's rounding
  EXPECT_LT(per_element_memory, 50e3);
  yaml.replace(yaml.find("elements: 4004"), 14, "elements: 8004");
  const RunSizeEstimate c = estimate_run_size(load(yaml).spec);
  EXPECT_NEAR((c.output_bytes - b.output_bytes) / (b.output_bytes - a.output_bytes), 1.0, 1e-12);  // linear
  EXPECT_GT(b.output_bytes,
            900.0 * a.output_bytes);  // the elements' share dwarfs the per-frame rows of a 4-element beam
}

TEST(RunSize, BodiesAndJointsAddTheirTableRowsPerFrame) {
  // A rigid-body model stores no beam elements; its output is its tables' rows (and the plots of its points).
  const std::string body = "rigid_bodies:\n  - {name: bob, mass: 1.0, inertia: [1, 1, 1], position: [0, 0, -1]}\n";
  const std::string joint =
      "joints: [{name: hinge, type: revolute, a: ground, b: bob, position: [0, 0, 0], axis: [0, 1, 0]}]\n";
  const std::string dynamic = "analysis: {type: dynamic, duration: 1, step: 0.01}\n";
  const RunSizeEstimate free_body = estimate_run_size(load(body + dynamic).spec);
  const RunSizeEstimate hinged = estimate_run_size(load(body + joint + dynamic).spec);
  EXPECT_EQ(free_body.elements, 0);
  EXPECT_EQ(free_body.stored_frames, 101);
  // A body's node row and its point's row and plot, each frame.
  EXPECT_GT(free_body.output_bytes, 101 * 500.0);
  // A joint's row each frame: about 285 bytes (measured on the PID pendulum, model/run_size.cpp).
  EXPECT_NEAR((hinged.output_bytes - free_body.output_bytes) / 101.0, 285.0, 1e-9);
}

TEST(RunSize, LimitsNameWhatToChangeAtItsLine) {
  std::string yaml = kMinimal;
  yaml.replace(yaml.find("elements: 4"), 11, "elements: 10000000");
  const auto l = load(yaml);
  DiagnosticSink sink;
  RunSizeLimits limits;
  limits.memory_bytes = 16e9;
  check_run_size(l.spec, estimate_run_size(l.spec), limits, sink);
  ASSERT_EQ(sink.error_count(), 1) << sink.format_all();
  EXPECT_EQ(sink.errors()[0].format(),
            "inline.yaml:6:15: error: the model has 10,000,000 beam elements, which would need about 300 GB of "
            "memory, more than the 16 GB a run may take here: use fewer elements; --allow-large runs it anyway");

  const Spec d = dynamic_spec("1.0e4", "0.001", "");
  DiagnosticSink frames;
  check_run_size(d, estimate_run_size(d), RunSizeLimits{}, frames);
  ASSERT_EQ(frames.error_count(), 1);
  EXPECT_THAT(frames.errors()[0].format(), HasSubstr("the analysis stores 10,000,001 frames (about "));

  const Spec ok = dynamic_spec("1", "0.01", "");
  DiagnosticSink disk;
  limits.disk_bytes = 1000.0;
  check_run_size(ok, estimate_run_size(ok), limits, disk);
  ASSERT_EQ(disk.error_count(), 1);
  EXPECT_THAT(disk.errors()[0].format(), HasSubstr(" in 101 frames; the output folder's disk has 1 kB free"));
}

TEST(RunSize, BytesReadAsPeopleWriteThem) {
  EXPECT_EQ(format_bytes(512), "512 bytes");
  EXPECT_EQ(format_bytes(1.5e6), "1.5 MB");
  EXPECT_EQ(format_bytes(3.8e15), "3.8 PB");
}

}  // namespace
}  // namespace rf::model
