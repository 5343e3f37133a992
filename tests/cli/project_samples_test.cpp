// tests/cli/project_samples_test.cpp — every end-to-end sample (samples/*/project.yaml) runs with
// `rodforge run` from its shipped geometry, and what it computes is checked against what it should be.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <nlohmann/json.hpp>

#include "tests/test_utils/assimp_vertices.hpp"
#include "tests/test_utils/process.hpp"
#include "tests/test_utils/tools.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

const fs::path kSamples = rf::test::source_path("samples");

using rf::test::read_csv;

// The last row of `table` whose `column` is `value`.
std::map<std::string, std::string> last_of(const fs::path& table, const std::string& column, const std::string& value) {
  std::map<std::string, std::string> last;
  for (const auto& r : read_csv(table))
    if (r.count(column) && r.at(column) == value) last = r;
  EXPECT_FALSE(last.empty()) << "no row with " << column << " = " << value << " in " << table;
  return last;
}
double num(const std::map<std::string, std::string>& row, const std::string& key) {
  return row.count(key) ? std::stod(row.at(key)) : NAN;
}

// Runs a sample into a fresh folder; returns the folder.
fs::path run_sample(const std::string& name) {
  const fs::path out = rf::test::fresh_temp_dir("rodforge_samples_test", name);
  const auto r = rf::test::run_rodforge("run " + (kSamples / name / "project.yaml").string() +
                                        " -o " + out.string() + " -q");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "model" / "model.yaml"));
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "report.html"));
  return out;
}

// The last frame of OUT/surfaces.pvd through VTK's XML reader (tests/exporter/read_vtk.py, python3-vtk9):
// per point its position and its `part` index. Empty when VTK is missing or reports an error.
struct SurfacePoints {
  std::vector<std::array<double, 3>> xyz;
  std::vector<int> part;
  std::string why;
};
SurfacePoints last_surfaces(const fs::path& out) {
  SurfacePoints sp;
  const std::string pvd = rf::test::read_text(out / "surfaces.pvd");
  const auto at = pvd.rfind("file=\"");
  if (at == std::string::npos) return sp.why = "no file in surfaces.pvd", sp;
  const std::string file = pvd.substr(at + 6, pvd.find('"', at + 6) - at - 6);
  const auto r = rf::test::run_command(rf::test::kPython + " " + rf::test::source_path("tests/exporter/read_vtk.py").string() +
                                           " --values " + (out / file).string() + " 2>/dev/null",
                                       false);
  const auto j = nlohmann::json::parse(r.output, nullptr, false);
  if (r.exit_code != 0 || j.is_discarded()) return sp.why = r.output.substr(0, 2000), sp;
  for (const auto& p : j["files"][0]["xyz"]) sp.xyz.push_back({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()});
  for (const auto& v : j["files"][0]["point_data"]["part"]["values"]) sp.part.push_back(static_cast<int>(v[0].get<double>()));
  return sp;
}

// The node names of a GLB's JSON chunk (header 12 bytes, then chunk length, type "JSON", text).
std::vector<std::string> glb_node_names(const fs::path& glb) {
  const std::string bytes = rf::test::read_text(glb);
  std::vector<std::string> names;
  if (bytes.size() < 20) return names;
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  const auto j = nlohmann::json::parse(bytes.substr(20, length), nullptr, false);
  if (j.is_discarded()) return names;
  for (const auto& n : j.value("nodes", nlohmann::json::array())) names.push_back(n.value("name", std::string()));
  return names;
}

// Rotation angle of a unit quaternion relative to another.
double relative_angle(const std::map<std::string, std::string>& a, const std::map<std::string, std::string>& b) {
  const double dot = num(a, "qw") * num(b, "qw") + num(a, "qx") * num(b, "qx") + num(a, "qy") * num(b, "qy") +
                     num(a, "qz") * num(b, "qz");
  return 2.0 * std::acos(std::min(1.0, std::abs(dot)));
}

