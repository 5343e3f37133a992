// tests/simulation/simulation_test.cpp — the library API (include/rodforge/simulation.hpp): stepping equal to the
// CLI's run, inputs against the physics they stand for, and the errors of bad files and inputs.
#include "rodforge/simulation.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/test_utils/paths.hpp"

namespace {

namespace fs = std::filesystem;
using rodforge::Simulation;

fs::path sim_test_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("rf_simulation_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path write_sim_model(const fs::path& dir, const std::string& text) {
  const fs::path f = dir / "model.yaml";
  std::ofstream(f) << text;
  return f;
}

// A rigid bob of mass 2 kg at 0.5 m from a revolute pin about z at the origin: 0.52 kg m^2 about the pin.
constexpr double kPivotInertia = 0.02 + 2.0 * 0.5 * 0.5;
std::string pendulum_model(const std::string& joint_extra = "", const std::string& loads = "") {
  return "rigid_bodies:\n"
         "  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.02], position: [0.5, 0, 0]}\n"
         "joints:\n"
         "  - {name: pin, type: revolute, a: ground, b: bob, position: [0, 0, 0]" +
         joint_extra + "}\n" + (loads.empty() ? "" : "loads:\n" + loads) +
         "analysis: {type: dynamic, duration: 1.0, step: 0.01, output_interval: 0.1}\n";
}

// points.csv of a CLI run: the rows of `point` as (time, x, y, z).
std::vector<std::array<double, 4>> cli_point_rows(const fs::path& csv, const std::string& point) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header: step,time,point,x,y,z,...
  std::vector<std::array<double, 4>> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<std::string> cells;
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (cells.size() < 6 || cells[2] != point) continue;
    rows.push_back({std::stod(cells[1]), std::stod(cells[3]), std::stod(cells[4]), std::stod(cells[5])});
  }
  return rows;
}

TEST(Simulation, StepsAsTheCliRuns) {
  const fs::path dir = sim_test_dir("cli");
  const std::string model = rf::test::source_path("samples/dynamics/flexible_pendulum_joint.yaml").string();
  const std::string cmd = rf::test::rodforge_exe() + " run " + model + " --set joints.shoulder.stiffness=2 -o " +
                          (dir / "out").string() + " --outputs csv > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto rows = cli_point_rows(dir / "out" / "tables" / "points.csv", "rod.end");
  ASSERT_EQ(rows.size(), 101u);  // 2 s at 0.02 s, and t = 0

  Simulation sim(model, {{"joints.shoulder.stiffness", 2.0}});
  size_t row = 0;
  auto compare = [&](const Simulation& s) {
    if (row < rows.size() && std::abs(s.time() - rows[row][0]) < 1e-9) {
      const rodforge::Vec3 p = s.point("rod.end").position;
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], rows[row][1 + k], 1e-12) << "t = " << s.time();
      ++row;
    }
  };
  compare(sim);
  sim.run_until(2.0, compare);
  EXPECT_EQ(row, rows.size());
  EXPECT_FALSE(sim.step());  // at the duration
  fs::remove_all(dir);
}

TEST(Simulation, JointTorqueAcceleratesThePendulum) {
  const fs::path dir = sim_test_dir("torque");
  const std::string model = write_sim_model(dir, pendulum_model()).string();
  Simulation rest(model);
  EXPECT_THAT(rest.input_names(), ::testing::ElementsAre("joint.pin.force"));
  rest.run_until(0.3);
  EXPECT_EQ(rest.joint("pin").q, 0.0);  // no load: at rest

  // Set before the first step, the torque is in the initial accelerations: a constant torque about a fixed axis
  // gives q = tau t^2 / (2 I), which generalized-alpha integrates exactly (a constant acceleration).
  Simulation sim(model);
  const double tau = 0.26, alpha = tau / kPivotInertia;
  sim.set_input("joint.pin.force", tau);
  EXPECT_EQ(sim.input("joint.pin.force"), tau);
  sim.run_until(0.5);
  const rodforge::JointState j = sim.joint("pin");
  EXPECT_NEAR(j.q, 0.5 * alpha * 0.25, 1e-12);
  EXPECT_NEAR(j.q_dot, alpha * 0.5, 1e-12);
  EXPECT_NEAR(j.drive_force, tau, 1e-15);
  // The bob turns about the pin at 0.5 m.
  const rodforge::Vec3 p = sim.body("bob").position;
  EXPECT_NEAR(p[0], 0.5 * std::cos(j.q), 1e-12);
  EXPECT_NEAR(p[1], 0.5 * std::sin(j.q), 1e-12);
  // clear_input gives the model back: no torque, so the rate holds from t = 0.5 s on. The next step starts from the
  // accelerations just after the jump (the solver's correct_for_input_jump), so the impulse is exactly tau 0.5 s.
  sim.clear_input("joint.pin.force");
  EXPECT_TRUE(std::isnan(sim.input("joint.pin.force")));
  sim.run_until(1.0);
  EXPECT_NEAR(sim.joint("pin").q_dot, alpha * 0.5, 1e-12);
  EXPECT_NEAR(sim.joint("pin").q, 0.5 * alpha * 0.25 + alpha * 0.5 * 0.5, 1e-12);
  fs::remove_all(dir);
}

