// tests/cli/cli_test.cpp — the rodforge program end to end: outputs of `solve`, `validate`, exit codes
// and messages for bad input, and results kept when a solve does not converge.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/test_utils/process.hpp"
#include "tests/test_utils/paths.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

using rf::test::ProcessResult;

ProcessResult run(const std::string& args) { return rf::test::run_rodforge(args); }

fs::path temp_dir(const std::string& name) { return rf::test::fresh_temp_dir("rodforge_cli_test", name); }

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path f = dir / name;
  std::ofstream(f) << text;
  return f;
}

std::string read(const fs::path& f) { return rf::test::read_text(f); }

const std::string kSample = rf::test::source_path("samples/benchmarks/cantilever_tip_load.yaml").string();

constexpr char kGood[] = R"(beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 4
    section: {EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 1.0, EI2: 1.0, EI3: 1.0}
supports:
  - {point: arm.start, type: clamp}
loads:
  - {type: force, point: arm.end, value: [0, 0, -0.1]}
)";

}  // namespace

TEST(Cli, VersionAndHelp) {
  const ProcessResult v = run("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_THAT(v.output, HasSubstr("rodforge "));
  const ProcessResult h = run("--help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_THAT(h.output, HasSubstr("solve"));
  EXPECT_THAT(h.output, HasSubstr("validate"));
  EXPECT_NE(run("").exit_code, 0);                  // a subcommand is required
  EXPECT_NE(run("frobnicate").exit_code, 0);
}

// A mistyped command is named with the nearest one and exit 2; a project file given to `solve` points to `run`.
TEST(Cli, MistypedCommandAndProjectFileToSolveAreNamed) {
  const ProcessResult typo = run("solv x.yaml -o out");
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_THAT(typo.output, HasSubstr("unknown command 'solv' (did you mean 'solve'?)"));
  EXPECT_THAT(typo.output, HasSubstr("commands: solve, validate"));
  const ProcessResult far = run("frobnicate");
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_THAT(far.output, HasSubstr("unknown command 'frobnicate'; commands:"));
  const std::string project = rf::test::source_path("samples/soft_finger/project.yaml").string();
  const ProcessResult solve = run("solve " + project + " -o " + (temp_dir("solve_project") / "out").string());
  EXPECT_EQ(solve.exit_code, 2) << solve.output;
  EXPECT_THAT(solve.output, HasSubstr("is a project file (it has parameters, geometry or parts): use `rodforge run "));
  EXPECT_THAT(solve.output, Not(HasSubstr("unknown key")));
}

TEST(Cli, SolveWritesTheOutputContract) {
  const fs::path out = temp_dir("solve");
  const ProcessResult r = run("solve " + kSample + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(read(out / "summary.json"));
  EXPECT_EQ(j["status"], "converged");
  EXPECT_EQ(j["analysis"], "static");
  for (const char* key : {"message", "steps", "newton_iterations", "wall_seconds", "points"})
    EXPECT_TRUE(j.contains(key)) << key;
  const auto& tip = j["points"]["arm.end"];
  ASSERT_EQ(tip["position"].size(), 3u);
  ASSERT_EQ(tip["rotation"].size(), 4u);
  EXPECT_NEAR(tip["position"][0].get<double>(), 0.44524, 1e-4);
  const std::string nodes = read(out / "tables" / "nodes.csv");
  EXPECT_EQ(nodes.substr(0, nodes.find('\n')), "step,time,node,x,y,z,qw,qx,qy,qz");
  // Step 0 is the reference state, the last step is at load factor 1; 21 nodes per step.
  const int steps = j["steps"].get<int>();
  const size_t lines = std::count(nodes.begin(), nodes.end(), '\n');
  EXPECT_EQ(lines, 1u + 21u * (steps + 1));
  EXPECT_TRUE(fs::exists(out / "tables" / "elements.csv"));
  // No temporary file is left behind.
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(Cli, ValidateAcceptsEverySample) {
  for (const auto& e : fs::recursive_directory_iterator(rf::test::source_path("samples"))) {
    if (e.path().extension() != ".yaml") continue;
    const ProcessResult r = run("validate " + e.path().string());
    EXPECT_EQ(r.exit_code, 0) << e.path() << "\n" << r.output;
  }
}

TEST(Cli, UnknownKeyIsReportedWithPlaceAndSuggestion) {
  const fs::path d = temp_dir("unknown_key");
  std::string text = kGood;
  text.replace(text.find("elements: 4"), 11, "elemnts: 4");
  const fs::path f = write(d, "model.yaml", text);
  for (const std::string cmd : {"validate " + f.string(), "solve " + f.string() + " -o " + (d / "out").string()}) {
    const ProcessResult r = run(cmd);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_THAT(r.output, HasSubstr(f.string() + ":5:5: error:"));
    EXPECT_THAT(r.output, HasSubstr("unknown key 'elemnts' (did you mean 'elements'?)"));
  }
  EXPECT_FALSE(fs::exists(d / "out" / "summary.json"));
}

TEST(Cli, MalformedYamlNamesLineAndColumn) {
  const fs::path d = temp_dir("malformed");
  const fs::path f = write(d, "model.yaml", "beams:\n  - name: arm\n    start: [0, 0, 0\n");
  const ProcessResult r = run("validate " + f.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, ::testing::ContainsRegex("model.yaml:[0-9]+:[0-9]+: error:"));
}

TEST(Cli, LoadOnMissingPointIsReported) {
  const fs::path d = temp_dir("missing_point");
  std::string text = kGood;
  text.replace(text.find("point: arm.end"), 14, "point: arm.tip");
  const fs::path f = write(d, "model.yaml", text);
  const ProcessResult r = run("solve " + f.string() + " -o " + (d / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("model.yaml:10:"));
  EXPECT_THAT(r.output, HasSubstr("unknown point 'arm.tip'"));
  EXPECT_THAT(r.output, HasSubstr("beam 'arm' has points arm.start, arm.end and arm.0 to arm.4"));
  // A near miss gets a suggestion.
  text.replace(text.find("point: arm.tip"), 14, "point: arm.edn");
  const ProcessResult r2 = run("validate " + write(d, "model2.yaml", text).string());
  EXPECT_EQ(r2.exit_code, 2);
  EXPECT_THAT(r2.output, HasSubstr("unknown point 'arm.edn' (did you mean 'arm.end'?)"));
}

TEST(Cli, NonPositiveStiffnessIsReported) {
  const fs::path d = temp_dir("stiffness");
  std::string text = kGood;
  text.replace(text.find("EI2: 1.0"), 8, "EI2: 0.0");
  const fs::path f = write(d, "model.yaml", text);
  const ProcessResult r = run("validate " + f.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("model.yaml:6:"));
  EXPECT_THAT(r.output, HasSubstr("EI2"));
}

TEST(Cli, MissingFileAndUnwritableOutput) {
  EXPECT_NE(run("validate /nonexistent/model.yaml").exit_code, 0);
  const fs::path d = temp_dir("unwritable");
  const fs::path f = write(d, "model.yaml", kGood);
  write(d, "blocker", "a file where the output folder should be");
  const ProcessResult r = run("solve " + f.string() + " -o " + (d / "blocker").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("blocker"));
}

TEST(Cli, NonConvergingSolveKeepsConvergedIncrementsAndFails) {
  // A roll-up far beyond one turn on 3 elements: elements would have to turn past pi, so the solve
  // stops part-way; what converged is written and the exit code is 1.
  const fs::path d = temp_dir("nonconverging");
  const fs::path f = write(d, "model.yaml", R"(beams:
  - name: strip
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 3
    section: {EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 1.0, EI2: 1.0, EI3: 1.0}
supports:
  - {point: strip.start, type: clamp}
loads:
  - {type: moment, point: strip.end, value: [0, -20.0, 0]}
analysis: {type: static, min_step: 1.0e-3}
)");
  const fs::path out = d / "out";
  const ProcessResult r = run("solve " + f.string() + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("failed at load factor"));
  const auto j = nlohmann::json::parse(read(out / "summary.json"));
  EXPECT_EQ(j["status"], "failed");
  const double reached = j["load_factor"].get<double>();
  EXPECT_GT(reached, 0.2);
  EXPECT_LT(reached, 1.0);
  const std::string nodes = read(out / "tables" / "nodes.csv");
  EXPECT_GT(std::count(nodes.begin(), nodes.end(), '\n'), 4 * 2);  // reference + converged increments
}

TEST(Cli, DynamicSampleWritesEnergyAndJointTables) {
  const fs::path out = temp_dir("dynamic");
  const ProcessResult r =
      run("solve " + rf::test::source_path("samples/dynamics/flexible_pendulum_joint.yaml").string() + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(read(out / "summary.json"));
  EXPECT_EQ(j["analysis"], "dynamic");
  EXPECT_EQ(j["status"], "converged");
  const std::string energy = read(out / "tables" / "energy.csv");
  EXPECT_EQ(energy.substr(0, energy.find('\n')),
            "step,time,kinetic,elastic,gravitational,external_work,actuation_work,dissipated,total");
  EXPECT_EQ(std::count(energy.begin(), energy.end(), '\n'), 1 + 101);  // t = 0, 0.02, ..., 2
  const std::string joints = read(out / "tables" / "joints.csv");
  EXPECT_EQ(joints.substr(0, joints.find('\n')), "step,time,joint,type,q,q_dot,fx,fy,fz,mx,my,mz,q_ddot,drive_force,dx,dy,dz,rx,ry,rz,dx_dot,dy_dot,dz_dot,wx,wy,wz");
  EXPECT_EQ(std::count(joints.begin(), joints.end(), '\n'), 1 + 101);
}

TEST(Cli, DynamicTablesCarryVelocitiesAndAccelerations) {
  // A disc spun from rest about its pivot by a constant torque 0.02 N m: J = 0.01 + m r^2 = 0.02 about the
  // pivot, so theta = t^2 / 2 and omega = t. Its centre at r = 0.1 m moves at |v| = 0.1 t with tangential
  // acceleration 0.1 and centripetal 0.1 t^2.
  const fs::path dir = temp_dir("rates"), out = dir / "out";
  const fs::path model = write(dir, "spin.yaml", R"(rigid_bodies:
  - {name: disc, mass: 1.0, inertia: [0.02, 0.02, 0.01], position: [0.1, 0, 0], reference_point: [0, 0, 0]}
joints:
  - {name: motor, type: revolute, a: ground, b: disc, position: [0, 0, 0], force: {type: constant, value: 0.02}}
analysis: {type: dynamic, duration: 0.5, step: 0.01, output_interval: 0.1}
outputs: {points: [disc.cog]}
)");
  const ProcessResult r = run("solve " + model.string() + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream nodes(read(out / "tables" / "nodes.csv"));
  std::string line;
  std::getline(nodes, line);
  EXPECT_EQ(line, "step,time,node,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,ax,ay,az,alpha_x,alpha_y,alpha_z");
  std::istringstream points(read(out / "tables" / "points.csv"));
  std::getline(points, line);
  ASSERT_EQ(line, "step,time,point,x,y,z,ux,uy,uz,qw,qx,qy,qz,vx,vy,vz,ax,ay,az");
  int rows = 0;
  while (std::getline(points, line)) {
    std::vector<double> f;
    std::stringstream ss(line);
    std::string cell;
    for (int c = 0; std::getline(ss, cell, ','); ++c) f.push_back(c == 2 ? 0.0 : std::stod(cell));
    ASSERT_EQ(f.size(), 19u) << line;
    const double t = f[1], th = 0.5 * t * t;
    EXPECT_NEAR(f[3], 0.1 * std::cos(th), 1e-9) << line;
    EXPECT_NEAR(f[13], -0.1 * t * std::sin(th), 1e-9) << line;
    EXPECT_NEAR(f[14], 0.1 * t * std::cos(th), 1e-9) << line;
    // a = 0.1 (-sin, cos) - 0.1 t^2 (cos, sin)
    EXPECT_NEAR(f[16], -0.1 * std::sin(th) - 0.1 * t * t * std::cos(th), 1e-9) << line;
    EXPECT_NEAR(f[17], 0.1 * std::cos(th) - 0.1 * t * t * std::sin(th), 1e-9) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 6);
}

TEST(Cli, GrmSampleComparesItsThreeVariants) {
  const fs::path out = temp_dir("grm");
  const ProcessResult r = rf::test::run_command("RODFORGE=" + rf::test::rodforge_exe() + " bash " +
                                                rf::test::source_path("samples/grm/run.sh").string() + " " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"tip_displacement", "tip_velocity", "tip_acceleration", "joint4_angle", "joint4_rate",
                           "joint4_acceleration"}) {
    EXPECT_THAT(read(out / (std::string(name) + ".svg")), HasSubstr("<polyline")) << name;
    std::istringstream csv(read(out / (std::string(name) + ".csv")));
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line, "time,rigid,flexible,flexible damped") << name;
    int rows = 0;
    while (std::getline(csv, line)) {
      EXPECT_EQ(std::count(line.begin(), line.end(), ','), 3) << line;
      EXPECT_EQ(line.find(",,"), std::string::npos) << name << ": a variant has no value: " << line;
      ++rows;
    }
    EXPECT_EQ(rows, 101) << name;  // t = 0, 0.01, ..., 1
  }
}

TEST(Cli, PlotReportsBadTablesAndColumns) {
  const fs::path dir = temp_dir("plot");
  const fs::path table = write(dir, "t.csv", "step,time,point,ux\n0,0,a,1\n1,0.5,a,x\n");
  ProcessResult r = run("plot " + (dir / "p.svg").string() + " -s A=" + (dir / "none.csv").string() + " -y ux");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("cannot read"));
  r = run("plot " + (dir / "p.svg").string() + " -s A=" + table.string() + " -y uy");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("no column 'uy' (columns: step, time, point, ux)"));
  r = run("plot " + (dir / "p.svg").string() + " -s A=" + table.string() + " -y ux");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("t.csv:3: 'x' in column 'ux' is not a number"));
  r = run("plot " + (dir / "p.svg").string() + " -s A=" + table.string() + " -y ux -w point=b");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("no rows with point=b"));
  EXPECT_FALSE(fs::exists(dir / "p.svg"));
}

// Rows with nan or inf are left out of the plot, and the user is told how many and where the first is.
TEST(Cli, PlotSaysWhichRowsItLeavesOut) {
  const fs::path dir = temp_dir("plot_nan");
  const fs::path table = write(dir, "t.csv", "time,ux\n0,0\n0.25,nan\n0.5,1\n0.75,inf\n1,2\n");
  const ProcessResult r = run("plot " + (dir / "p.svg").string() + " -s A=" + table.string() + " -x time -y ux");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr(table.string() + ":3: warning: 2 rows have a non-finite value (nan or inf) and are "
                                                   "left out of the plot (the first on this line)"));
  EXPECT_TRUE(fs::exists(dir / "p.svg"));
}

