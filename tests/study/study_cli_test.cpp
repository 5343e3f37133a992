// tests/study/study_cli_test.cpp — `rodforge study` end to end with real worker processes: the sample study's
// criteria against the designs' own tables and against the statics of a pure follower moment, a rerun that
// keeps what is there, a design that hangs stopped at its timeout, an interrupted study taken up again, and
// the exit codes of bad study files and folders.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

#include "tests/study/swinging_finger.hpp"
#include "tests/test_utils/background.hpp"
#include "tests/test_utils/process.hpp"
#include "tests/test_utils/tools.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using Rows = std::vector<std::map<std::string, std::string>>;

/// results.csv as Python's csv module reads it (quoted cells and all): the reader a user's script has.
Rows read_results(const fs::path& csv) {
  const auto r = rf::test::run_command(rf::test::kPython +
                                       " -c 'import csv,sys\nfor row in csv.DictReader(open(sys.argv[1])):\n"
                                       "  print(\"\\x1f\".join(k + \"=\" + v for k, v in row.items()))' " +
                                       csv.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  Rows rows;
  std::stringstream lines(r.output);
  std::string line;
  while (std::getline(lines, line)) {
    std::map<std::string, std::string> row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, '\x1f')) row[cell.substr(0, cell.find('='))] = cell.substr(cell.find('=') + 1);
    rows.push_back(row);
  }
  return rows;
}

double num(const std::map<std::string, std::string>& row, const std::string& key) { return std::stod(row.at(key)); }

/// The tip's turn from its first to its last row in a design's points.csv, computed here with Eigen.
double tip_turn(const fs::path& points) {
  const Rows rows = rf::test::read_csv(points);
  const auto q = [](const std::map<std::string, std::string>& r) {
    return Eigen::Quaterniond(std::stod(r.at("qw")), std::stod(r.at("qx")), std::stod(r.at("qy")),
                              std::stod(r.at("qz")));
  };
  return q(rows.front()).angularDistance(q(rows.back()));
}

double peak_axial_strain(const fs::path& elements) {
  double peak = 0.0;
  for (const auto& r : rf::test::read_csv(elements)) peak = std::max(peak, std::abs(std::stod(r.at("axial_strain"))));
  return peak;
}

double largest(const fs::path& table, const std::string& column) {
  double peak = -INFINITY;
  for (const auto& r : rf::test::read_csv(table)) peak = std::max(peak, std::stod(r.at(column)));
  return peak;
}