TEST(Simulation, ForceInputReplacesAForceDrivesProfile) {
  const fs::path dir = sim_test_dir("force_drive");
  // The drive's own 5 N m is replaced: the pendulum turns as under the input's 0.26 N m alone.
  Simulation sim(write_sim_model(dir, pendulum_model(", force: {type: constant, value: 5.0}")).string());
  EXPECT_THAT(sim.input_names(), ::testing::ElementsAre("joint.pin.force"));
  sim.set_input("joint.pin.force", 0.26);
  sim.run_until(0.5);
  const double alpha = 0.26 / kPivotInertia;
  EXPECT_NEAR(sim.joint("pin").q, 0.5 * alpha * 0.25, 1e-12);
  EXPECT_NEAR(sim.joint("pin").drive_force, 0.26, 1e-15);
  fs::remove_all(dir);
}

TEST(Simulation, ClearedInputsAreTheModelBitForBit) {
  const fs::path dir = sim_test_dir("cleared");
  const std::string model =
      write_sim_model(dir, pendulum_model(", stiffness: 3.0, damping: 0.1",
                                          "  - {type: gravity, value: [0, -9.81, 0], profile: {type: ramp, to: 1.0, "
                                          "start: 0, end: 0.5}}\n"))
          .string();
  Simulation plain(model), cleared(model);
  cleared.set_input("joint.pin.force", 1.0);
  cleared.set_input("load.0", 2.0);
  cleared.clear_input("joint.pin.force");
  cleared.clear_input("load.0");
  while (plain.step()) {
    ASSERT_TRUE(cleared.step());
    ASSERT_EQ(plain.joint("pin").q, cleared.joint("pin").q) << "t = " << plain.time();
    ASSERT_EQ(plain.body("bob").velocity, cleared.body("bob").velocity) << "t = " << plain.time();
  }
  EXPECT_LT(plain.joint("pin").q, -0.5);  // it did move
  fs::remove_all(dir);
}

// The text of the rodforge::Error `f` throws, or "no error".
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const rodforge::Error& e) {
    return e.what();
  }
  return "no error";
}

std::string read_text(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The rows of a CSV file as cells, the header first.
std::vector<std::vector<std::string>> csv_rows(const fs::path& f) {
  std::ifstream in(f);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::stringstream ss(line);
    rows.emplace_back();
    for (std::string c; std::getline(ss, c, ',');) rows.back().push_back(c);
  }
  return rows;
}

TEST(Simulation, NanInputIsAnErrorNamingTheInputAndTheTime) {
  const fs::path dir = sim_test_dir("nan");
  const std::string model = write_sim_model(dir, pendulum_model()).string();
  Simulation sim(model);
  sim.set_input("joint.pin.force", 0.26);
  sim.run_until(0.25);
  EXPECT_EQ(error_of([&] { sim.set_input("joint.pin.force", NAN); }),
            "input 'joint.pin.force': the value is NaN at t = 0.25 s; clear_input('joint.pin.force') gives the "
            "model's profile back");
  EXPECT_THAT(error_of([&] { sim.set_input("joint.pin.force", -INFINITY); }),
              ::testing::HasSubstr("input 'joint.pin.force': the value is infinite at t = 0.25 s"));
  EXPECT_EQ(sim.input("joint.pin.force"), 0.26);  // the command held is unchanged
  // An unknown name is reported as such whatever the value.
  EXPECT_THAT(error_of([&] { sim.set_input("joint.pn.force", NAN); }), ::testing::HasSubstr("unknown input"));

  // A controller computing NaN inside run(): the run stops there, summary.json says failed at that time naming
  // the input, the frames so far are written and the exception propagates.
  const std::string message = error_of([&] {
    sim.run((dir / "out").string(), [](Simulation& s) {
      s.set_input("joint.pin.force", s.time() > 0.255 ? 0.0 / (s.time() - s.time()) : 0.26);
    });
  });
  EXPECT_THAT(message, ::testing::HasSubstr("input 'joint.pin.force': the value is NaN at t = 0.26 s"));
  const std::string summary = read_text(dir / "out" / "summary.json");
  EXPECT_THAT(summary, ::testing::HasSubstr("\"status\": \"failed\""));
  EXPECT_THAT(summary, ::testing::HasSubstr("stopped at t = 0.26 s by an exception from the control: input "
                                            "'joint.pin.force': the value is NaN at t = 0.26 s"));
  const auto rows = csv_rows(dir / "out" / "tables" / "joints.csv");
  ASSERT_EQ(rows.size(), 4u);  // the header and t = 0, 0.1, 0.2 (output_interval 0.1)
  EXPECT_EQ(std::stod(rows.back()[1]), 0.2);
  fs::remove_all(dir);
}