// The finger bends as a pure active moment M = p A e over the actuated stations says: its tip section turns by
// kappa (s_last - s_first) with kappa = M / EI of the (uniform) chambered section. A, e and EI come from the
// extracted sections; the turn is exact for the helicoidal element up to the small coupling of the station
// offsets.
TEST(ProjectSamples, SoftFingerTipTurnsAsTheActiveMomentSays) {
  const fs::path out = run_sample("soft_finger");
  const auto stations = read_csv(out / "model" / "parts" / "finger" / "stations.csv");
  ASSERT_EQ(stations.size(), 21u);
  std::ifstream model(out / "model" / "model.yaml");
  std::stringstream text;
  text << model.rdbuf();
  // The resolved actuation: stations [2, 18], stress [N, 0, 0, Mx, My, Mz].
  EXPECT_THAT(text.str(), HasSubstr("type: active_stress"));
  EXPECT_THAT(text.str(), HasSubstr("stations: [2, 18]"));
  const double p = 60e3, A = 32e-6, e = 3e-3;  // make_geometry.py and project.yaml
  const double EI = num(stations[10], "EI3[N m^2]");
  const double L = num(stations[18], "s[m]") - num(stations[2], "s[m]");
  const double kappa = p * A * e / EI;
  const auto start = read_csv(out / "tables" / "points.csv").front();
  const auto tip = last_of(out / "tables" / "points.csv", "point", "finger.end");
  EXPECT_NEAR(relative_angle(start, tip), kappa * L, 2e-3 * kappa * L);
  // The CAD surface is carried into the model and deformed in the outputs.
  EXPECT_THAT(text.str(), HasSubstr("surfaces:"));
  EXPECT_TRUE(fs::exists(out / "model" / "parts" / "finger" / "finger.ply"));
  EXPECT_TRUE(fs::exists(out / "surfaces.pvd"));
  // It curls down (the chamber is above the mid-plane) and stays in the x-z plane.
  EXPECT_LT(num(tip, "uz"), -0.005);
  EXPECT_NEAR(num(tip, "y"), 0.0, 1e-9);
}

// The GRM built from its project file is the model grm_flexible_joints.yaml writes out by hand: the same
// trajectories, to the float precision of the CAD file's marker positions.
TEST(ProjectSamples, GrmFromTheProjectFileMatchesTheModelFile) {
  const fs::path out = run_sample("grm");
  const fs::path ref = rf::test::fresh_temp_dir("rodforge_samples_test", "grm_model");
  const auto r = rf::test::run_rodforge("solve " +
                                        (kSamples / "grm" / "grm_flexible_joints.yaml").string() + " -o " + ref.string() +
                                        " -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto a = read_csv(out / "tables" / "points.csv"), b = read_csv(ref / "tables" / "points.csv");
  ASSERT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].at("point"), b[i].at("point"));
    for (const char* k : {"x", "y", "z"}) worst = std::max(worst, std::abs(num(a[i], k) - num(b[i], k)));
  }
  // Markers are single-precision in glTF (about 1e-8 m here); the tip travels 25 m and amplifies that.
  EXPECT_LT(worst, 1e-5);
}

TEST(ProjectSamples, ContinuumRobotLeavesThePlaneWhenTheSecondSegmentBends) {
  const fs::path out = run_sample("continuum_robot");
  // Until t = 1 s only the proximal segment bends, in the x-z plane: the whole robot stays in it. Then the
  // distal one bends sideways and takes the tip out of it.
  std::map<std::string, std::string> at_one;
  for (const auto& r : read_csv(out / "tables" / "points.csv"))
    if (r.at("point") == "tube.end" && std::abs(num(r, "time") - 1.0) < 1e-9) at_one = r;
  ASSERT_FALSE(at_one.empty());
  EXPECT_NEAR(num(at_one, "y"), 0.0, 1e-9);
  EXPECT_GT(num(at_one, "z"), 0.05);
  const auto tip = last_of(out / "tables" / "points.csv", "point", "tube.end");
  EXPECT_GT(std::abs(num(tip, "y")), 0.02);
}