TEST(StudyCli, SoftFingerStudyEvaluatesEveryDesignFromItsOwnResults) {
  const fs::path out = rf::test::fresh_temp_dir("rodforge_study_cli_test", "finger");
  const std::string study = rf::test::source_path("samples/studies/soft_finger_study.yaml").string();
  const auto r = rf::test::run_rodforge("study " + study + " -o " + out.string() + " -j 2");
  EXPECT_EQ(r.exit_code, 1) << r.output;  // some designs miss a requirement
  EXPECT_THAT(r.output, HasSubstr("rodforge study: 12 designs in"));
  const Rows rows = read_results(out / "results.csv");
  ASSERT_EQ(rows.size(), 12u);
  int failed = 0;
  std::map<double, std::map<double, double>> turn;  // wall -> pressure -> tip angle
  for (const auto& row : rows) {
    const fs::path run = out / "designs" / row.at("design");
    // The criteria are the runs' own numbers, to the digits results.csv keeps.
    EXPECT_NEAR(num(row, "tip_angle"), tip_turn(run / "tables" / "points.csv"), 1e-14) << row.at("design");
    EXPECT_EQ(num(row, "peak_strain"), peak_axial_strain(run / "tables" / "elements.csv")) << row.at("design");
    EXPECT_NEAR(num(row, "bending_per_strain"), num(row, "tip_angle") / num(row, "peak_strain"), 1e-12);
    // The wall's outermost fibre strains more than the axis: by its distance from it times the curvature.
    EXPECT_EQ(num(row, "wall_strain"), largest(run / "tables" / "elements.csv", "fibre_strain_max"));
    EXPECT_GT(num(row, "wall_strain"), num(row, "peak_strain"));
    EXPECT_EQ(num(row, "tip_angle_margin"), num(row, "tip_angle") - 0.4);
    EXPECT_EQ(num(row, "peak_strain_margin"), 0.04 - num(row, "peak_strain"));
    EXPECT_EQ(row.at("tip_drop_margin"), "");  // no requirement
    const bool passes = num(row, "tip_angle_margin") >= 0 && num(row, "peak_strain_margin") >= 0 &&
                        num(row, "wall_strain_margin") >= 0 && num(row, "bending_per_strain_margin") >= 0 &&
                        num(row, "converged") == 1;
    EXPECT_EQ(row.at("status"), passes ? "passed" : "failed") << row.at("design") << ": " << row.at("message");
    EXPECT_EQ(row.at("passed"), passes ? "1" : "0");
    failed += passes ? 0 : 1;
    EXPECT_EQ(row.at("model_hash").rfind("fnv1a64:", 0), 0u);
    turn[num(row, "wall")][num(row, "pressure")] = num(row, "tip_angle");
  }
  EXPECT_GT(failed, 0);
  EXPECT_LT(failed, 12);
  // A pressure chamber's follower moment bends the beam to a uniform curvature pAe/EI (Timoshenko's pure
  // bending, exact for the geometrically exact beam): the tip's turn is proportional to the pressure.
  for (const auto& [wall, by_pressure] : turn)
    for (const auto& [pressure, angle] : by_pressure)
      EXPECT_NEAR(angle / by_pressure.at(20e3), pressure / 20e3, 1e-9) << "wall " << wall;
  // Thinner walls: a larger chamber further out and a softer section bend further.
  EXPECT_GT(turn[1.5][80e3], turn[2][80e3]);
  EXPECT_GT(turn[2][80e3], turn[2.5][80e3]);

  // junit.xml: well-formed XML, one case per design and criterion, a failure per missed requirement.
  const auto xml = rf::test::run_command(rf::test::kPython +
                                         " -c 'import sys, xml.etree.ElementTree as E\n"
                                         "r = E.parse(sys.argv[1]).getroot()\n"
                                         "print(r.get(\"tests\"), len(r.findall(\"testsuite\")), "
                                         "len(r.findall(\".//failure\")))' " +
                                         (out / "junit.xml").string());
  int missed = 0;
  for (const auto& row : rows)
    for (const char* c : {"tip_angle", "peak_strain", "wall_strain", "converged", "bending_per_strain"})
      missed += num(row, std::string(c) + "_margin") < 0 ? 1 : 0;
  EXPECT_EQ(xml.output, "84 12 " + std::to_string(missed) + "\n");  // 12 designs x 7 criteria

  // Again: every design's results are of the same model, so none is solved again and the table is the same.
  const std::string first_table = rf::test::read_text(out / "results.csv");
  const auto again = rf::test::run_rodforge("study " + study + " -o " + out.string() + " -j 2");
  EXPECT_EQ(again.exit_code, 1) << again.output;
  EXPECT_THAT(again.output, HasSubstr("12 kept from an earlier run"));
  const auto without_times = [](const std::string& table) {
    return std::regex_replace(table, std::regex(",(passed|failed),[0-9.e+-]+,"), ",$1,T,");
  };
  EXPECT_EQ(without_times(rf::test::read_text(out / "results.csv")), without_times(first_table));

  // A design whose results are gone (or were of another model) is solved again, and only that one.
  fs::remove(out / "designs" / "d003" / "summary.json");
  const auto third = rf::test::run_rodforge("study " + study + " -o " + out.string() + " -j 2");
  EXPECT_THAT(third.output, HasSubstr("11 kept from an earlier run"));
  EXPECT_TRUE(fs::exists(out / "designs" / "d003" / "summary.json"));
}