// The model file's PID controller seen through the library, stepped, against `rodforge run`'s controllers.csv.
TEST(Simulation, ControllersAsTheCliTables) {
  const fs::path dir = sim_test_dir("controllers");
  const std::string model = rf::test::source_path("samples/controllers/pendulum_pid.yaml").string();
  const std::string cmd = rf::test::rodforge_exe() + " run " + model + " --set analysis.duration=0.4 -o " +
                          (dir / "out").string() + " --outputs csv > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto rows = csv_rows(dir / "out" / "tables" / "controllers.csv");
  ASSERT_GT(rows.size(), 100u);
  ASSERT_THAT(rows[0], ::testing::ElementsAre("step", "time", "controller", "input", "sampled_at", "target",
                                              "measurement", "error", "command", "saturated"));

  Simulation sim(model, {{"analysis.duration", 0.4}});
  EXPECT_THAT(sim.controller_names(), ::testing::ElementsAre("hold_angle"));
  size_t row = 1, saturated = 0;
  const auto compare = [&](const Simulation& s) {
    if (row >= rows.size() || std::abs(std::stod(rows[row][1]) - s.time()) > 1e-9) return;  // not an output time
    const std::vector<std::string>& r = rows[row];
    ASSERT_EQ(r.size(), 10u);
    const rodforge::ControllerState c = s.controller("hold_angle");
    EXPECT_EQ(c.name, r[2]);
    EXPECT_EQ(c.input, r[3]);
    EXPECT_EQ(c.input, "joint.hinge.force");
    EXPECT_NEAR(c.sampled_at, std::stod(r[4]), 1e-12) << "t = " << s.time();
    EXPECT_NEAR(c.target, std::stod(r[5]), 1e-12) << "t = " << s.time();
    EXPECT_NEAR(c.measurement, std::stod(r[6]), 1e-12) << "t = " << s.time();
    EXPECT_NEAR(c.error, std::stod(r[7]), 1e-12) << "t = " << s.time();
    EXPECT_NEAR(c.command, std::stod(r[8]), 1e-12) << "t = " << s.time();
    EXPECT_EQ(c.saturated, r[9] == "1") << "t = " << s.time();
    saturated += c.saturated;
    ++row;
  };
  compare(sim);
  sim.run_until(0.4, compare);
  EXPECT_EQ(row, rows.size());
  EXPECT_GT(saturated, 0u);  // the swing saturates it
  const std::vector<rodforge::ControllerState> all = sim.controllers();
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].command, sim.controller("hold_angle").command);
  EXPECT_THAT(error_of([&] { sim.controller("hold_angel"); }), ::testing::HasSubstr("did you mean 'hold_angle'"));
  fs::remove_all(dir);
}

TEST(Simulation, NodePositionsViewIsTheStateUpdatedInPlace) {
  Simulation sim(rf::test::source_path("samples/dynamics/flexible_pendulum_joint.yaml").string());
  sim.set_input("joint.shoulder.force", 0.5);  // before the first step: the initial state is made again
  const Simulation::PositionsView v = sim.node_positions_view();
  ASSERT_EQ(v.count, sim.node_count());
  ASSERT_GE(v.stride, 3);
  const std::vector<double> before(v.data, v.data + (v.count - 1) * v.stride + 3);
  sim.run_until(0.2);
  const Simulation::PositionsView w = sim.node_positions_view();
  EXPECT_EQ(w.data, v.data);                                               // the same memory, moved by the steps
  EXPECT_NE(std::vector<double>(v.data, v.data + before.size()), before);  // the pendulum swung
  for (int n = 0; n < v.count; ++n)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(v.data[n * v.stride + k], sim.node(n).frame.position[k]) << n;
}

