// tests/model/read_controllers_test.cpp — `controllers:` read (model/read_controllers.cpp) and compiled
// (compile_model's build_controllers): each form of measure and target, the defaults, a state feedback's sensor, and
// the refusals the reader makes itself, with their places.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "model/compile_model.hpp"
#include "model/spec.hpp"

using namespace rf;
using ::testing::HasSubstr;

namespace {

// A pendulum on a hinge with the controllers given (each a flow map on its own line, from line 9).
std::string with_controllers(const std::string& list,
                             const std::string& analysis = "type: dynamic, duration: 1, step: 0.01") {
  return "rigid_bodies:\n  - {name: bob, mass: 1, inertia: [0.01, 0.01, 0.01], position: [0, 0, -0.5]}\n"
         "joints:\n  - {name: hinge, type: revolute, a: ground, b: bob, position: [0, 0, 0], axis: [0, 1, 0]}\n"
         "loads:\n  - {type: gravity, value: [0, 0, -9.81]}\n"
         "analysis: {" +
         analysis +
         "}\n"
         "controllers:\n" +
         list;
}

struct Read {
  DiagnosticSink sink;
  model::Spec spec;
  solver::Model model;
};

Read read(const std::string& yaml) {
  Read r;
  r.spec = model::read_spec_from_string(yaml, "m.yaml", r.sink);
  if (!r.sink.has_errors()) r.model = model::compile_model(r.spec, r.sink);
  return r;
}

}  // namespace

TEST(ReadControllers, EveryFormOfMeasureAndTargetAndTheDefaults) {
  const Read r =
      read(with_controllers("  - {name: a, measure: {joint: hinge}, command: joint.hinge.force, target: 0.3}\n"
                            "  - {name: b, measure: {point: bob, component: x}, command: load.0, kp: 2,\n"
                            "     target: {type: ramp, start: 0, end: 1, from: 0, to: 0.1}}\n"));
  ASSERT_FALSE(r.sink.has_errors()) << r.sink.format_all();
  ASSERT_EQ(r.model.controllers.size(), 2u);
  const solver::Controller& a = r.model.controllers[0];
  EXPECT_EQ(a.measure, solver::Controller::Measure::JointCoordinate);
  EXPECT_EQ(a.joint, 0);
  EXPECT_DOUBLE_EQ(a.target.value(5.0), 0.3);
  EXPECT_EQ(a.kp, 0.0);
  EXPECT_EQ(a.min, -INFINITY);
  EXPECT_EQ(a.max, INFINITY);
  EXPECT_EQ(a.anti_windup, solver::Controller::AntiWindup::Clamp);
  EXPECT_EQ(a.sample_period, 0.0);
  EXPECT_EQ(a.command.kind, solver::InputSlot::Kind::JointForce);
  const solver::Controller& b = r.model.controllers[1];
  EXPECT_EQ(b.measure, solver::Controller::Measure::PointPosition);
  EXPECT_EQ(b.component, 0);
  EXPECT_EQ(r.model.points[b.point].name, "bob");
  EXPECT_DOUBLE_EQ(b.target.value(0.5), 0.05);
  EXPECT_EQ(b.command.kind, solver::InputSlot::Kind::LoadLevel);
  EXPECT_EQ(b.command.index, 0);
}

TEST(ReadControllers, BackCalculationTrackingTimeDefaultsToAstromAndHagglundsRule) {
  // T_t = sqrt(T_i T_d), T_i = kp / ki = 2 s, T_d = kd / kp = 0.125 s: 0.5 s; without kd, T_i.
  const Read r = read(with_controllers(
      "  - {name: a, measure: {joint: hinge}, command: joint.hinge.force, kp: 4, ki: 2, kd: 0.5, limits: [-1, 1],\n"
      "     anti_windup: back_calculation}\n"
      "  - {name: b, measure: {point: bob, component: z}, command: load.0, kp: 4, ki: 2, limits: [-1, 1],\n"
      "     anti_windup: back_calculation}\n"));
  ASSERT_FALSE(r.sink.has_errors()) << r.sink.format_all();
  EXPECT_DOUBLE_EQ(r.model.controllers[0].tracking_time, 0.5);
  EXPECT_DOUBLE_EQ(r.model.controllers[1].tracking_time, 2.0);
}