TEST(ProjectSamples, HyperRedundantArmLiftsItsPayload) {
  const fs::path out = run_sample("hyper_redundant_arm");
  const auto start = read_csv(out / "tables" / "points.csv").front();
  const auto j1 = last_of(out / "tables" / "joints.csv", "joint", "j1");
  // A series elastic actuator: the joint follows the commanded 0.3 rad less the spring's give under the load.
  EXPECT_GT(num(j1, "q"), 0.15);
  EXPECT_LT(num(j1, "q"), 0.3);
  const auto hose = last_of(out / "tables" / "points.csv", "point", "hose.end");
  EXPECT_GT(num(hose, "z"), num(start, "z") + 0.1);
}

TEST(ProjectSamples, UrdfArmFollowsItsShoulderDrive) {
  const fs::path out = run_sample("urdf_soft_link");
  const auto shoulder = last_of(out / "tables" / "joints.csv", "joint", "shoulder");
  EXPECT_NEAR(num(shoulder, "q"), 0.6, 1e-8);  // a rigid drive is a constraint
  const auto elbow = last_of(out / "tables" / "joints.csv", "joint", "elbow");
  EXPECT_TRUE(std::isfinite(num(elbow, "q")));
  EXPECT_TRUE(fs::exists(out / "animation.glb"));
}

TEST(ProjectSamples, ParallelPlatformTiltsItsPayload) {
  const fs::path out = run_sample("parallel_platform");
  const auto s1 = last_of(out / "tables" / "joints.csv", "joint", "slide1");
  const auto s2 = last_of(out / "tables" / "joints.csv", "joint", "slide2");
  // Series elastic slides: each leg moves towards its command (+30 mm, -20 mm), less the payload's sag.
  EXPECT_GT(num(s1, "q"), num(s2, "q") + 0.03);
  const auto first = read_csv(out / "tables" / "points.csv").front();
  const auto payload = last_of(out / "tables" / "points.csv", "point", "payload");
  EXPECT_GT(relative_angle(first, payload), 0.05);
  // The ground part (the base) is carried into the outputs, bound to the ground: in the last frame its
  // vertices are the built surface's (single-precision PLY) bit for bit, and the animation names it.
  const fs::path base = out / "model" / "bodies" / "ground" / "base.ply";
  EXPECT_THAT(rf::test::read_text(out / "model" / "model.yaml"), HasSubstr("body: ground"));
  const auto input = rf::test::assimp_vertices(base);
  ASSERT_FALSE(input.empty()) << base;
  const SurfacePoints sp = last_surfaces(out);
  if (sp.xyz.empty() && !rf::test::have_python_vtk())
    GTEST_SKIP() << "python3-vtk9 missing (scripts/setup.sh installs it)";
  ASSERT_EQ(sp.xyz.size(), sp.part.size()) << sp.why;
  const int ground_part = *std::max_element(sp.part.begin(), sp.part.end());  // the ground's parts come last
  std::vector<std::array<double, 3>> ground;
  for (std::size_t i = 0; i < sp.xyz.size(); ++i)
    if (sp.part[i] == ground_part) ground.push_back(sp.xyz[i]);
  ASSERT_EQ(ground.size(), input.size());
  for (std::size_t i = 0; i < ground.size(); ++i)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(ground[i][k], static_cast<double>(input[i][k])) << "base vertex " << i;
  const auto names = glb_node_names(out / "animation.glb");
  EXPECT_NE(std::find(names.begin(), names.end(), "base"), names.end());
}

TEST(ProjectSamples, BadProjectWritesNothing) {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_samples_test", "bad_project");
  std::ofstream(dir / "project.yaml") << "geometry: [{file: " << (kSamples / "soft_finger" / "finger.stl").string()
                                      << ", unit: mm}]\nparts:\n  - {select: '*', role: soft, material: silicone}\n";
  const auto r = rf::test::run_rodforge("run " + (dir / "project.yaml").string() + " -o " +
                                        (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("project.yaml:3:41: error: parts: unknown material 'silicone'"));
  EXPECT_THAT(r.output, HasSubstr("nothing written"));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