TEST(Simulation, TargetInputMovesARigidlyDrivenJoint) {
  const fs::path dir = sim_test_dir("target");
  Simulation sim(write_sim_model(dir, pendulum_model(", motion: {type: constant, value: 0}")).string());
  EXPECT_THAT(sim.input_names(), ::testing::ElementsAre("joint.pin.target"));
  // A controller commanding the next step's point of a smooth trajectory q_d = A (1 - cos w t): the rigid drive's
  // row holds q on it at every step, and the rate follows q_d' to the integrator's second order (A w^3 h^2).
  const double A = 0.1, w = 2.0 * M_PI, h = 0.01;
  const auto q_d = [&](double t) { return A * (1.0 - std::cos(w * t)); };
  sim.set_input("joint.pin.target", q_d(h));
  int steps = 0;
  sim.run_until(1.0, [&](Simulation& s) {
    const rodforge::JointState j = s.joint("pin");
    EXPECT_NEAR(j.q, q_d(s.time()), 1e-12) << "t = " << s.time();
    EXPECT_NEAR(j.q_dot, A * w * std::sin(w * s.time()), A * w * w * w * h * h) << "t = " << s.time();
    s.set_input("joint.pin.target", q_d(s.time() + h));
    ++steps;
  });
  EXPECT_EQ(steps, 100);
  fs::remove_all(dir);
}

TEST(Simulation, LoadLevelScalesALoadAsItsValueDoes) {
  const fs::path dir = sim_test_dir("load");
  const std::string gravity = "  - {type: gravity, value: [0, -9.81, 0]}\n";
  Simulation scaled(write_sim_model(dir, pendulum_model("", gravity)).string());
  Simulation doubled(write_sim_model(dir, pendulum_model("", gravity)).string(), {{"loads.0.value.1", -19.62}});
  scaled.set_input("load.0", 2.0);
  for (int i = 0; i < 30; ++i) {
    ASSERT_TRUE(scaled.step());
    ASSERT_TRUE(doubled.step());
    EXPECT_NEAR(scaled.joint("pin").q, doubled.joint("pin").q, 1e-12) << "t = " << scaled.time();
  }
  EXPECT_LT(scaled.joint("pin").q, -0.1);  // it swings down
  Simulation off(write_sim_model(dir, pendulum_model("", gravity)).string());
  off.set_input("load.0", 0.0);
  off.run_until(0.3);
  EXPECT_EQ(off.joint("pin").q, 0.0);
  fs::remove_all(dir);
}

TEST(Simulation, ActuationLevelScalesTheActiveStress) {
  const fs::path dir = sim_test_dir("actuation");
  const std::string bar =
      "beams:\n  - name: bar\n    start: [0, 0, 0]\n    end: [0.5, 0, 0]\n    elements: 6\n"
      "    section: {EA: 2.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 0.6, EI2: 0.8, EI3: 0.8, mass_per_length: 0.2, "
      "rotary_inertia: [1e-4, 5e-5, 5e-5]}\n"
      "supports:\n  - {point: bar.start, type: clamp}\n"
      "loads:\n  - {type: active_stress, beam: bar, stress: [0, 0, 0, 0, 0, 0.1]}\n"
      "analysis: {type: dynamic, duration: 0.2, step: 0.002}\n";
  Simulation sim(write_sim_model(dir, bar).string());
  Simulation tripled(write_sim_model(dir, bar).string(), {{"loads.0.stress.5", 0.3}});
  EXPECT_THAT(sim.input_names(), ::testing::ElementsAre("load.0", "actuation.bar"));
  sim.set_input("actuation.bar", 3.0);
  EXPECT_EQ(sim.input("load.0"), 3.0);  // the same item
  sim.run_until(0.1);
  tripled.run_until(0.1);
  const rodforge::Vec3 a = sim.point("bar.end").position, b = tripled.point("bar.end").position;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 1e-12);
  EXPECT_GT(std::abs(a[1]), 1e-3);  // the moment bends the bar in its plane
  const std::vector<rodforge::SectionState> s = sim.sections("bar");
  ASSERT_EQ(s.size(), 6u);
  EXPECT_NEAR(s[0].s, 0.5 / 12, 1e-15);
  fs::remove_all(dir);
}

