// tests/study/evaluate_criteria_test.cpp — criteria taken from a run's files (study/evaluate_criteria.cpp)
// on a run folder written here with known values: each reduction, the derived quantities (a rotation angle
// from quaternions, norms, the energy drift), expressions with the base's parameters, margins and pass/fail,
// and outputs a run does not have; then results.csv and junit.xml (study/study_results.cpp).
#include "study/evaluate_criteria.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include "common/format_number.hpp"
#include "study/study_results.hpp"
#include "tests/test_utils/process.hpp"

namespace {

namespace fs = std::filesystem;
using rf::study::Measure;
using ::testing::HasSubstr;

// A run folder: a point turning about z by 0, 0.3 and 1.2 rad (and moving), a beam of two elements, a
// reaction and energies whose total drifts by 0.002 against a largest term of 4.
fs::path write_run(const std::string& name) {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_evaluate_criteria_test", name);
  fs::create_directories(dir / "tables");
  std::ofstream(dir / "summary.json") << R"({"status": "converged", "steps": 2, "newton_iterations": 9,
    "load_factor": 1.0, "model": {"hash": "fnv1a64:0123456789abcdef"}})";
  std::ofstream points(dir / "tables" / "points.csv");
  points << std::setprecision(17);
  points << "step,time,point,x,y,z,ux,uy,uz,qw,qx,qy,qz\n";
  const double angles[] = {0.0, 0.3, 1.2};
  for (int k = 0; k < 3; ++k) {
    // The reference orientation is itself turned (about x by 0.5 rad): the angle is measured from it.
    const double a = angles[k] / 2, b = 0.25;
    // q = qz(angle) * qx(0.5): w, x, y, z
    const double qw = std::cos(a) * std::cos(b), qx = std::cos(a) * std::sin(b), qy = std::sin(a) * std::sin(b),
                 qz = std::sin(a) * std::cos(b);
    points << k << "," << k * 0.5 << ",tip,1,0,0," << 0.3 * k << "," << 0.4 * k << "," << -0.1 * k * k << "," << qw
           << "," << qx << "," << qy << "," << qz << "\n";
    points << k << "," << k * 0.5 << ",other,0,0,0,9,9,9,1,0,0,0\n";
  }
  std::ofstream elements(dir / "tables" / "elements.csv");
  elements
      << "step,time,beam,element,axial_strain,shear_strain_y,shear_strain_z,twist,curvature_y,curvature_z,N,V_y,V_z,"
         "T,M_y,M_z\n";
  const double strain[3][2] = {{0, 0}, {0.01, -0.03}, {0.02, 0.015}};
  for (int k = 0; k < 3; ++k)
    for (int e = 0; e < 2; ++e)
      elements << k << "," << k << ",arm," << e << "," << strain[k][e] << ",0,0,0,0,0,0,0,0,0,0,0\n";
  std::ofstream reactions(dir / "tables" / "reactions.csv");
  reactions << "step,time,point,node,Fx,Fy,Fz,Mx,My,Mz\n2,1,arm.start,arm.0,3,4,0,0,0,-2\n";
  std::ofstream energy(dir / "tables" / "energy.csv");
  energy << "step,time,kinetic,elastic,gravitational,external_work,actuation_work,dissipated,total\n"
            "0,0,0,1,-2,0,0,0,-1\n1,0.1,4,0.5,-3,0,0,0.5,-0.998\n2,0.2,1,1,-2.5,0,0,0.5,-1.001\n";
  return dir;
}

double measured(const fs::path& dir, Measure m) {
  std::string error;
  const auto v = rf::study::measure_run(m, dir, error);
  EXPECT_TRUE(v) << error;
  return v.value_or(std::nan(""));
}

Measure point(const std::string& q, const std::string& of) { return {Measure::Item::Point, "tip", {}, q, of}; }

TEST(EvaluateCriteria, PointMeasuresReduceOverTheFrames) {
  const fs::path dir = write_run("points");
  EXPECT_DOUBLE_EQ(measured(dir, point("ux", "final")), 0.6);
  EXPECT_DOUBLE_EQ(measured(dir, point("uz", "min")), -0.4);
  EXPECT_DOUBLE_EQ(measured(dir, point("uz", "max")), 0.0);
  EXPECT_DOUBLE_EQ(measured(dir, point("uz", "max_abs")), 0.4);
  // |u| at the last frame: (0.6, 0.8, -0.4)
  EXPECT_NEAR(measured(dir, point("displacement", "final")), std::sqrt(0.36 + 0.64 + 0.16), 1e-15);
  // The turn from the first orientation, whatever that one is: 1.2 rad about z, to round-off.
  EXPECT_NEAR(measured(dir, point("rotation_angle", "final")), 1.2, 1e-14);
  EXPECT_NEAR(measured(dir, point("rotation_angle", "max")), 1.2, 1e-14);
  EXPECT_NEAR(measured(dir, point("rotation_angle", "min")), 0.0, 1e-15);
}

