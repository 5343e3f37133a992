// tests/exporter/skin_cli_test.cpp — CAD soft parts skinned onto their beams, end to end: `rodforge build`
// writes each part's surface and its `surfaces:` entry, `rodforge solve` deforms that mesh. Read back by
// readers nobody here wrote: VTK's XML reader (python3-vtk9, tests/exporter/read_vtk.py), assimp (the PLY
// surface) and the Khronos glTF validator (animation.glb).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <iostream>
#include <regex>

#include "model/spec.hpp"
#include "tests/test_utils/assimp_vertices.hpp"
#include "tests/test_utils/process.hpp"
#include "tests/test_utils/tools.hpp"
#include "topology/swept_mesh.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

using rf::test::kNode;
using rf::test::kPython;
using rf::test::have_python_vtk;
using rf::test::have_gltf_validator;
rf::test::ProcessResult rodforge(const std::string& args) { return rf::test::run_rodforge(args); }

// A round bar along +x as binary STL (a triangle soup, as CAD tools write it): radius r, length L.
constexpr double kR = 0.004, kL = 0.2;
void write_bar_stl(const fs::path& path, int around = 32, int along = 40) {
  const rf::importer::TriMesh m = rf::topology::make_swept_tube(
      rf::topology::straight_path(rf::Vec3::Zero(), rf::Vec3(kL, 0, 0)), [](double) { return kR; },
      [](double) { return 0.0; }, around, along);
  std::ofstream out(path, std::ios::binary);
  char header[80] = "rodforge test bar";
  out.write(header, 80);
  const auto n = static_cast<std::uint32_t>(m.n_faces());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (int f = 0; f < m.n_faces(); ++f) {
    float data[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) data[3 + 3 * k + c] = static_cast<float>(m.V(m.F(f, k), c));
    out.write(reinterpret_cast<const char*>(data), sizeof data);
    const std::uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
}

// Points of one .vtu through VTK's reader (empty on a reader error, with the reason in `why`).
std::vector<std::array<double, 3>> vtk_points(const fs::path& vtu, std::string& why) {
  const auto r = rf::test::run_command(kPython + " " + rf::test::source_path("tests/exporter/read_vtk.py").string() + " --values " +
                                           vtu.string() + " 2>/dev/null", false);
  std::vector<std::array<double, 3>> P;
  const auto j = nlohmann::json::parse(r.output, nullptr, false);
  if (r.exit_code != 0 || j.is_discarded()) {
    why = r.output.substr(0, 2000);
    return P;
  }
  for (const auto& p : j["files"][0]["xyz"]) P.push_back({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()});
  return P;
}

// The last frame's surfaces file listed in OUT/surfaces.pvd.
fs::path last_surface_file(const fs::path& out) {
  const std::string pvd = rf::test::read_text(out / "surfaces.pvd");
  const std::regex file_re("file=\"([^\"]+)\"");
  std::string last;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), file_re); it != std::sregex_iterator(); ++it)
    last = (*it)[1];
  return out / last;
}

// `rodforge build` of the bar into DIR/built; returns the model file.
fs::path build_bar(const fs::path& dir, int stations = 21) {
  write_bar_stl(dir / "bar.stl");
  const auto b = rodforge("build " + (dir / "bar.stl").string() + " --material E=1e6,nu=0.45,rho=1100 --stations " +
                          std::to_string(stations) + " -q -o " + (dir / "built").string());
  EXPECT_EQ(b.exit_code, 0) << b.output;
  return dir / "built" / "model.yaml";
}

// The built model's beam name, station positions and the bending stiffness EI3 (C[5][5]) of its first station, and
// its surface, as the model reader reads them.
struct BuiltBeam {
  std::string name;
  std::vector<rf::Vec3> stations;
  double EI3 = 0.0;
  std::string part;  // the part's name (its surface's name)
  fs::path surface;  // its surface mesh
  std::string surface_beam;  // the beam its surface is bound to
};
BuiltBeam read_built(const fs::path& model) {
  BuiltBeam b;
  rf::DiagnosticSink sink;
  const rf::model::Spec spec = rf::model::read_spec(model.string(), sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  if (spec.beams.empty() || spec.surfaces.empty()) return b;
  b.name = spec.beams[0].name;
  for (const auto& st : spec.beams[0].stations) b.stations.push_back(st.position);
  if (!spec.beams[0].stations.empty() && spec.beams[0].stations[0].section.stiffness)
    b.EI3 = (*spec.beams[0].stations[0].section.stiffness)(5, 5);
  b.part = spec.surfaces[0].name;
  b.surface = model.parent_path() / spec.surfaces[0].mesh;
  b.surface_beam = spec.surfaces[0].beam;
  return b;
}

void append(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::app) << text; }

}  // namespace

