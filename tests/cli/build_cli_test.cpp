// tests/cli/build_cli_test.cpp — `rodforge build` of a mesh file end to end: a generated rod becomes a beam whose
// written model `rodforge solve` runs and bends as beam theory says; a stocky part in the same file is refused
// by name while the slender one is still written; --clamp places the supports; bad options are input errors
// that name the option.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "importer/primitive_meshes.hpp"
#include "model/section_shapes.hpp"
#include "model/spec.hpp"
#include "tests/test_utils/obj_text.hpp"
#include "tests/test_utils/process.hpp"
#include "tests/topology/implicit_mesh.hpp"
#include "topology/swept_mesh.hpp"

namespace fs = std::filesystem;
using ::testing::ContainsRegex;
using ::testing::HasSubstr;

namespace {

rf::test::ProcessResult run_build(const std::string& args) {
  return rf::test::run_rodforge(args);
}

using rf::test::obj_text;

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
  std::ofstream(d / "rod.obj") << obj_text({{"rod", rod()}});
  const auto b = run_build("build " + (d / "rod.obj").string() + " --material E=1e6,nu=0.45,rho=1100 --stations 21 -o " +
                     (d / "out").string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_THAT(b.output, ContainsRegex("part 'rod': soft, beam 'rod' of 21 stations \\(fast path centerline\\), length 0.2 m"));
  const std::string csv = rf::test::read_text(d / "out" / "parts" / "rod" / "stations.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 22);
  EXPECT_THAT(rf::test::read_text(d / "out" / "parts" / "rod" / "outline.svg"), HasSubstr("<svg"));

  const double P = 1e-4;
  std::ofstream(d / "out" / "model.yaml", std::ios::app)
      << "loads:\n  - {type: force, point: rod.end, value: [0, 0, " << -P << "]}\n";
  const auto s = run_build("solve " + (d / "out" / "model.yaml").string() + " -q -o " + (d / "res").string());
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
  std::ofstream(d / "two.obj") << obj_text({{"rod", rod()}, {"block", block}});
  const auto b = run_build("build " + (d / "two.obj").string() + " -o " + (d / "out").string());
  EXPECT_EQ(b.exit_code, 2) << b.output;
  EXPECT_THAT(b.output, ContainsRegex("part 'block' is not slender enough for a beam.*suggest making it a rigid body"));
  const std::string model = rf::test::read_text(d / "out" / "model.yaml");
  EXPECT_THAT(model, HasSubstr("- name: rod"));
  EXPECT_THAT(model, Not(HasSubstr("block")));
  EXPECT_EQ(run_build("validate " + (d / "out" / "model.yaml").string()).exit_code, 0);
}

// A given centerline replaces the fast path: the stations lie on it, here along the rod's axis between
// x = 0.02 and 0.18 m.
TEST(BuildCli, GivenCenterlineIsUsed) {
  const fs::path d = rf::test::fresh_temp_dir("rodforge_build_cli_test", "centerline");
  std::ofstream(d / "rod.obj") << obj_text({{"rod", rod()}});
  const auto b = run_build("build " + (d / "rod.obj").string() + " --stations 5 --centerline '0.02,0,0;0.18,0,0' -o " +
                     (d / "out").string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_THAT(b.output, HasSubstr("part 'rod': soft, beam 'rod' of 5 stations (user centerline), length 0.16 m"));
  const std::string csv = rf::test::read_text(d / "out" / "parts" / "rod" / "stations.csv");
  EXPECT_THAT(csv, HasSubstr("\n0,0,0.02,0,0,"));
  EXPECT_THAT(csv, ContainsRegex("4,0\\.16[0-9]*,0\\.1[78][0-9]*,0,0,"));
}

// A Y of three capsules (the skeleton's: one junction) is written as three beams welded by two fixed joints,
// clamped at the first beam's free end. Under a small force normal to the Y's plane at the second beam's tip
// the solve converges, the weld holds, and the tip deflects as Castigliano's theorem says for the written
// stations: w = (1/P) sum over elements of s^T C^-1 s l, with s = [F, (x_tip - x) x F] in the element's frame
// (tangent, z_axis x tangent, z_axis) at its midpoint, C the mean of its two stations' stiffness, on the load
// path (first and second beam; the third carries nothing). Elements take the mean of their stations, as here.
TEST(BuildCli, BranchedPartBecomesWeldedBeamsThatSolve) {
  const fs::path d = rf::test::fresh_temp_dir("rodforge_build_cli_test", "y");
  const double L = 0.05, r = 0.006;
  std::vector<rf::Vec3> tips;
  for (int k = 0; k < 3; ++k) tips.emplace_back(L * std::cos(2 * M_PI * k / 3), L * std::sin(2 * M_PI * k / 3), 0);
  namespace t = rf::topology::test;
  const auto y = t::mesh_implicit(t::unite({t::capsule(rf::Vec3::Zero(), tips[0], r), t::capsule(rf::Vec3::Zero(), tips[1], r),
                                            t::capsule(rf::Vec3::Zero(), tips[2], r)}),
                                  rf::Vec3(-0.04, -0.06, -0.01), rf::Vec3(0.06, 0.06, 0.01), 0.0015);
  std::ofstream(d / "y.obj") << obj_text({{"y", y}});
  const auto b = run_build("build " + (d / "y.obj").string() + " --stations 12 -o " + (d / "out").string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  for (const std::string beam : {"y_1", "y_2", "y_3"}) {
    EXPECT_THAT(b.output, HasSubstr("part 'y': soft, beam '" + beam + "' of 12 stations (skeleton centerline)"));
    EXPECT_TRUE(fs::exists(d / "out" / "parts" / beam / "stations.csv"));
  }
  rf::DiagnosticSink sink;
  const rf::model::Spec spec = rf::model::read_spec((d / "out" / "model.yaml").string(), sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(spec.beams.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(spec.beams[k].name, "y_" + std::to_string(k + 1));
  ASSERT_EQ(spec.joints.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(spec.joints[k].name, "y_1_weld_" + std::to_string(k + 1));
    EXPECT_EQ(spec.joints[k].type, "fixed");
    EXPECT_EQ(spec.joints[k].a, "y_1.end");
    EXPECT_EQ(spec.joints[k].b, "y_" + std::to_string(k + 2) + ".start");
  }
  ASSERT_EQ(spec.supports.size(), 1u);
  EXPECT_EQ(spec.supports[0].point, "y_1.start");
  EXPECT_EQ(spec.supports[0].kind, rf::model::SupportSpec::Kind::Clamp);
  // Its one surface goes with the first beam and is bound to all three.
  ASSERT_EQ(spec.surfaces.size(), 1u);
  EXPECT_EQ(spec.surfaces[0].name, "y");
  EXPECT_THAT(spec.surfaces[0].beams, ::testing::ElementsAre("y_1", "y_2", "y_3"));
  EXPECT_TRUE(fs::exists(d / "out" / spec.surfaces[0].mesh));
  EXPECT_EQ(fs::path(spec.surfaces[0].mesh).parent_path(), fs::path("parts/y_1"));

  const double P = 1e-5;
  std::ofstream(d / "out" / "model.yaml", std::ios::app)
      << "loads:\n  - {type: force, point: y_2.end, value: [0, 0, " << -P << "]}\n";
  const auto s = run_build("solve " + (d / "out" / "model.yaml").string() + " -q -o " + (d / "res").string());
  ASSERT_EQ(s.exit_code, 0) << s.output;
  const auto j = nlohmann::json::parse(rf::test::read_text(d / "res" / "summary.json"));
  EXPECT_EQ(j["status"], "converged");
  auto position = [&](const std::string& p) {
    const auto& v = j["points"][p]["position"];
    return rf::Vec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
  };
  EXPECT_LT((position("y_1.end") - position("y_2.start")).norm(), 1e-9);
  EXPECT_LT((position("y_1.end") - position("y_3.start")).norm(), 1e-9);

  const rf::Vec3 x_tip = spec.beams[1].stations.back().position, F(0, 0, -P);
  double w = 0.0;
  for (int k : {0, 1}) {
    const auto& st = spec.beams[k].stations;
    for (size_t i = 0; i + 1 < st.size(); ++i) {
      const rf::Vec3 dx = st[i + 1].position - st[i].position, x = 0.5 * (st[i].position + st[i + 1].position);
      const rf::Vec3 tx = dx.normalized();
      rf::Vec3 z = (*st[i].z_axis + *st[i + 1].z_axis);
      z = (z - z.dot(tx) * tx).normalized();
      const rf::Vec3 ty = z.cross(tx), M = (x_tip - x).cross(F);
      rf::Vec6 sigma;
      sigma << F.dot(tx), F.dot(ty), F.dot(z), M.dot(tx), M.dot(ty), M.dot(z);
      const rf::Mat6 C = 0.5 * (*st[i].section.stiffness + *st[i + 1].section.stiffness);
      w += sigma.dot(C.ldlt().solve(sigma)) * dx.norm() / P;
    }
  }
  EXPECT_NEAR(x_tip.z() - position("y_2.end").z(), w, 0.01 * w);
}

// The mesh build's project clamps each part's start by default, its end with --clamp end, nothing with none.
TEST(BuildCli, ClampOptionPlacesTheSupport) {
  const fs::path d = rf::test::fresh_temp_dir("rodforge_build_cli_test", "clamp");
  std::ofstream(d / "rod.obj") << obj_text({{"rod", rod()}});
  for (const std::string clamp : {"start", "end", "none"}) {
    const fs::path out = d / clamp;
    const auto b = run_build("build " + (d / "rod.obj").string() + " --stations 5 --clamp " + clamp + " -q -o " + out.string());
    ASSERT_EQ(b.exit_code, 0) << b.output;
    rf::DiagnosticSink sink;
    const rf::model::Spec spec = rf::model::read_spec((out / "model.yaml").string(), sink);
    ASSERT_FALSE(sink.has_errors()) << sink.format_all();
    if (clamp == "none") {
      EXPECT_TRUE(spec.supports.empty());
      continue;
    }
    ASSERT_EQ(spec.supports.size(), 1u) << clamp;
    EXPECT_EQ(spec.supports[0].point, "rod." + clamp);
    EXPECT_EQ(spec.supports[0].kind, rf::model::SupportSpec::Kind::Clamp);
  }
}

// Bad option values are named with their option, and nothing is written.
TEST(BuildCli, BadOptionsAreNamed) {
  const fs::path d = rf::test::fresh_temp_dir("rodforge_build_cli_test", "options");
  rf::importer::TriMesh rod2 = rod();
  rod2.V.col(1).array() += 0.1;
  std::ofstream(d / "two.obj") << obj_text({{"rod", rod()}, {"other_rod", rod2}});
  const std::string file = (d / "two.obj").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--part rood", "--part: no part named 'rood' in " + file + " (did you mean 'rod'?)"},
      {"--clamp middle", "--clamp must be start, end or none, not 'middle'"},
      {"--stations 1", "--stations must be at least 2"},
      {"--unit furlong", "--unit 'furlong': expected m, mm, cm, in or metres per unit"},
      {"--centerline '0,0,0;1,0'", "--centerline: '1,0' is not x,y,z (nor auto, fast or skeleton)"},
      {"--centerline '0,0,0'", "--centerline needs at least two points"},
      {"--centerline '0,0,0;0.1,0,0'", "--centerline is for one part; " + file + " has 2 (choose one with --part)"},
  };
  for (const auto& [option, message] : cases) {
    const auto b = run_build("build " + file + " " + option + " -o " + (d / "out").string());
    EXPECT_EQ(b.exit_code, 2) << option;
    EXPECT_THAT(b.output, HasSubstr("rodforge build: " + message)) << option;
    EXPECT_FALSE(fs::exists(d / "out")) << option;
  }
}

TEST(BuildCli, BadMaterialIsAnInputError) {
  const fs::path d = rf::test::fresh_temp_dir("rodforge_build_cli_test", "material");
  std::ofstream(d / "rod.obj") << obj_text({{"rod", rod()}});
  const auto b = run_build("build " + (d / "rod.obj").string() + " --material E=1e6,rho=1100 -o " + (d / "out").string());
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_THAT(b.output, HasSubstr("--material E=1e6,rho=1100: needs E, rho and one of nu or G"));
  EXPECT_FALSE(fs::exists(d / "out" / "model.yaml"));
}

}  // namespace

// build never writes over its own input: a project called model.yaml built into its own folder, a mesh
// inside the parts/ folder the build writes, and a model.yaml there that is a link to the project.
TEST(BuildCli, RefusesToWriteOverItsInputs) {
  const fs::path d = rf::test::fresh_temp_dir("rodforge_build_cli_test", "inputs");
  std::ofstream(d / "rod.obj") << obj_text({{"rod", rod()}});
  const std::string project = "geometry: [{file: rod.obj}]\nmaterials: {soft: {E: 1.0e6, nu: 0.45, density: 1100}}\n"
                              "parts:\n  - {select: rod, role: soft, material: soft}\n";
  std::ofstream(d / "model.yaml") << project;
  const auto r = run_build("build " + (d / "model.yaml").string() + " -o " + d.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("would overwrite the input '" + (d / "model.yaml").string() + "'"));
  EXPECT_THAT(r.output, HasSubstr("nothing written"));
  std::ifstream in(d / "model.yaml");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), project);
  EXPECT_FALSE(fs::exists(d / "choices.txt"));

  fs::create_directories(d / "out" / "parts" / "rod");
  std::ofstream(d / "out" / "parts" / "rod" / "rod.obj") << obj_text({{"rod", rod()}});
  const auto mesh = run_build("build " + (d / "out" / "parts" / "rod" / "rod.obj").string() +
                              " --material E=1e6,nu=0.45,rho=1100 -o " + (d / "out").string());
  EXPECT_EQ(mesh.exit_code, 2) << mesh.output;
  EXPECT_THAT(mesh.output, HasSubstr("would overwrite the input '"));

  fs::create_directories(d / "linked");
  std::ofstream(d / "project.yaml") << project;
  fs::create_symlink(d / "project.yaml", d / "linked" / "model.yaml");
  const auto linked = run_build("build " + (d / "project.yaml").string() + " -o " + (d / "linked").string());
  EXPECT_EQ(linked.exit_code, 2) << linked.output;
  EXPECT_THAT(linked.output, HasSubstr("would overwrite the input '" + (d / "project.yaml").string() + "'"));
  fs::remove_all(d);
}

// Each station slices the whole mesh: ten million of them would run for days, so the count is bounded.
TEST(BuildCli, StationsPastTheLimitAreRefused) {
  const fs::path d = rf::test::fresh_temp_dir("rodforge_build_cli_test", "stations_limit");
  std::ofstream(d / "rod.obj") << obj_text({{"rod", rod()}});
  const auto b = run_build("build " + (d / "rod.obj").string() + " --stations 10000000 -o " + (d / "out").string());
  EXPECT_EQ(b.exit_code, 2) << b.output;
  EXPECT_THAT(b.output, HasSubstr("--stations is at most 10000 (each slices the whole mesh)"));
  EXPECT_FALSE(fs::exists(d / "out"));
}