TEST(Cli, DynamicSolveThatCannotConvergeKeepsItsFramesAndNamesTheTimeAndElement) {
  // A follower end moment winding a two-element rod into 6 turns: the elements cannot follow past
  // about pi each; the step halves down to min_step and the run stops with what it reached.
  const fs::path dir = temp_dir("dynamic_fail"), out = dir / "out";
  const fs::path model = write(dir, "wind.yaml", R"(beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 2
    section: {EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 1.0, EI2: 1.0, EI3: 1.0, mass_per_length: 0.1,
              rotary_inertia: [1.0e-4, 1.0e-4, 1.0e-4]}
supports: [{point: arm.start, type: clamp}]
loads: [{type: moment, point: arm.end, value: [0, 40, 0], follower: true, profile: {type: ramp, end: 1}}]
analysis: {type: dynamic, duration: 1, step: 0.01, min_step: 1.0e-4}
)");
  const ProcessResult r = run("solve " + model.string() + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("dynamic solve stopped at t = 0.18"));
  EXPECT_THAT(r.output, HasSubstr("beam 'arm' element"));
  EXPECT_THAT(r.output, HasSubstr("use more elements"));
  const auto j = nlohmann::json::parse(read(out / "summary.json"));
  EXPECT_EQ(j["status"], "failed");
  const std::string energy = read(out / "tables" / "energy.csv");
  EXPECT_GT(std::count(energy.begin(), energy.end(), '\n'), 10);  // the frames reached are kept
  EXPECT_TRUE(fs::exists(out / "tables" / "nodes.csv"));
}