TEST(Simulation, BadInputsNameTheNearestOrSayWhy) {
  const fs::path dir = sim_test_dir("bad");
  Simulation sim(write_sim_model(dir, pendulum_model()).string());
  const auto message = [&](const std::string& name) {
    try {
      sim.set_input(name, 1.0);
    } catch (const rodforge::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message("joint.pn.force"), ::testing::HasSubstr("unknown input 'joint.pn.force' (did you mean "
                                                              "'joint.pin.force'?)"));
  EXPECT_THAT(message("joint.pin.target"), ::testing::HasSubstr("has no motion drive"));
  EXPECT_THAT(message("load.0"), ::testing::HasSubstr("the model file has 0 loads"));
  EXPECT_THAT(message("actuation.bar"), ::testing::HasSubstr("unknown input 'actuation.bar'"));
  EXPECT_THROW(sim.set_input("joint.pin.force", INFINITY), rodforge::Error);
  EXPECT_THROW(sim.point("nowhere"), rodforge::Error);
  Simulation driven(write_sim_model(dir, pendulum_model(", motion: {type: constant, value: 0}")).string());
  try {
    driven.set_input("joint.pin.force", 1.0);
    ADD_FAILURE() << "no error";
  } catch (const rodforge::Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("rigidly driven"));
  }
  fs::remove_all(dir);
}

TEST(Simulation, BadFilesThrowTheCliMessages) {
  const fs::path dir = sim_test_dir("badfile");
  const fs::path f = write_sim_model(dir, pendulum_model() + "colour: red\n");
  try {
    Simulation sim(f.string());
    ADD_FAILURE() << "no error";
  } catch (const rodforge::Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(f.string() + ":6:1: error:"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("colour"));
  }
  try {
    Simulation sim(write_sim_model(dir, pendulum_model()).string(), {{"joints.pin.stifness", 1.0}});
    ADD_FAILURE() << "no error";
  } catch (const rodforge::Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("--set joints.pin.stifness"));
  }
  // A missing file and a folder are said to be so, not read as an empty model.
  for (const auto& [path, why] : {std::pair{dir / "missing.yaml", std::string("no such file")},
                                  std::pair{dir, std::string("a folder, not a file")}}) {
    try {
      Simulation sim(path.string());
      ADD_FAILURE() << "no error for " << path;
    } catch (const rodforge::Error& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("cannot read '" + path.string() + "': " + why));
    }
  }
  fs::remove_all(dir);
}

TEST(Simulation, RunWritesTheCliOutputsWithTheCallbackInTheLoop) {
  const fs::path dir = sim_test_dir("run");
  const std::string model = write_sim_model(dir, pendulum_model()).string();
  Simulation sim(model);
  int calls = 0;
  sim.set_input("joint.pin.force", 0.26);  // from t = 0
  sim.run((dir / "out").string(), [&](Simulation& s) {
    ++calls;
    s.set_input("joint.pin.force", 0.26);  // a controller holding its command
  });
  EXPECT_EQ(calls, 101);       // t = 0 and 100 steps
  EXPECT_EQ(sim.time(), 0.0);  // the stepped state is left as it was
  EXPECT_TRUE(fs::exists(dir / "out" / "summary.json"));
  EXPECT_TRUE(fs::exists(dir / "out" / "model" / "model.yaml"));
  // joints.csv records the input's torque as the drive force; the last row's rate is alpha * 1 s.
  std::ifstream in(dir / "out" / "tables" / "joints.csv");
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line)) last = line;
  std::vector<std::string> names, cells;
  std::stringstream hs(header), ls(last);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
  ASSERT_EQ(names.size(), cells.size());
  const auto col = [&](const std::string& n) -> double {
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i].rfind(n, 0) == 0) return std::stod(cells[i]);
    ADD_FAILURE() << "no column " << n << " in " << header;
    return NAN;
  };
  EXPECT_NEAR(col("q_dot"), 0.26 / kPivotInertia, 1e-12);
  EXPECT_NEAR(col("drive_force"), 0.26, 1e-15);
  // An exception from the callback ends the run and propagates; the frames so far are written.
  EXPECT_THROW(sim.run((dir / "out2").string(),
                       [](Simulation& s) {
                         if (s.time() > 0.25) throw std::runtime_error("controller fault");
                       }),
               std::runtime_error);
  EXPECT_TRUE(fs::exists(dir / "out2" / "summary.json"));
  fs::remove_all(dir);
}

}  // namespace
