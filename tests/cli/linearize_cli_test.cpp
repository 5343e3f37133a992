// tests/cli/linearize_cli_test.cpp — `rodforge solve` of a linearize analysis end to end: the Matrix Market files of
// linear/ parsed back, linear/index.json and summary.json's "linear", against the closed form of the rigid pendulum
// on a sprung, damped hinge (samples/benchmarks/pendulum_linearize.yaml).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/test_utils/paths.hpp"
#include "tests/test_utils/process.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

fs::path linearize_temp_dir(const std::string& name) {
  return rf::test::fresh_temp_dir("rodforge_linearize_cli_test", name);
}

// A Matrix Market "coordinate real general" file, dense; fails the test on a malformed one.
Eigen::MatrixXd read_mtx(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "%%MatrixMarket matrix coordinate real general") << path;
  while (std::getline(in, line) && !line.empty() && line[0] == '%') {
  }
  std::istringstream size(line);
  long rows = -1, cols = -1, nnz = -1;
  size >> rows >> cols >> nnz;
  EXPECT_GE(nnz, 0) << path;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows, cols);
  long read = 0, i, j;
  double v;
  while (in >> i >> j >> v) {
    EXPECT_TRUE(i >= 1 && i <= rows && j >= 1 && j <= cols) << path;
    A(i - 1, j - 1) = v;
    ++read;
  }
  EXPECT_EQ(read, nnz) << path;
  return A;
}

nlohmann::json read_linear_json(const fs::path& path) { return nlohmann::json::parse(rf::test::read_text(path)); }

}  // namespace