TEST(Cli, DynamicsCanStartFromTheStaticEquilibrium) {
  const fs::path dir = temp_dir("initial_static"), out = dir / "out";
  const fs::path model = write(dir, "sag.yaml", R"(beams:
  - name: rod
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 8
    section: {EA: 1.0e6, GA2: 1.0e6, GA3: 1.0e6, GJ: 1.0, EI2: 1.0, EI3: 1.0, mass_per_length: 0.1,
              rotary_inertia: [1.0e-4, 1.0e-4, 1.0e-4]}
supports: [{point: rod.start, type: clamp}]
loads: [{type: gravity, value: [0, 0, -9.81]}]
analysis: {type: dynamic, duration: 0.1, step: 0.01, initial_state: static}
outputs: {points: [rod.end]}
)");
  const ProcessResult r = run("solve " + model.string() + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream points(read(out / "tables" / "points.csv"));
  std::string line;
  std::getline(points, line);
  std::vector<double> z;
  while (std::getline(points, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    z.push_back(std::stod(f[5]));
  }
  ASSERT_EQ(z.size(), 11u);
  EXPECT_LT(z[0], -0.1);  // frame 0 is already the sagged equilibrium
  for (double zi : z) EXPECT_NEAR(zi, z[0], 1e-8);
  const ProcessResult bad = run("validate " + write(dir, "bad.yaml", R"(beams:
  - {name: rod, start: [0, 0, 0], end: [1, 0, 0], elements: 2, section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}}
analysis: {type: dynamic, duration: 0.1, step: 0.01, initial_state: statik}
)").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("did you mean 'static'?"));
}

// Size limits (cli/run_size_check.hpp, docs/limits.md): a model that would need far more memory than any machine
// has, or frames by the hundred billion, is refused at its line before anything is allocated or written;
// --allow-large lifts the frame limit; a long run reports its expected output before it starts.
TEST(Cli, RunsPastTheSizeLimitsAreRefusedBeforeAnythingIsAllocated) {
  const fs::path d = temp_dir("size_limits");
  std::string huge_model = kGood;
  huge_model.replace(huge_model.find("elements: 4"), 11, "elements: 10000000");
  const ProcessResult big = run("validate " + write(d, "big.yaml", huge_model).string());
  EXPECT_EQ(big.exit_code, 2) << big.output;
  EXPECT_THAT(big.output, HasSubstr("big.yaml:5:15: error: the model has 10,000,000 beam elements, which would need "
                                    "about 300 GB of memory"));
  EXPECT_THAT(big.output, HasSubstr("--allow-large runs it anyway"));

  const std::string dynamic = std::string(kGood) + R"(analysis:
  type: dynamic
  duration: 1.0e9
  step: 0.01
)";
  std::string with_mass = dynamic;
  with_mass.replace(with_mass.find("EI3: 1.0}"), 9,
                    "EI3: 1.0, mass_per_length: 1, rotary_inertia: [1e-3, 1e-3, 1e-3]}");
  const fs::path long_run = write(d, "long.yaml", with_mass);
  const ProcessResult frames = run("solve " + long_run.string() + " -o " + (d / "out").string());
  EXPECT_EQ(frames.exit_code, 2) << frames.output;
  EXPECT_THAT(frames.output, HasSubstr("long.yaml:12:3: error: the analysis stores 100,000,000,001 frames (about "));
  EXPECT_THAT(frames.output, HasSubstr("raise output_interval or shorten the duration"));
  EXPECT_FALSE(fs::exists(d / "out")) << "nothing is written for a refused run";
  EXPECT_EQ(run("validate --allow-large " + long_run.string()).exit_code, 0);

  std::string report = with_mass;
  report.replace(report.find("duration: 1.0e9"), 15, "duration: 12");
  const ProcessResult reported =
      run("solve " + write(d, "reported.yaml", report).string() + " -o " + (d / "reported").string());
  EXPECT_EQ(reported.exit_code, 0) << reported.output;
  EXPECT_THAT(reported.output, HasSubstr("rodforge: this run stores 1201 frames, about "));
}

// A model or project file larger than 16 MB is refused before yaml-cpp spends minutes and gigabytes on it.
TEST(Cli, AnInputFileLargerThanTheLimitIsRefusedUnread) {
  const fs::path d = temp_dir("huge_input");
  const fs::path f = d / "huge.yaml";
  {
    std::ofstream out(f);
    out << kGood;
    const std::string comment = "# " + std::string(98, 'x') + "\n";
    for (int k = 0; k < 170000; ++k) out << comment;
  }
  for (const std::string& command : {"validate ", "solve ", "run "}) {
    const ProcessResult r = run(command + f.string() + (command == "validate " ? "" : " -o " + (d / "o").string()));
    EXPECT_EQ(r.exit_code, 2) << command << r.output;
    EXPECT_THAT(r.output, HasSubstr(f.string() + ": error: the file is 17 MB; a model or project file is at most "
                                                 "16 MB"));
  }
  EXPECT_EQ(run("validate --allow-large " + f.string()).exit_code, 0);
}

// A symbolic link that leads back to itself is named as such by every command, not as a missing file.
TEST(Cli, ALoopOfSymbolicLinksIsNamed) {
  const fs::path d = temp_dir("link_loop");
  fs::create_symlink(d / "loop.yaml", d / "loop.yaml");
  const std::string loop = (d / "loop.yaml").string();
  for (const std::string& args : {"validate " + loop, "solve " + loop + " -o " + (d / "o").string(),
                                  "run " + loop + " -o " + (d / "o").string(), "inspect " + loop}) {
    const ProcessResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args << r.output;
    EXPECT_THAT(r.output, HasSubstr("a symbolic link that leads back to itself (a loop of links)")) << args;
  }
}

// `run` of a model file: --set changes its numbers by path, the built model keeps naming the files the model
// refers to (relative paths rebased from OUT/model/), and --reuse hashes those files too.
TEST(Cli, RunOfAModelFileSetsValuesByPathAndKeepsItsFileReferences) {
  const fs::path d = temp_dir("run_model");
  fs::create_directories(d / "in");
  write(d / "in", "push.csv", "t,value\n0,0\n0.1,1\n");
  std::string text = kGood;
  text.replace(text.find("value: [0, 0, -0.1]"), 19, "value: [0, 0, -0.1], profile: {type: table, file: push.csv}");
  write(d / "in", "model.yaml",
        text + "analysis: {type: dynamic, duration: 0.1, step: 0.01}\noutputs: {points: [arm.end]}\n");
  const std::string cmd = "run " + (d / "in" / "model.yaml").string() + " -o " + (d / "out").string() +
                          " --outputs csv --reuse --set loads.0.value.2=-0.25 --set beams.arm.section.EI2=2";
  const ProcessResult first = run(cmd);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string built = read(d / "out" / "model" / "model.yaml");
  EXPECT_THAT(built, HasSubstr("value: [0, 0, -0.25]"));
  EXPECT_THAT(built, HasSubstr("EI2: 2,"));
  EXPECT_THAT(built, HasSubstr("file: \"../../in/push.csv\""));
  const nlohmann::json inputs = nlohmann::json::parse(read(d / "out" / "model" / "inputs.json"));
  EXPECT_TRUE(inputs["files"].contains(fs::weakly_canonical(d / "in" / "push.csv").string())) << inputs.dump(1);

  const ProcessResult again = run(cmd);
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("its inputs unchanged"));
  write(d / "in", "push.csv", "t,value\n0,0\n0.1,2\n");
  const ProcessResult changed = run(cmd);
  EXPECT_EQ(changed.exit_code, 0) << changed.output;
  EXPECT_THAT(changed.output, Not(HasSubstr("kept")));

  const ProcessResult bad = run("run " + (d / "in" / "model.yaml").string() + " -o " + (d / "bad").string() +
                                " --set beams.arm.section.EI=2");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("--set beams.arm.section.EI: 'beams.arm.section' has no 'EI' (did you mean "
                                    "'EI2'?)"));
  EXPECT_FALSE(fs::exists(d / "bad" / "model"));
}