TEST(EvaluateCriteria, BeamMeasuresReduceOverElementsTooOrTakeOne) {
  const fs::path dir = write_run("beam");
  const Measure strain{Measure::Item::Beam, "arm", {}, "axial_strain", "max_abs"};
  EXPECT_DOUBLE_EQ(measured(dir, strain), 0.03);
  Measure final_strain = strain;
  final_strain.of = "final";  // the last frame's value of largest magnitude: element 0's 0.02
  EXPECT_DOUBLE_EQ(measured(dir, final_strain), 0.02);
  Measure one = strain;
  one.element = 1;
  one.of = "min";
  EXPECT_DOUBLE_EQ(measured(dir, one), -0.03);
  one.of = "final";
  EXPECT_DOUBLE_EQ(measured(dir, one), 0.015);
}

TEST(EvaluateCriteria, ReactionsSummaryAndEnergy) {
  const fs::path dir = write_run("summary");
  EXPECT_DOUBLE_EQ(measured(dir, {Measure::Item::Reaction, "arm.start", {}, "force", "final"}), 5.0);
  EXPECT_DOUBLE_EQ(measured(dir, {Measure::Item::Reaction, "arm.start", {}, "Mz", "min"}), -2.0);
  EXPECT_DOUBLE_EQ(measured(dir, {Measure::Item::Summary, "", {}, "converged", "final"}), 1.0);
  EXPECT_DOUBLE_EQ(measured(dir, {Measure::Item::Summary, "", {}, "newton_iterations", "final"}), 9.0);
  // Largest |total - total_0| = 0.002, largest term |kinetic| = 4.
  EXPECT_NEAR(measured(dir, {Measure::Item::Summary, "", {}, "energy_error", "final"}), 0.002 / 4, 1e-15);
}

TEST(EvaluateCriteria, AnOutputTheRunDoesNotHaveIsNamedWithWhatItHas) {
  const fs::path dir = write_run("missing");
  std::string error;
  EXPECT_FALSE(rf::study::measure_run({Measure::Item::Point, "tipp", {}, "ux", "max"}, dir, error));
  EXPECT_THAT(error, HasSubstr("point 'tipp' is not in points.csv (it has: other, tip)"));
  EXPECT_FALSE(rf::study::measure_run({Measure::Item::Joint, "j1", {}, "q", "max"}, dir, error));
  EXPECT_THAT(error, HasSubstr("the run has no joints.csv"));
  EXPECT_FALSE(rf::study::measure_run({Measure::Item::Point, "tip", {}, "vx", "max"}, dir, error));
  EXPECT_THAT(error, HasSubstr("points.csv has no column 'vx'"));
}

// A modal analysis's table: one row per mode, no steps; rigid modes first at 0 Hz.
TEST(EvaluateCriteria, AModeIsItsRowOfModesCsv) {
  const fs::path dir = write_run("modes");
  std::ofstream(dir / "tables" / "modes.csv")
      << "mode,kind,frequency,angular_frequency,growth_rate,eigenvalue,damping_ratio,damped_frequency,"
         "damped_angular_frequency,natural_angular_frequency,overdamped,modal_mass,modal_inertia,participation_x,"
         "participation_y,participation_z,participation_rx,participation_ry,participation_rz,effective_mass_x,"
         "effective_mass_y,effective_mass_z,effective_mass_rx,effective_mass_ry,effective_mass_rz\n"
         "1,rigid,0,0,0,1e-14,0,0,0,0,0,1,0,1,0,0,0,0,0,1,0,0,0,0,0\n"
         "2,regular,3.5,21.99114857512855,0,483.6106,0.05,3.4956,21.96364,21.99114857512855,0,0.25,0,0,0.5,0,0,0,0,0,"
         "0.25,0,0,0,0\n";
  EXPECT_DOUBLE_EQ(measured(dir, {Measure::Item::Mode, "2", {}, "frequency", "final"}), 3.5);
  EXPECT_DOUBLE_EQ(measured(dir, {Measure::Item::Mode, "2", {}, "effective_mass_y", "max"}), 0.25);
  EXPECT_DOUBLE_EQ(measured(dir, {Measure::Item::Mode, "1", {}, "frequency", "min"}), 0.0);
  EXPECT_DOUBLE_EQ(measured(dir, {Measure::Item::Mode, "2", {}, "damping_ratio", "final"}), 0.05);
  EXPECT_DOUBLE_EQ(measured(dir, {Measure::Item::Mode, "2", {}, "damped_frequency", "final"}), 3.4956);
  std::string error;
  EXPECT_FALSE(rf::study::measure_run({Measure::Item::Mode, "3", {}, "frequency", "final"}, dir, error));
  EXPECT_THAT(error, HasSubstr("mode 3 is not in modes.csv: the analysis found 2 modes"));
  fs::remove(dir / "tables" / "modes.csv");
  EXPECT_FALSE(rf::study::measure_run({Measure::Item::Mode, "1", {}, "frequency", "final"}, dir, error));
  EXPECT_THAT(error, HasSubstr("the run has no modes.csv (a modal analysis writes it"));
}