// `rodforge build` writes the part's surface and binds it in the model file.
TEST(SkinCli, BuildWritesEachPartsSurfaceAndItsSurfacesEntry) {
  const fs::path d = rf::test::fresh_temp_dir("rodforge_skin_cli_test", "build");
  const fs::path model = build_bar(d);
  const BuiltBeam beam = read_built(model);
  ASSERT_FALSE(beam.name.empty());
  EXPECT_FALSE(beam.part.empty());
  EXPECT_EQ(beam.surface_beam, beam.name);
  EXPECT_EQ(beam.surface.parent_path(), model.parent_path() / "parts" / beam.name);
  EXPECT_TRUE(fs::exists(beam.surface));
  const auto V = rf::test::assimp_vertices(beam.surface);
  const auto input = rf::test::assimp_vertices(d / "bar.stl");
  ASSERT_FALSE(V.empty());
  EXPECT_LT(V.size(), input.size() / 4);  // welded: the STL repeats each vertex in about six triangles
  const auto v = rodforge("validate " + model.string());
  EXPECT_EQ(v.exit_code, 0) << v.output;
}

// An unloaded run writes back the input mesh bit for bit (the PLY's float coordinates, in its vertex order).
TEST(SkinCli, UnloadedRunReproducesTheBuiltSurfaceExactly) {
  REQUIRE_TOOL(have_python_vtk(), "python3-vtk9");
  const fs::path d = rf::test::fresh_temp_dir("rodforge_skin_cli_test", "unloaded");
  const fs::path model = build_bar(d);
  const auto s = rodforge("solve " + model.string() + " -q -o " + (d / "out").string());
  ASSERT_EQ(s.exit_code, 0) << s.output;
  const auto input = rf::test::assimp_vertices(read_built(model).surface);
  std::string why;
  const auto P = vtk_points(last_surface_file(d / "out"), why);
  ASSERT_EQ(P.size(), input.size()) << why;
  for (std::size_t i = 0; i < P.size(); ++i)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(P[i][k], static_cast<double>(input[i][k])) << "vertex " << i;
}

// Roll-up cantilever: an end moment M = 2 pi EI / L bends the bar into a full circle of radius
// R = L / (2 pi) (Euler-Bernoulli, exact for the geometrically exact beam: constant curvature M / EI). A
// vertex at arc length s and section coordinates (y, z) goes to
//     c(s) + Rot_z(s / R) [0, y, z],   c(s) = [R sin(s/R), R (1 - cos(s/R)), 0]   (beam along +x from 0).
// The helicoidal element and the skin's interpolation are exact for constant curvature, whatever the element
// count, and every vertex of this mesh lies in a section plane of the straight bar (end caps on the end
// faces), so what remains is the single-precision output (half an ulp of a float below 0.25 m is 7.5e-9 m
// per coordinate, 1.3e-8 m in norm) and the solver's tolerance (1e-12 relative here). Tolerance 2e-8 m
// (1e-7 L); measured 3.7e-9 m with 10 elements.
TEST(SkinCli, RollUpCantileverMapsTheBuiltBarOntoTheCircle) {
  REQUIRE_TOOL(have_python_vtk(), "python3-vtk9");
  const fs::path d = rf::test::fresh_temp_dir("rodforge_skin_cli_test", "rollup");
  const fs::path model = build_bar(d, 11);
  const BuiltBeam beam = read_built(model);
  ASSERT_GE(beam.stations.size(), 2u);
  ASSERT_GT(beam.EI3, 0.0);
  const rf::Vec3 start = beam.stations.front();
  const double L = (beam.stations.back() - start).norm();
  ASSERT_NEAR(L, kL, 1e-8);  // the end stations are on the end faces (of a single-precision STL)
  ASSERT_NEAR((beam.stations.back() - start).normalized().x(), 1.0, 1e-12);
  const double kPi = 3.14159265358979323846;
  const double M = 2.0 * kPi * beam.EI3 / L, R = L / (2.0 * kPi);
  char load[200];
  std::snprintf(load, sizeof load, "loads:\n  - {type: moment, point: %s.end, value: [0, 0, %.17g]}\n", beam.name.c_str(), M);
  append(model, load);
  std::string text = rf::test::read_text(model);
  text = std::regex_replace(text, std::regex("analysis:\n  type: static\n"),
                            "analysis:\n  type: static\n  load_steps: 8\n  residual_tolerance: 1.0e-12\n");
  std::ofstream(model) << text;
  const auto s = rodforge("solve " + model.string() + " -q -o " + (d / "out").string());
  ASSERT_EQ(s.exit_code, 0) << s.output;
  const auto input = rf::test::assimp_vertices(read_built(model).surface);
  std::string why;
  const auto P = vtk_points(last_surface_file(d / "out"), why);
  ASSERT_EQ(P.size(), input.size()) << why;
  double worst = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double sv = input[i][0] - start.x(), y = input[i][1] - start.y(), z = input[i][2] - start.z();
    const double phi = sv / R;
    const rf::Vec3 expected(R * std::sin(phi) - y * std::sin(phi), R * (1.0 - std::cos(phi)) + y * std::cos(phi), z);
    const rf::Vec3 got = rf::Vec3(P[i][0], P[i][1], P[i][2]) - start;
    worst = std::max(worst, (got - expected).norm());
  }
  char worst_text[32];
  std::snprintf(worst_text, sizeof worst_text, "%.3g", worst);
  RecordProperty("largest_distance_m", worst_text);
  EXPECT_LT(worst, 2e-8) << "largest distance from the analytic circle [m]";
}