TEST(StudyCli, ADesignThatHangsIsStoppedAtItsTimeoutAndTheOthersRun) {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_study_cli_test", "timeout");
  rf::test::write_swinging_finger(dir);
  std::ofstream(dir / "study.yaml") << "base: swing.yaml\ndesigns:\n  table: [{duration: 0.01}, {duration: 1.0e5}, "
                                       "{duration: 0.02}]\ncriteria:\n  - {name: ok, quantity: converged, of: final, "
                                       "min: 1}\ntimeout: 10\n";
  const auto r =
      rf::test::run_rodforge("study " + (dir / "study.yaml").string() + " -o " + (dir / "out").string() + " -j 2");
  EXPECT_EQ(r.exit_code, 3) << r.output;  // a design could not run to its end
  const Rows rows = read_results(dir / "out" / "results.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].at("status"), "passed");
  EXPECT_EQ(rows[1].at("status"), "timeout");
  EXPECT_THAT(rows[1].at("message"), HasSubstr("stopped after 10 s (timeout)"));
  EXPECT_EQ(rows[2].at("status"), "passed");
  // Stopped with SIGTERM, the design finished its files as an interrupted run does.
  std::ifstream summary(dir / "out" / "designs" / "d002" / "summary.json");
  EXPECT_THAT(std::string(std::istreambuf_iterator<char>(summary), {}), HasSubstr("\"interrupted\""));
}

TEST(StudyCli, AnInterruptedStudyKeepsWhatRanAndTheNextRunTakesUpFromThere) {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_study_cli_test", "interrupt");
  rf::test::write_swinging_finger(dir);
  const auto write_study = [&](const std::string& long_duration) {
    std::ofstream(dir / "study.yaml") << "base: swing.yaml\ndesigns:\n  table: [{duration: 0.01}, {duration: "
                                      << long_duration << "}]\n";
  };
  write_study("1.0e5");
  const fs::path out = dir / "out";
  rf::test::Background study({"study", (dir / "study.yaml").string(), "-o", out.string(), "-j", "1"}, dir / "log.txt");
  ASSERT_TRUE(
      rf::test::eventually([&] { return !study.running() || fs::exists(out / "designs" / "d002" / "log.txt"); }));
  ASSERT_TRUE(rf::test::eventually([&] {
    return !study.running() ||
           rf::test::read_text(out / "designs" / "d002" / "log.txt").find("step") != std::string::npos ||
           fs::exists(out / "designs" / "d002" / "model" / "model.yaml");
  }));
  // One study writes a folder at a time.
  const auto second = rf::test::run_rodforge("study " + (dir / "study.yaml").string() + " -o " + out.string());
  EXPECT_EQ(second.exit_code, 3) << second.output;
  EXPECT_THAT(second.output, HasSubstr("is being written by another rodforge"));
  ASSERT_TRUE(study.running()) << rf::test::read_text(dir / "log.txt");
  ::kill(study.pid(), SIGTERM);
  EXPECT_EQ(study.wait(), 143) << rf::test::read_text(dir / "log.txt");
  Rows rows = read_results(out / "results.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("status"), "passed");
  EXPECT_EQ(rows[1].at("status"), "not_run");
  EXPECT_THAT(rf::test::read_text(dir / "log.txt"), HasSubstr("interrupted by SIGTERM"));

  write_study("0.02");
  const auto resumed = rf::test::run_rodforge("study " + (dir / "study.yaml").string() + " -o " + out.string());
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_THAT(resumed.output, HasSubstr("1 kept from an earlier run"));
  rows = read_results(out / "results.csv");
  EXPECT_EQ(rows[1].at("status"), "passed");
}

TEST(StudyCli, AChangedGeometryFileIsSolvedAgainAndAnUntouchedOneKept) {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_study_cli_test", "changed_geometry");
  std::string project = rf::test::read_text(rf::test::source_path("samples/studies/soft_finger_wall.yaml"));
  const std::string file = "file: finger_wall_${wall}.stl";
  project.replace(project.find(file), file.size(), "file: part.stl");
  std::ofstream(dir / "finger.yaml") << project;
  fs::copy_file(rf::test::source_path("samples/studies/finger_wall_2.stl"), dir / "part.stl");
  std::ofstream(dir / "study.yaml") << "base: finger.yaml\ndesigns: {grid: {pressure: [40e3, 60e3]}}\ncriteria:\n"
                                       "  - {name: tip, point: finger.end, quantity: rotation_angle, of: final}\n";
  const std::string command = "study " + (dir / "study.yaml").string() + " -o " + (dir / "out").string();
  ASSERT_EQ(rf::test::run_rodforge(command).exit_code, 0);
  const Rows first = read_results(dir / "out" / "results.csv");
  fs::last_write_time(dir / "part.stl", fs::file_time_type::clock::now());  // touched, not changed
  const auto touched = rf::test::run_rodforge(command);
  EXPECT_THAT(touched.output, HasSubstr("2 kept from an earlier run"));
  EXPECT_THAT(rf::test::read_text(dir / "out" / "designs" / "d001" / "log.txt"), HasSubstr("its inputs unchanged"));
  // Thicker walls in the same file: both designs are built and solved again, and bend less.
  fs::copy_file(rf::test::source_path("samples/studies/finger_wall_2.5.stl"), dir / "part.stl",
                fs::copy_options::overwrite_existing);
  const auto changed = rf::test::run_rodforge(command);
  EXPECT_EQ(changed.exit_code, 0) << changed.output;
  EXPECT_THAT(changed.output, Not(HasSubstr("kept from an earlier run")));
  const Rows second = read_results(dir / "out" / "results.csv");
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_LT(num(second[i], "tip"), num(first[i], "tip"));
    EXPECT_NE(second[i].at("model_hash"), first[i].at("model_hash"));
  }
}

// A model file as the base: the designs set its numbers by path. A cantilever under a tip moment M bends into an
// arc whose end turns by M L / EI exactly (the helicoidal element holds constant curvature exactly; Simo &
// Vu-Quoc 1986), so each design's criterion is known in closed form.
TEST(StudyCli, AModelFileBaseIsVariedByPathAndEachDesignSolvesItsOwnValues) {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_study_cli_test", "model_base");
  const std::string base = rf::test::source_path("samples/benchmarks/cantilever_rollup.yaml").string();
  std::ofstream(dir / "study.yaml")
      << "base: " << base << "\ndesigns:\n  grid:\n    beams.strip.section.EI2: [1, 2]\n"
      << "    loads.0.value.1: [-1, -2, -3]\ncriteria:\n"
      << "  - {name: tip_angle, point: strip.end, quantity: rotation_angle, of: final}\n"
      << "  - {name: arc_error, expression: \"abs(tip_angle - (-loads.0.value.1) * 1.0 / beams.strip.section.EI2)\", "
      << "max: 1e-9}\n";
  const auto r = rf::test::run_rodforge("study " + (dir / "study.yaml").string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const Rows rows = read_results(dir / "out" / "results.csv");
  ASSERT_EQ(rows.size(), 6u);
  for (const auto& row : rows) {
    const double EI = num(row, "beams.strip.section.EI2"), M = -num(row, "loads.0.value.1");
    EXPECT_NEAR(num(row, "tip_angle"), M * 1.0 / EI, 1e-9) << row.at("design");
    EXPECT_EQ(row.at("status"), "passed");
    // The design's own model holds its values, written where the run reads them.
    const std::string model = rf::test::read_text(dir / "out" / "designs" / row.at("design") / "model" / "model.yaml");
    EXPECT_THAT(model, HasSubstr("EI2: " + row.at("beams.strip.section.EI2") + ","));
    EXPECT_THAT(model, HasSubstr("value: [0, " + row.at("loads.0.value.1") + ", 0]"));
  }
}

// Natural frequencies as criteria, on the modal cantilever: K is proportional to E and M to the density, so the
// frequencies scale exactly as sqrt(E / rho) (the eigenproblem K phi = omega^2 M phi).
TEST(StudyCli, ModalFrequenciesAreCriteriaAndScaleAsTheSquareRootOfStiffnessOverMass) {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_study_cli_test", "modes");
  std::ofstream(dir / "study.yaml")
      << "base: " << rf::test::source_path("samples/benchmarks/cantilever_modes.yaml").string() << "\n"
      << "designs:\n  grid:\n    materials.steel.E: [2.1e11, 8.4e11]\n    materials.steel.density: [7850, 31400]\n"
      << "criteria:\n  - {name: f1, mode: 1, quantity: frequency, of: final, min: 5}\n"
      << "  - {name: f3, mode: 3, quantity: frequency, of: final}\n";
  const auto r = rf::test::run_rodforge("study " + (dir / "study.yaml").string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;  // the heavy, soft design's first mode is below 5 Hz
  const Rows rows = read_results(dir / "out" / "results.csv");
  ASSERT_EQ(rows.size(), 4u);
  const double f1 = num(rows[0], "f1"), f3 = num(rows[0], "f3");  // E 2.1e11, density 7850
  EXPECT_NEAR(f1, 8.3557, 8.3557 * 1e-3);  // Blevins' clamped-free beam, within the discretisation
  for (const auto& row : rows) {
    const double scale = std::sqrt(num(row, "materials.steel.E") / 2.1e11 * 7850 / num(row, "materials.steel.density"));
    EXPECT_NEAR(num(row, "f1"), scale * f1, 1e-12 * scale * f1) << row.at("design");
    EXPECT_NEAR(num(row, "f3"), scale * f3, 1e-12 * scale * f3) << row.at("design");
    EXPECT_EQ(row.at("status"), scale * f1 >= 5 ? "passed" : "failed") << row.at("design");
  }
}

// The sample study of a model file: the soft springs let the rod swing past the requirement.
TEST(StudyCli, ThePendulumSampleStudyFailsTheSoftSpringsOnTheirSwing) {
  const fs::path out = rf::test::fresh_temp_dir("rodforge_study_cli_test", "pendulum");
  const std::string study = rf::test::source_path("samples/studies/pendulum_joint_study.yaml").string();
  const auto r = rf::test::run_rodforge("study " + study + " -o " + out.string() + " -j 2");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const Rows rows = read_results(out / "results.csv");
  ASSERT_EQ(rows.size(), 9u);
  for (const auto& row : rows) {
    const bool soft = num(row, "joints.shoulder.stiffness") == 0.25;
    EXPECT_EQ(row.at("passed"), soft ? "0" : "1") << row.at("design") << ": " << row.at("message");
    EXPECT_GT(num(row, "swing"), soft ? 1.5 : 0.1);
    EXPECT_EQ(num(row, "spring_to_rod"), num(row, "joints.shoulder.stiffness") / num(row, "beams.rod.section.EI2"));
  }
}

TEST(StudyCli, ACriterionOnAnOutputTheRunsDoNotHaveIsAnErrorNamingWhatTheyHave) {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_study_cli_test", "no_output");
  rf::test::write_swinging_finger(dir);
  std::ofstream(dir / "study.yaml") << "base: swing.yaml\ndesigns: {grid: {duration: [0.01]}}\ncriteria:\n"
                                       "  - {name: tip, point: finger.tip, quantity: uz, of: min}\n";
  const auto r = rf::test::run_rodforge("study " + (dir / "study.yaml").string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  const Rows rows = read_results(dir / "out" / "results.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("status"), "error");
  EXPECT_THAT(rows[0].at("message"), HasSubstr("tip: point 'finger.tip' is not in points.csv (it has: finger.end)"));
}

TEST(StudyCli, ABadStudyFileRunsNothingAndAnUnwritableFolderIsNamed) {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_study_cli_test", "bad");
  rf::test::write_swinging_finger(dir);
  std::ofstream(dir / "study.yaml") << "base: swing.yaml\ndesigns: {grid: {duratoin: [1, 2]}}\n";
  const auto bad = rf::test::run_rodforge("study " + (dir / "study.yaml").string() + " -o " + (dir / "out").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("study.yaml:2:18: error: designs: grid: 'duratoin' is not a parameter of the base "
                                    "project (did you mean 'duration'?)"));
  EXPECT_FALSE(fs::exists(dir / "out"));
  const auto validate = rf::test::run_rodforge("validate " + (dir / "study.yaml").string());
  EXPECT_EQ(validate.exit_code, 2);
  EXPECT_THAT(validate.output, HasSubstr("did you mean 'duration'?"));

  std::ofstream(dir / "study.yaml") << "base: swing.yaml\ndesigns: {grid: {duration: [0.01]}}\n";
  std::ofstream(dir / "a_file") << "not a folder\n";
  const auto unwritable =
      rf::test::run_rodforge("study " + (dir / "study.yaml").string() + " -o " + (dir / "a_file").string());
  EXPECT_EQ(unwritable.exit_code, 3) << unwritable.output;
  EXPECT_THAT(unwritable.output, HasSubstr("a_file"));
  EXPECT_EQ(rf::test::run_rodforge("validate " + (dir / "study.yaml").string()).exit_code, 0);
}

}  // namespace