rf::study::StudySpec spec_with_criteria(const fs::path& dir) {
  std::ofstream(dir / "base.yaml") << "parameters: {k: 2, twice_k: \"${2 * k}\"}\n";
  rf::DiagnosticSink sink;
  rf::study::StudySpec s = rf::study::read_study_text(R"(title: "A study, with a comma & an ampersand"
base: base.yaml
designs: {table: [{k: 3}, {k: 5}]}
criteria:
  - {name: turn, point: tip, quantity: rotation_angle, of: final, min: 1.0}
  - {name: strain, beam: arm, quantity: axial_strain, of: max_abs, max: 0.025}
  - {name: per_k, expression: "turn / twice_k", min: 0.1, max: 0.3}
  - {name: absent, joint: j1, quantity: q, of: final}
  - {name: uses_absent, expression: "absent + 1"}
)",
                                                      (dir / "study.yaml").string(), sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  return s;
}

TEST(EvaluateCriteria, MarginsPassFailAndExpressionsOfTheBaseParameters) {
  const fs::path dir = write_run("margins");
  const rf::study::StudySpec s = spec_with_criteria(dir);
  const rf::study::DesignEvaluation e = rf::study::evaluate_criteria(s, s.designs[0], dir);
  ASSERT_EQ(e.criteria.size(), 5u);
  EXPECT_NEAR(*e.criteria[0].margin, 0.2, 1e-14);  // 1.2 - 1.0
  EXPECT_TRUE(e.criteria[0].passed);
  EXPECT_NEAR(*e.criteria[1].margin, -0.005, 1e-15);  // 0.025 - 0.03
  EXPECT_FALSE(e.criteria[1].passed);
  // twice_k follows the design's k = 3 through the base's own expression: 1.2 / 6, margin min(0.1, 0.1).
  EXPECT_NEAR(*e.criteria[2].value, 0.2, 1e-14);
  EXPECT_NEAR(*e.criteria[2].margin, 0.1, 1e-14);
  EXPECT_FALSE(e.criteria[3].value);
  EXPECT_THAT(e.criteria[4].error, HasSubstr("needs 'absent', which could not be taken"));
  EXPECT_FALSE(e.all_taken);
  EXPECT_THAT(e.message, HasSubstr("strain = 0.03 misses max 0.025"));
  EXPECT_NEAR(rf::study::evaluate_criteria(s, s.designs[1], dir).criteria[2].value.value_or(0), 1.2 / 10, 1e-14);
}

TEST(StudyResults, CsvAndJUnitHoldEveryDesignAndCriterion) {
  const fs::path dir = write_run("results");
  const rf::study::StudySpec s = spec_with_criteria(dir);
  std::vector<rf::study::DesignOutcome> outcomes(2);
  outcomes[0].status = "error";
  outcomes[0].evaluation = rf::study::evaluate_criteria(s, s.designs[0], dir);
  outcomes[0].message = "absent: \"j1\", not there";
  outcomes[0].wall_seconds = 0.5;
  outcomes[0].model_hash = "fnv1a64:0123456789abcdef";
  // outcomes[1] was not run (an interrupted study)
  const std::string csv = rf::study::results_csv(s, outcomes);
  EXPECT_THAT(csv, HasSubstr("design,k,turn,turn_margin,strain,strain_margin,per_k,per_k_margin,absent,absent_margin,"
                             "uses_absent,uses_absent_margin,passed,status,wall_seconds,model_hash,message\n"));
  const std::string strain_margin = rf::format_number(0.025 - 0.03);  // as results.csv writes it: exactly
  EXPECT_THAT(csv, HasSubstr(",0.03," + strain_margin + ","));
  EXPECT_THAT(csv, HasSubstr(",,error,0.5,fnv1a64:0123456789abcdef,\"absent: \"\"j1\"\", not there\"\n"));
  EXPECT_THAT(csv, HasSubstr("d002,5,,,,,,,,,,,,not_run,,,\n"));

  const std::string xml = rf::study::junit_xml(s, outcomes);
  EXPECT_THAT(xml, HasSubstr("<testsuites name=\"A study, with a comma &amp; an ampersand\" tests=\"2\" failures=\"0\" "
                             "errors=\"1\" skipped=\"1\">"));
  EXPECT_THAT(xml, HasSubstr("<property name=\"k\" value=\"3\"/>"));
  EXPECT_THAT(xml, HasSubstr("<error type=\"error\" message=\"absent: &quot;j1&quot;, not there\"/>"));

  outcomes[0].status = "failed";
  const std::string failed = rf::study::junit_xml(s, outcomes);
  EXPECT_THAT(failed, HasSubstr("<testcase name=\"turn\" classname=\"study.d001\"></testcase>"));
  EXPECT_THAT(failed, HasSubstr("tests=\"6\" failures=\"1\" errors=\"2\" skipped=\"1\""));
  EXPECT_THAT(failed, HasSubstr("<testcase name=\"strain\" classname=\"study.d001\"><failure message=\"strain = 0.03, "
                                "margin " +
                                strain_margin + "\"/></testcase>"));
}

}  // namespace