TEST(ReadControllers, TheReadersRefusalsNameTheirPlace) {
  const struct {
    const char* item;
    const char* message;
  } cases[] = {
      {"{name: a, measure: {joint: hinge, point: bob}, command: joint.hinge.force}",
       "m.yaml:9:24: error: controllers[0] 'a': measure: give exactly one of joint (its coordinate q) or point"},
      {"{name: a, measure: {joint: hinge, component: x}, command: joint.hinge.force}",
       "m.yaml:9:39: error: controllers[0] 'a': measure: 'component' is not allowed with joint (a joint has one "
       "coordinate)"},
      {"{name: a, measure: {joint: hinge, quantity: rotation}, command: joint.hinge.force}",
       "m.yaml:9:39: error: controllers[0] 'a': measure: 'quantity' is not allowed with joint"},
      {"{name: a, measure: {joint: hinge}, command: joint.hinge.force, tracking_time: 0.1, limits: [-1, 1]}",
       "m.yaml:9:68: error: controllers[0] 'a': 'tracking_time' is not allowed unless anti_windup is back_calculation"},
      {"{name: a, measure: {joint: hinge}, command: joint.hinge.force, target: fast}",
       "controllers[0] 'a': target (a number, or a profile map)"},
      {"{name: a, measure: {joint: hinge}, command: joint.hinge.force, kq: 1}",
       "unknown key 'kq' (did you mean 'kp'?)"},
      {"{name: a, measure: {joint: hinge}, command: joint.hinge.force, sample_period: -0.01}", "sample_period"},
      {"{name: a, measure: {joint: hinge}, command: joint.hinge.force}\n  - {name: a, measure: {joint: hinge}, "
       "command: load.0}",
       "m.yaml:10:12: error: controllers[1] 'a': name: 'a' names another controller already"},
  };
  for (const auto& c : cases) {
    const Read r = read(with_controllers(std::string("  - ") + c.item + "\n"));
    EXPECT_TRUE(r.sink.has_errors()) << c.item;
    EXPECT_THAT(r.sink.format_all(), HasSubstr(c.message)) << c.item;
  }
}

TEST(ReadControllers, OtherAnalysesIgnoreThemWithAWarning) {
  const Read r = read(with_controllers("  - {name: a, measure: {joint: hinge}, command: joint.hinge.force}\n",
                                       "type: modal, modes: 1"));
  EXPECT_FALSE(r.sink.has_errors()) << r.sink.format_all();
  EXPECT_THAT(r.sink.format_all(), HasSubstr("m.yaml:9:5: warning: controllers act in dynamic analyses only; this "
                                             "modal analysis ignores them"));
}

TEST(ReadControllers, AStateFeedbacksSensorTakesOneResolutionOrOnePerComponentOfTheState) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("rf_read_sf_sensor_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "K.mtx") << "%%MatrixMarket matrix array real general\n1 2\n10\n2\n";
  const auto read_file = [&](const std::string& sensor) {
    std::ofstream(dir / "m.yaml") << with_controllers(
        "  - {name: a, type: state_feedback, gain: K.mtx, commands: [joint.hinge.force], sensor: " + sensor + "}\n");
    auto r = std::make_unique<Read>();
    r->spec = model::read_spec((dir / "m.yaml").string(), r->sink);
    if (!r->sink.has_errors()) r->model = model::compile_model(r->spec, r->sink);
    return r;
  };
  {
    const auto r = read_file("{delay: 0.02, quantization: 0.001}");
    ASSERT_FALSE(r->sink.has_errors()) << r->sink.format_all();
    EXPECT_EQ(r->model.controllers[0].delay, 0.02);
    EXPECT_EQ(r->model.controllers[0].state_quantization, Eigen::Vector2d(0.001, 0.001));
  }
  {
    const auto r = read_file("{quantization: [0.001, 0]}");
    ASSERT_FALSE(r->sink.has_errors()) << r->sink.format_all();
    EXPECT_EQ(r->model.controllers[0].delay, 0.0);
    EXPECT_EQ(r->model.controllers[0].state_quantization, Eigen::Vector2d(0.001, 0.0));
  }
  const struct {
    const char* sensor;
    const char* message;
  } refusals[] = {
      {"{quantization: [0.001, 0.01, 0.01]}",
       "m.yaml:9:104: error: controllers[0] 'a': sensor: quantization: a list of 3 resolutions; it must have one per "
       "component of x = [z; z'] (2, n_dof = 1), or be one number for all of them"},
      {"{quantization: [-0.001, 0]}", "m.yaml:9:105: error: controllers[0] 'a': sensor: quantization"},
      {"{quantization: []}", "expected a number or a non-empty list of numbers, got an empty list"},
      {"{delay: -1}", "controllers[0] 'a': sensor: delay"},
      {"{lag: 0.01}", "unknown key 'lag'"},
  };
  for (const auto& c : refusals) {
    const auto r = read_file(c.sensor);
    EXPECT_TRUE(r->sink.has_errors()) << c.sensor;
    EXPECT_THAT(r->sink.format_all(), HasSubstr(c.message)) << c.sensor;
  }
  // A PID's measurement is one number: its sensor's resolution is one too.
  const Read pid = read(with_controllers(
      "  - {name: a, measure: {joint: hinge}, command: joint.hinge.force, sensor: {quantization: [0.001]}}\n"));
  EXPECT_THAT(pid.sink.format_all(), HasSubstr("controllers[0] 'a': sensor: quantization"));
  fs::remove_all(dir);
}
