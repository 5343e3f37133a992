// tests/cli/build_cli_test.cpp — `rodforge build` end to end: a generated rod becomes a beam whose written model
// `rodforge solve` runs and bends as beam theory says; a stocky part in the same file is refused by name
// while the slender one is still written; bad options are input errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "importer/primitive_meshes.hpp"
#include "tests/test_utils/process.hpp"
#include "topology/section_shapes.hpp"
#include "topology/swept_mesh.hpp"

namespace fs = std::filesystem;
using ::testing::ContainsRegex;
using ::testing::HasSubstr;

namespace {

rf::test::ProcessResult run(const std::string& args) {
  return rf::test::run_command(std::string(RODFORGE_EXE) + " " + args);
}

// OBJ with one named object per mesh (each becomes a part).
std::string obj(const std::vector<std::pair<std::string, rf::importer::TriMesh>>& meshes) {
  std::ostringstream s;
  s.precision(17);
  int base = 1;
  for (const auto& [name, m] : meshes) {
    s << "o " << name << "\n";
    for (int i = 0; i < m.n_vertices(); ++i) s << "v " << m.V(i, 0) << " " << m.V(i, 1) << " " << m.V(i, 2) << "\n";
    for (int f = 0; f < m.n_faces(); ++f)
      s << "f " << m.F(f, 0) + base << " " << m.F(f, 1) + base << " " << m.F(f, 2) + base << "\n";
    base += m.n_vertices();
  }
  return s.str();
}

constexpr double kR = 0.005, kL = 0.2, kE = 1.0e6, kNu = 0.45;
constexpr int kAround = 128;

rf::importer::TriMesh rod() {
  return rf::topology::make_swept_tube(rf::topology::straight_path(rf::Vec3::Zero(), rf::Vec3(kL, 0, 0)),
                                       [](double) { return kR; }, [](double) { return 0.0; }, kAround, 20);
}

// Tip deflection of the written cantilever under a small tip force: Timoshenko beam theory,
// P L^3 / (3 E I) + P L / (k G A), with A and I of the 128-gon and Cowper's k for a circle (the shear
// term is 0.2 % of the total).
TEST(BuildCli, RodBecomesACantileverThatBendsAsBeamTheorySays) {
  const fs::path d = rf::test::fresh_temp_dir("rodforge_build_cli_test", "rod");
  std::ofstream(d / "rod.obj") << obj({{"rod", rod()}});
  const auto b = run("build " + (d / "rod.obj").string() + " --material E=1e6,nu=0.45,rho=1100 --stations 21 -o " +
                     (d / "out").string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_THAT(b.output, ContainsRegex("part 'rod': beam of 21 stations, length 0.2 m"));
  const std::string csv = rf::test::read_text(d / "out" / "parts" / "rod" / "stations.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 22);
  EXPECT_THAT(rf::test::read_text(d / "out" / "parts" / "rod" / "outline.svg"), HasSubstr("<svg"));

  const double P = 1e-4;
  std::ofstream(d / "out" / "model.yaml", std::ios::app)
      << "loads:\n  - {type: force, point: rod.end, value: [0, 0, " << -P << "]}\n";
  const auto s = run("solve " + (d / "out" / "model.yaml").string() + " -q -o " + (d / "res").string());
  ASSERT_EQ(s.exit_code, 0) << s.output;
  const auto j = nlohmann::json::parse(rf::test::read_text(d / "res" / "summary.json"));
  const auto& end = j["points"]["rod.end"]["position"];
  const double n = kAround, A = 0.5 * n * kR * kR * std::sin(2 * M_PI / n);
  const double I = n * std::pow(kR, 4) / 24 * (2 + std::cos(2 * M_PI / n)) * std::sin(2 * M_PI / n);
  const double G = kE / (2 * (1 + kNu)), k = 6 * (1 + kNu) / (7 + 6 * kNu);
  const double expected = P * kL * kL * kL / (3 * kE * I) + P * kL / (k * G * A);
  EXPECT_NEAR(-end[2].get<double>(), expected, 5e-3 * expected);
}

TEST(BuildCli, StockyPartIsNamedAndTheSlenderOneStillWritten) {
  const fs::path d = rf::test::fresh_temp_dir("rodforge_build_cli_test", "mixed");
  rf::importer::TriMesh block = rf::importer::make_box(rf::Vec3(0.05, 0.04, 0.06));
  block.V.col(0).array() += 0.5;
  std::ofstream(d / "two.obj") << obj({{"rod", rod()}, {"block", block}});
  const auto b = run("build " + (d / "two.obj").string() + " -o " + (d / "out").string());
  EXPECT_EQ(b.exit_code, 2) << b.output;
  EXPECT_THAT(b.output, ContainsRegex("part 'block' is not slender enough for a beam.*suggest making it a rigid body"));
  const std::string model = rf::test::read_text(d / "out" / "model.yaml");
  EXPECT_THAT(model, HasSubstr("- name: rod"));
  EXPECT_THAT(model, Not(HasSubstr("block")));
  EXPECT_EQ(run("validate " + (d / "out" / "model.yaml").string()).exit_code, 0);
}

// A given centerline replaces the fast path: the stations lie on it, here along the rod's axis between
// x = 0.02 and 0.18 m.
TEST(BuildCli, GivenCenterlineIsUsed) {
  const fs::path d = rf::test::fresh_temp_dir("rodforge_build_cli_test", "centerline");
  std::ofstream(d / "rod.obj") << obj({{"rod", rod()}});
  const auto b = run("build " + (d / "rod.obj").string() + " --stations 5 --centerline '0.02,0,0;0.18,0,0' -o " +
                     (d / "out").string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_THAT(b.output, ContainsRegex("part 'rod': beam of 5 stations, length 0.16 m"));
  const std::string csv = rf::test::read_text(d / "out" / "parts" / "rod" / "stations.csv");
  EXPECT_THAT(csv, HasSubstr("\n0,0,0.02,0,0,"));
  EXPECT_THAT(csv, ContainsRegex("4,0\\.16[0-9]*,0\\.1[78][0-9]*,0,0,"));
}

TEST(BuildCli, BadMaterialIsAnInputError) {
  const fs::path d = rf::test::fresh_temp_dir("rodforge_build_cli_test", "material");
  std::ofstream(d / "rod.obj") << obj({{"rod", rod()}});
  const auto b = run("build " + (d / "rod.obj").string() + " --material E=1e6,rho=1100 -o " + (d / "out").string());
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_THAT(b.output, HasSubstr("--material E=1e6,rho=1100: needs E, rho and one of nu or G"));
  EXPECT_FALSE(fs::exists(d / "out" / "model.yaml"));
}

}  // namespace