TEST(LinearizeCli, PendulumSampleGivesTheDampedOscillatorsMatrices) {
  // J q'' + c q' + (k + m g d) q = tau with J = 0.52 kg m^2, c = 0.2 N m s/rad, k + m g d = 12.81 N m/rad (the
  // sample's header): A = [0 1; -K/J -c/J] whatever the scale of the generalised coordinate z (the bob's rotation and
  // its swing, normalised), and the transfer function C (sI - A)^-1 B from the torque to q is 1 / (J s^2 + c s + K),
  // so C B = 1 / J and -C A^-1 B = 1 / K.
  const fs::path out = linearize_temp_dir("pendulum");
  const std::string sample = rf::test::source_path("samples/benchmarks/pendulum_linearize.yaml").string();
  const rf::test::ProcessResult r = rf::test::run_rodforge("solve " + sample + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("linear model about the static equilibrium: 1 generalised coordinates, 2 inputs, "
                                  "5 output rows"));
  const fs::path dir = out / "linear";
  const double J = 0.52, c = 0.2, K = 3.0 + 2.0 * 9.81 * 0.5;
  const Eigen::MatrixXd A = read_mtx(dir / "A.mtx"), B = read_mtx(dir / "B.mtx"), C = read_mtx(dir / "C.mtx"),
                        D = read_mtx(dir / "D.mtx");
  ASSERT_EQ(A.rows(), 2);
  ASSERT_EQ(A.cols(), 2);
  ASSERT_EQ(B.cols(), 2);
  ASSERT_EQ(C.rows(), 5);
  ASSERT_EQ(C.cols(), 2);
  EXPECT_EQ(D.rows(), 5);
  EXPECT_EQ(D.cols(), 2);
  EXPECT_EQ(D.cwiseAbs().sum(), 0.0);
  EXPECT_EQ(A(0, 0), 0.0);
  EXPECT_EQ(A(0, 1), 1.0);
  EXPECT_NEAR(A(1, 0) / (-K / J), 1.0, 1e-12);
  EXPECT_NEAR(A(1, 1) / (-c / J), 1.0, 1e-12);
  // Rows 3 and 4 are the hinge's q and q_dot.
  EXPECT_NEAR(C.row(3).dot(B.col(0)), 0.0, 1e-15);      // q: no feedthrough of the torque to the angle
  EXPECT_NEAR(C.row(4).dot(B.col(0)) * J, 1.0, 1e-12);  // q_dot' = tau / J at first
  EXPECT_NEAR(-C.row(3).dot(A.partialPivLu().solve(B.col(0))) * K, 1.0, 1e-12);
  // The second-order form: M_r, Dmp, K_r (1 x 1) in the same ratios, and B_u, C_z, C_v.
  const Eigen::MatrixXd M = read_mtx(dir / "M.mtx"), Dmp = read_mtx(dir / "Dmp.mtx"), Kr = read_mtx(dir / "K.mtx");
  EXPECT_NEAR(Kr(0, 0) / M(0, 0) / (K / J), 1.0, 1e-12);
  EXPECT_NEAR(Dmp(0, 0) / M(0, 0) / (c / J), 1.0, 1e-12);
  const Eigen::MatrixXd Bu = read_mtx(dir / "Bu.mtx"), Cz = read_mtx(dir / "Cz.mtx"), Cv = read_mtx(dir / "Cv.mtx");
  EXPECT_NEAR(Cz(3, 0) * Bu(0, 0) / M(0, 0) * J, 1.0, 1e-12);
  EXPECT_NEAR(Cv(4, 0), Cz(3, 0), 1e-15);
  // The gravity multiplier exerts no moment about the hanging equilibrium: its column is zero.
  EXPECT_NEAR(B(1, 1), 0.0, 1e-12);
  // index.json names the states, inputs and output rows with units.
  const nlohmann::json index = read_linear_json(dir / "index.json");
  EXPECT_EQ(index["about"], "static");
  EXPECT_EQ(index["n_dof"], 1);
  EXPECT_EQ(index["first_order"], true);
  ASSERT_EQ(index["states"].size(), 2u);
  EXPECT_EQ(index["states"][0]["name"], "z_0");
  EXPECT_EQ(index["states"][0]["dominant_node"], "bob");
  EXPECT_EQ(index["states"][0]["dominant_dof"], "rotation y");  // 1 against 0.5 m of swing
  EXPECT_NEAR(index["states"][0]["dominant_share"].get<double>(), 1.0 / 1.25, 1e-12);
  EXPECT_EQ(index["states"][1]["name"], "z_0_dot");
  ASSERT_EQ(index["inputs"].size(), 2u);
  EXPECT_EQ(index["inputs"][0]["name"], "joint hinge");
  EXPECT_EQ(index["inputs"][0]["unit"], "N m");
  EXPECT_EQ(index["inputs"][1]["name"], "load 0");
  EXPECT_EQ(index["inputs"][1]["kind"], "load_multiplier");
  ASSERT_EQ(index["outputs"].size(), 5u);
  EXPECT_EQ(index["outputs"][0]["name"], "point bob position x");
  EXPECT_EQ(index["outputs"][0]["unit"], "m");
  EXPECT_EQ(index["outputs"][3]["name"], "joint hinge q");
  EXPECT_EQ(index["outputs"][4]["unit"], "rad/s");
  for (const char* f : {"A.mtx", "B.mtx", "C.mtx", "D.mtx", "M.mtx", "Dmp.mtx", "K.mtx", "Bu.mtx", "Cz.mtx", "Cv.mtx"})
    EXPECT_TRUE(index["files"].contains(f)) << f;
  // summary.json: the eigenvalues -zeta omega_n +- i omega_n sqrt(1 - zeta^2) = -0.192308 +- 4.959600 i.
  const nlohmann::json summary = read_linear_json(out / "summary.json");
  EXPECT_EQ(summary["analysis"], "linearize");
  EXPECT_EQ(summary["status"], "converged");
  const nlohmann::json& lin = summary["linear"];
  EXPECT_EQ(lin["stability"], "asymptotically stable");
  ASSERT_EQ(lin["eigenvalues"].size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(lin["eigenvalues"][k]["real"].get<double>(), -c / (2 * J), 1e-12);
    EXPECT_NEAR(std::abs(lin["eigenvalues"][k]["imag"].get<double>()), std::sqrt(K / J - c * c / (4 * J * J)), 1e-12);
  }
  EXPECT_NEAR(std::abs(lin["eigenvalues"][0]["imag"].get<double>()), 4.959600098404575, 1e-9);
}