// Tip load, end to end: the deformed surface files exist and pass their readers, and the vertices of the
// tip's end face moved as the beam's tip did (rigidly with the end section: their centroid, on the axis of
// this round bar, follows the tip point).
TEST(SkinCli, TipLoadMovesTheEndFaceWithTheBeamTip) {
  REQUIRE_TOOL(have_python_vtk(), "python3-vtk9");
  const fs::path d = rf::test::fresh_temp_dir("rodforge_skin_cli_test", "tip");
  const fs::path model = build_bar(d);
  const BuiltBeam beam = read_built(model);
  append(model, "loads:\n  - {type: force, point: " + beam.name + ".end, value: [0, 0, -0.002]}\n");
  const auto s = rodforge("solve " + model.string() + " -q -o " + (d / "out").string());
  ASSERT_EQ(s.exit_code, 0) << s.output;
  for (const char* f : {"surfaces.pvd", "animation.glb", "geometry/skin.rfskin", "summary.json"})
    EXPECT_TRUE(fs::exists(d / "out" / f)) << f;
  const auto all = rf::test::run_command(kPython + " " + rf::test::source_path("tests/exporter/read_vtk.py").string() + " " +
                                             (d / "out" / "surfaces.pvd").string() + " 2>/dev/null", false);
  EXPECT_EQ(all.exit_code, 0) << all.output.substr(0, 2000);
  if (have_gltf_validator()) {
    const auto g = rf::test::run_command(kNode + " " + rf::test::source_path("tools/validate_gltf.js").string() + " " +
                                             (d / "out" / "animation.glb").string(), false);
    const auto j = nlohmann::json::parse(g.output, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << g.output;
    EXPECT_EQ(g.exit_code, 0) << g.output;
    for (const auto& r : j) EXPECT_EQ(r["errors"], 0) << r.dump(1);
  }
  const auto summary = nlohmann::json::parse(rf::test::read_text(d / "out" / "summary.json"));
  const auto& tip = summary["points"][beam.name + ".end"]["position"];
  ASSERT_TRUE(tip.is_array()) << summary.dump(1).substr(0, 2000);
  const auto input = rf::test::assimp_vertices(read_built(model).surface);
  std::string why;
  const auto P = vtk_points(last_surface_file(d / "out"), why);
  ASSERT_EQ(P.size(), input.size()) << why;
  float x_max = -1e30f;
  for (const auto& v : input) x_max = std::max(x_max, v[0]);
  rf::Vec3 centroid = rf::Vec3::Zero();
  int n = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (input[i][0] == x_max) centroid += rf::Vec3(P[i][0], P[i][1], P[i][2]), ++n;
  ASSERT_GT(n, 3);
  centroid /= n;
  const rf::Vec3 tip_W(tip[0].get<double>(), tip[1].get<double>(), tip[2].get<double>());
  EXPECT_LT(tip_W.z(), -0.01);  // it did bend
  // The end face is a polygon of radius 4 mm written in single precision; its centroid is on the axis to
  // rounding (1e-9 m), so 1e-7 m allows for float coordinates of 0.2 m (1.2e-8 m each) and nothing more.
  EXPECT_LT((centroid - tip_W).norm(), 1e-7) << centroid.transpose() << " vs " << tip_W.transpose();

  // Re-export from the stored binding (geometry/skin.rfskin), without reading the part again: the last
  // frame's PLY holds the same deformed vertices, in the input's order. The node poses come back from
  // tables/nodes.csv (17 digits, quaternions renormalised), so a vertex may land on the neighbouring float:
  // one ulp at 0.2 m is 1.5e-8 m.
  const auto e = rodforge("export " + (d / "out").string() + " --format ply --frames last -o " + (d / "again").string());
  ASSERT_EQ(e.exit_code, 0) << e.output;
  fs::path ply;
  for (const auto& f : fs::directory_iterator(d / "again" / "meshes" / "ply")) ply = f.path();
  const auto again = rf::test::assimp_vertices(ply);
  ASSERT_EQ(again.size(), P.size()) << ply;
  for (std::size_t i = 0; i < P.size(); ++i)
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(static_cast<double>(again[i][k]), P[i][k], 1.5e-8) << "vertex " << i;
}

// The real carotid bifurcation (../shared/data/real, SOURCES.md (a): open at its three vessel ends, mm), run
// from a project: its skeleton centerline gives three beams welded at the bifurcation, and its one CAD
// surface, bound to all three (`beams:`), is in the outputs: every one of its vertices, in the built
// surface's order, unchanged at the reference frame and moved by the load in the last one.
TEST(SkinCli, CarotidBifurcationFromAProjectShowsItsCadSurface) {
  const fs::path stl = rf::test::real_data("BeamAdapter/examples/mesh/carotids.stl");
  RF_REQUIRE_REAL(stl);
  REQUIRE_TOOL(have_python_vtk(), "python3-vtk9");
  const fs::path d = rf::test::fresh_temp_dir("rodforge_skin_cli_test", "carotid");
  std::ofstream(d / "project.yaml")
      << "geometry: [{file: " << stl.string() << ", unit: mm}]\n"
      << "materials:\n  vessel: {E: 1.0e6, nu: 0.45, density: 1060}\n"
      << "parts:\n  - {select: '*', name: carotid, role: soft, material: vessel, stations: 20, centerline: skeleton}\n"
      << "supports:\n  - {point: carotid_1.start, type: clamp}\n"
      << "loads:\n  - {type: force, point: carotid_2.end, value: [0.01, 0, 0]}\n"
      << "  - {type: force, point: carotid_3.end, value: [0.01, 0, 0]}\n";
  const auto r = rodforge("run " + (d / "project.yaml").string() + " -q -o " + (d / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string model = rf::test::read_text(d / "out" / "model" / "model.yaml");
  EXPECT_THAT(model, HasSubstr("beams: [carotid_1, carotid_2, carotid_3]"));
  fs::path surface;
  for (const auto& f : fs::directory_iterator(d / "out" / "model" / "parts" / "carotid_1"))
    if (f.path().extension() == ".ply") surface = f.path();
  const auto input = rf::test::assimp_vertices(surface);
  ASSERT_GT(input.size(), 1000u) << surface;
  // The run's first and last surfaces files; the carotid is the only part (its beams have no other surface).
  const std::string pvd = rf::test::read_text(d / "out" / "surfaces.pvd");
  const std::regex file_re("file=\"([^\"]+)\"");
  std::vector<std::string> files;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), file_re); it != std::sregex_iterator(); ++it)
    files.push_back((*it)[1]);
  ASSERT_GE(files.size(), 2u);
  std::string why;
  const auto P0 = vtk_points(d / "out" / files.front(), why);
  ASSERT_EQ(P0.size(), input.size()) << why;
  for (std::size_t i = 0; i < P0.size(); ++i)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(P0[i][k], static_cast<double>(input[i][k])) << "vertex " << i;
  const auto P = vtk_points(d / "out" / files.back(), why);
  ASSERT_EQ(P.size(), input.size()) << why;
  double moved = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(std::isfinite(P[i][k])) << "vertex " << i;
      d2 += (P[i][k] - input[i][k]) * (P[i][k] - input[i][k]);
    }
    moved = std::max(moved, std::sqrt(d2));
  }
  EXPECT_GT(moved, 1e-4);  // the branches bent
  std::cout << "carotid: " << input.size() << " vertices, largest displacement " << moved << " m\n";
}
