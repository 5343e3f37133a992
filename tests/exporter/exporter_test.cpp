// tests/exporter/exporter_test.cpp — deformed geometry (skinning physics) and every output file read back by
// readers nobody here wrote: VTK's XML reader (python3-vtk9), the Khronos glTF validator (npm
// gltf-validator) and assimp.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <nlohmann/json.hpp>

#include "exporter/mesh_writer.hpp"
#include "exporter/result_writer.hpp"
#include "exporter/skin.hpp"
#include "exporter/vtk_writer.hpp"
#include "solver/lie/se3.hpp"
#include "tests/test_utils/compile_yaml.hpp"
#include "tests/test_utils/process.hpp"
#include "tests/test_utils/solve_sample.hpp"
#include "model/compile_model.hpp"
#include "tests/test_utils/skin_checks.hpp"
#include "tests/test_utils/tools.hpp"

namespace fs = std::filesystem;
using namespace rf;
using exporter::SkinPart;

namespace {

constexpr char kBeamAndBody[] = R"(beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 6
    section: {EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 1.0, EI2: 1.0, EI3: 2.0}
rigid_bodies:
  - {name: hand, mass: 1.0, inertia: [0.01, 0.01, 0.01], position: [1.1, 0, 0], attached_to: arm.end}
supports:
  - {point: arm.start, type: clamp}
)";

using test::compile;

// Runs a command; returns its exit code and stdout.
int run(const std::string& cmd, std::string& out) {
  out.clear();
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return -1;
  std::array<char, 65536> buf{};
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int status = ::pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

using test::kNode;
using test::kPython;

fs::path temp_dir(const std::string& name) { return test::fresh_temp_dir("rodforge_exporter_test", name); }

// A closed box mesh around the x axis: `nx` stations from x0 to x1, width w (y) and height h (z).
void box_mesh(double x0, double x1, double w, double h, int nx, std::vector<Vec3>& V,
              std::vector<std::array<std::uint32_t, 3>>& F) {
  const double yz[4][2] = {{w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}, {-w / 2, -h / 2}};
  for (int i = 0; i <= nx; ++i)
    for (auto c : yz) V.emplace_back(x0 + (x1 - x0) * i / nx, c[0], c[1]);
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(nx); ++i)
    for (std::uint32_t j = 0; j < 4; ++j) {
      const std::uint32_t a = 4 * i + j, b = 4 * i + (j + 1) % 4;
      F.push_back({a, b, b + 4});
      F.push_back({a, b + 4, a + 4});
    }
  const auto n = static_cast<std::uint32_t>(4 * nx);
  F.push_back({0, 2, 1});
  F.push_back({0, 3, 2});
  F.push_back({n, n + 1, n + 2});
  F.push_back({n, n + 2, n + 3});
}

using test::place;

}  // namespace

TEST(Skin, UnloadedRunReproducesTheInputMeshesExactly) {
  const solver::Model m = compile(kBeamAndBody);
  std::vector<Vec3> V;
  std::vector<std::array<std::uint32_t, 3>> F;
  box_mesh(0.0, 1.0, 0.05, 0.03, 37, V, F);  // stations that fall between the nodes
  const SkinPart soft = exporter::bind_beam_part(m, 0, "arm_cad", V, F);
  std::vector<Vec3> Vb;
  std::vector<std::array<std::uint32_t, 3>> Fb;
  box_mesh(1.0, 1.2, 0.1, 0.1, 1, Vb, Fb);
  const SkinPart hand = exporter::bind_rigid_part(m, 0, "hand", Vb, Fb);
  const SkinPart tube = exporter::beam_surface(m, 0, {exporter::BeamSection::Kind::Tube, 0.02, 0.015, 0, 0});
  EXPECT_EQ(place(m, soft, m.node_X0), V);
  EXPECT_EQ(place(m, hand, m.node_X0), Vb);
  EXPECT_EQ(place(m, tube, m.node_X0), tube.X_ref);
  // A ground part stays where it is, whatever the nodes do.
  const SkinPart base = exporter::bind_static_part("base", Vb, Fb);
  EXPECT_EQ(place(m, base, m.node_X0), Vb);
  std::vector<SE3> moved = m.node_X0;
  for (auto& X : moved) X = SE3{Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix(), Vec3(0.3, -1, 2)} * X;
  EXPECT_EQ(place(m, base, moved), Vb);
  // Binding: every CAD vertex lies in the section plane of its station.
  for (std::size_t i = 0; i < V.size(); ++i) EXPECT_NEAR(soft.v_local[i].x(), 0.0, 1e-12) << i;
}

// The skin's closed form of H_A exp(s d) (one sincos per vertex) against the general SE(3) exponential, for
// element twists from none through the small-angle series switch (phi = 1e-3) to nearly half a turn.
TEST(Skin, SectionFrameClosedFormMatchesTheExponential) {
  const solver::Model m = compile(kBeamAndBody);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (double scale : {0.0, 1e-9, 1e-5, 2e-4, 1e-3, 5e-3, 0.1, 0.5}) {
    std::vector<SE3> X = m.node_X0;
    for (auto& x : X) {
      Vec6 xi;
      for (int k = 0; k < 6; ++k) xi(k) = scale * unit(rng);
      x = x * lie::exp_se3(xi);
    }
    exporter::ElementFrames ef;
    exporter::compute_element_frames(m, X, ef);
    for (int e = 0; e < m.n_elements; ++e)
      for (double st : {0.0, 1e-3, 0.25, 0.5, 0.9, 1.0}) {
        const SE3 want = exporter::element_frame(ef, e, st), got = exporter::section_frame(ef, e, st);
        EXPECT_LT((got.R - want.R).cwiseAbs().maxCoeff(), 1e-14) << scale << " " << e << " " << st;
        EXPECT_LT((got.p - want.p).cwiseAbs().maxCoeff(), 1e-14) << scale << " " << e << " " << st;
      }
  }
  // and at the series switch itself, on one element turned by phi = 1e-3 (1 - 1e-12) and 1e-3 (1 + 1e-12)
  exporter::ElementFrames ef;
  exporter::compute_element_frames(m, m.node_X0, ef);
  for (double theta : {1e-3 * (1 - 1e-12), 1e-3 * (1 + 1e-12), 3.1}) {
    ef.d[0] << 0.1, 0.2, -0.05, theta * 0.6, 0.0, theta * 0.8;
    exporter::ElementFrames fresh = ef;
    exporter::compute_helix(fresh.H_A[0], fresh.d[0], fresh.helix[0]);
    const SE3 want = exporter::element_frame(fresh, 0, 1.0), got = exporter::section_frame(fresh, 0, 1.0);
    EXPECT_LT((got.R - want.R).cwiseAbs().maxCoeff(), 1e-14) << theta;
    EXPECT_LT((got.p - want.p).cwiseAbs().maxCoeff(), 1e-14) << theta;
  }
}

TEST(Skin, PureRigidMotionMovesEveryVertexByThatMotion) {
  const solver::Model m = compile(kBeamAndBody);
  const exporter::Skin skin = exporter::default_skin(m, {{exporter::BeamSection::Kind::Rectangle, 0, 0, 0.04, 0.02}});
  std::vector<Vec3> Vb;
  std::vector<std::array<std::uint32_t, 3>> Fb;
  box_mesh(1.0, 1.2, 0.1, 0.1, 1, Vb, Fb);
  const SkinPart hand = exporter::bind_rigid_part(m, 0, "hand", Vb, Fb);
  Vec6 xi;
  xi << 0.3, -1.2, 0.7, 0.9, -0.4, 2.1;  // a large rotation (2.35 rad) and translation
  const SE3 G = lie::exp_se3(xi);
  std::vector<SE3> X(m.node_X0.size());
  for (std::size_t n = 0; n < X.size(); ++n) X[n] = G * m.node_X0[n];
  for (const SkinPart* part : {&skin.parts[0], &hand}) {
    const std::vector<Vec3> x = place(m, *part, X);
    ASSERT_EQ(x.size(), part->X_ref.size());
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_LT((x[i] - G.act(part->X_ref[i])).norm(), 1e-13) << i;
  }
}

TEST(Skin, RollUpMapsTheBarOntoTheAnalyticCircle) {
  const auto solved = test::solve_file(test::source_path("samples/benchmarks/cantilever_rollup.yaml"));
  const solver::Model& m = solved.model;
  std::vector<Vec3> V;
  std::vector<std::array<std::uint32_t, 3>> F;
  const double w = 0.04, h = 0.02;
  box_mesh(0.0, 1.0, w, h, 200, V, F);
  const SkinPart bar = exporter::bind_beam_part(m, 0, "bar", V, F);
  const std::vector<Vec3> x = place(m, bar, solved.result.X_WN);
  // Exact roll-up: the section at arc length s is rotated about y by kappa s, kappa = M / EI = -2 pi / L;
  // the centreline is (sin(kappa s) / kappa, 0, (cos(kappa s) - 1) / kappa).
  const double kappa = -2.0 * M_PI;
  double worst = 0.0;
  for (std::size_t i = 0; i < V.size(); ++i) {
    const double s = V[i].x(), a = kappa * s;
    const Vec3 c(std::sin(a) / kappa, 0.0, (std::cos(a) - 1.0) / kappa);
    Mat3 Ry;
    Ry << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
    const Vec3 exact = c + Ry * Vec3(0.0, V[i].y(), V[i].z());
    worst = std::max(worst, (x[i] - exact).norm());
  }
  // Stated tolerance: 1e-6 L (the element reproduces constant curvature exactly; what is left is the
  // solver's convergence tolerance and the bar's axial strain N/EA = 0 here).
  EXPECT_LT(worst, 1e-6) << "largest vertex error " << worst << " m";
}

TEST(Skin, SaveAndLoadRoundTrip) {
  const solver::Model m = compile(kBeamAndBody);
  exporter::Skin skin = exporter::default_skin(m);
  const fs::path d = temp_dir("skin");
  // Version 2 (a file without ground parts is laid out as version 3 is) is still read.
  exporter::save_skin(d / "skin.rfskin", skin);
  std::string bytes = rf::test::read_text(d / "skin.rfskin");
  ASSERT_EQ(bytes.substr(0, 8), std::string("RFSKIN3\n"));
  bytes[6] = '2';
  std::ofstream(d / "v2.rfskin", std::ios::binary) << bytes;
  EXPECT_EQ(exporter::load_skin(d / "v2.rfskin").parts[0].X_ref, skin.parts[0].X_ref);
  std::vector<Vec3> Vb;
  std::vector<std::array<std::uint32_t, 3>> Fb;
  box_mesh(-0.2, 0.0, 0.1, 0.1, 1, Vb, Fb);
  skin.parts.push_back(exporter::bind_static_part("base", Vb, Fb));
  exporter::save_skin(d / "skin.rfskin", skin);
  const exporter::Skin back = exporter::load_skin(d / "skin.rfskin");
  ASSERT_EQ(back.parts.size(), skin.parts.size());
  EXPECT_EQ(back.parts[0].name, "arm");
  EXPECT_EQ(back.parts[0].X_ref, skin.parts[0].X_ref);
  EXPECT_EQ(back.parts[0].F, skin.parts[0].F);
  EXPECT_EQ(back.parts[0].v_s, skin.parts[0].v_s);
  EXPECT_EQ(back.parts[1].kind, SkinPart::Kind::Static);
  EXPECT_EQ(back.parts[1].name, "base");
  EXPECT_EQ(place(m, back.parts[1], m.node_X0), Vb);
  // A ground part in a version 2 file is corrupt (version 2 had none).
  bytes = rf::test::read_text(d / "skin.rfskin");
  bytes[6] = '2';
  std::ofstream(d / "v2_static.rfskin", std::ios::binary) << bytes;
  EXPECT_THROW(exporter::load_skin(d / "v2_static.rfskin"), std::runtime_error);
  std::ofstream(d / "bad.rfskin") << "not a skin";
  EXPECT_THROW(exporter::load_skin(d / "bad.rfskin"), std::runtime_error);
}

TEST(Skin, EquivalentSectionFromStiffness) {
  const solver::Model m = compile(kBeamAndBody);
  // EI = (1 + 2) / 2, EA = 1e4: r = 2 sqrt(EI / EA).
  EXPECT_NEAR(exporter::equivalent_section(m, 0).radius, 2.0 * std::sqrt(1.5 / 1.0e4), 1e-15);
}

// ---- a whole run through ResultWriter, read back by the real readers
class WrittenRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(temp_dir("run"));
    solved_ = new test::Solved(test::solve_file(test::source_path("samples/benchmarks/cantilever_rollup.yaml")));
    const solver::Model& m = solved_->model;
    exporter::WriterOptions o;
    o.mesh_formats = exporter::mesh_formats();
    o.rings_per_element = 3;
    exporter::ResultWriter w(m, *dir_, o);
    last_ = new std::vector<std::vector<Eigen::Vector3f>>();
    // Frames: the reference, half the roll-up (from a re-solve would be costly: interpolate nodes on the
    // group instead), and the solution.
    std::vector<SE3> half(m.n_nodes);
    for (int n = 0; n < m.n_nodes; ++n)
      half[n] = m.node_X0[n] * lie::exp_se3(0.5 * lie::log_se3(m.node_X0[n].inverse() * solved_->result.X_WN[n]));
    std::vector<Vec6> zero(m.n_elements, Vec6::Zero());
    int step = 0;
    for (const std::vector<SE3>* X : {&m.node_X0, static_cast<const std::vector<SE3>*>(&half), static_cast<const std::vector<SE3>*>(&solved_->result.X_WN)}) {
      exporter::FrameData f;
      f.step = step;
      f.time = 0.5 * step;
      f.X_WN = X;
      f.elem_strain = &zero;
      f.elem_stress = &zero;
      w.write_frame(f, step == 2);
      ++step;
    }
    exporter::ElementFrames ef;
    exporter::compute_element_frames(m, solved_->result.X_WN, ef);
    F_ = new std::vector<std::array<std::uint32_t, 3>>(w.skin().parts.at(0).F);
    for (const auto& p : w.skin().parts) {
      last_->emplace_back();
      exporter::place_part(p, solved_->result.X_WN, ef, last_->back());
    }
    exporter::RunSummary run;
    run.status = "converged";
    run.analysis = "static";
    run.X_WN = solved_->result.X_WN;
    w.finish(run);
  }
  static void TearDownTestSuite() {
    delete solved_;
    delete last_;
    delete dir_;
    delete F_;
  }
  static fs::path* dir_;
  static test::Solved* solved_;
  static std::vector<std::vector<Eigen::Vector3f>>* last_;  // skinned positions of the last frame
  static std::vector<std::array<std::uint32_t, 3>>* F_;       // triangles of the first part
};
std::vector<std::array<std::uint32_t, 3>>* WrittenRun::F_ = nullptr;
fs::path* WrittenRun::dir_ = nullptr;
test::Solved* WrittenRun::solved_ = nullptr;
std::vector<std::vector<Eigen::Vector3f>>* WrittenRun::last_ = nullptr;

TEST_F(WrittenRun, ParaViewSeriesReadByVtk) {
  REQUIRE_TOOL(test::have_python_vtk(), "python3-vtk9 (/usr/bin/python3 -c 'import vtk')");
  std::string out;
  const std::string script = test::source_path("tests/exporter/read_vtk.py").string();
  const int rc = run(kPython + " " + script + " --values " + (*dir_ / "beams.pvd").string() + " " +
                         (*dir_ / "surfaces.pvd").string() + " 2>/dev/null",
                     out);
  const auto j = nlohmann::json::parse(out);
  ASSERT_EQ(rc, 0) << j["errors"].dump(1);
  ASSERT_EQ(j["files"].size(), 6u);  // 3 frames of beams, 3 of surfaces
  const auto& beam = j["files"][2];
  EXPECT_EQ(beam["points"], 11);  // 10 elements
  EXPECT_EQ(beam["cells"], 10);
  EXPECT_EQ(beam["time"], 1.0);
  for (const char* a : {"displacement", "rotation", "strain", "curvature", "section_force", "section_moment",
                        "axial_stress", "bending_stress", "max_stress"})
    EXPECT_TRUE(beam["point_data"].contains(a)) << a;
  // The tip closes the circle: back at the root, displacement (-1, 0, 0), rotation angle 2 pi ~ 0.
  const auto& tip = beam["point_data"]["displacement"]["values"][10];
  EXPECT_NEAR(tip[0].get<double>(), -1.0, 1e-6);
  EXPECT_NEAR(tip[2].get<double>(), 0.0, 1e-6);
  const auto& surf = j["files"][5];
  std::size_t nv = 0;
  for (const auto& p : *last_) nv += p.size();
  ASSERT_EQ(surf["points"].get<std::size_t>(), nv);
  EXPECT_EQ(surf["cell_types"], nlohmann::json::array({5}));
  std::size_t i = 0;
  for (const auto& p : *last_)
    for (const auto& v : p) {
      for (int k = 0; k < 3; ++k) ASSERT_EQ(surf["xyz"][i][k].get<double>(), static_cast<double>(v[k])) << i;
      ++i;
    }
  // The reference frame: zero displacement everywhere.
  EXPECT_EQ(j["files"][3]["point_data"]["displacement"]["range"][1], 0.0);
}

// A surface piece in zlib blocks, large enough for several blocks per array (1 MiB each), some arrays
// pre-compressed (as the series does for the cells) and the rest stored: VTK reads back every value.
TEST(VtuZlib, MultiBlockCompressedPieceReadBackByVtk) {
  REQUIRE_TOOL(test::have_python_vtk(), "python3-vtk9 (/usr/bin/python3 -c 'import vtk')");
  const std::size_t nv = 90000, nc = 100000;  // points 1.08 MB, connectivity 1.2 MB: two blocks each
  std::vector<float> pts(3 * nv), disp(3 * nv);
  for (std::size_t i = 0; i < 3 * nv; ++i) pts[i] = static_cast<float>(i % 1013) * 0.25f, disp[i] = -pts[i];
  std::vector<std::int32_t> conn(3 * nc), offsets(nc), part(nv);
  std::vector<std::uint8_t> types(nc, 5);
  long long checksum = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    for (int k = 0; k < 3; ++k) {
      conn[3 * c + k] = static_cast<std::int32_t>((c * 7 + k * 13) % nv);
      checksum += static_cast<long long>(c % 7 + 1) * (k + 1) * conn[3 * c + k];
    }
    offsets[c] = static_cast<std::int32_t>(3 * (c + 1));
  }
  for (std::size_t i = 0; i < nv; ++i) part[i] = static_cast<std::int32_t>(i % 3);
  const std::string conn_z = exporter::zlib_blocks(conn.data(), conn.size() * 4, 6);
  const std::string offsets_z = exporter::zlib_blocks(offsets.data(), offsets.size() * 4, 6);
  EXPECT_LT(conn_z.size(), conn.size() * 4);
  exporter::VtuPiece pc;
  pc.zlib = true;
  pc.n_points = nv;
  pc.points = pts.data();
  pc.n_cells = nc;
  pc.connectivity = conn.data();
  pc.connectivity_zlib = &conn_z;
  pc.offsets = offsets.data();
  pc.offsets_zlib = &offsets_z;
  pc.types = types.data();  // stored
  pc.point_data = {{"displacement", "Float32", 3, disp.data(), nv, {}}, {"part", "Int32", 1, part.data(), nv, {}}};
  const fs::path dir = temp_dir("vtu_zlib");
  exporter::write_vtu(dir / "big.vtu", pc);
  std::string out;
  const int rc = run(kPython + " " + test::source_path("tests/exporter/read_vtk.py").string() + " --values " +
                         (dir / "big.vtu").string() + " 2>/dev/null",
                     out);
  const auto j = nlohmann::json::parse(out);
  ASSERT_EQ(rc, 0) << j["errors"].dump(1);
  const auto& f = j["files"][0];
  ASSERT_EQ(f["points"].get<std::size_t>(), nv);
  ASSERT_EQ(f["cells"].get<std::size_t>(), nc);
  EXPECT_EQ(f["cell_types"], nlohmann::json::array({5}));
  EXPECT_EQ(f["connectivity_checksum"].get<long long>(), checksum);
  for (std::size_t i = 0; i < nv; i += 997)
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(f["xyz"][i][k].get<double>(), pts[3 * i + k]) << i;
      ASSERT_EQ(f["point_data"]["displacement"]["values"][i][k].get<double>(), disp[3 * i + k]) << i;
    }
  EXPECT_EQ(f["point_data"]["part"]["values"][nv - 1][0].get<double>(), static_cast<double>((nv - 1) % 3));
}

TEST_F(WrittenRun, GltfFilesPassTheKhronosValidator) {
  REQUIRE_TOOL(test::have_gltf_validator(), "node and tools/node_modules/gltf-validator (npm ci in tools/)");
  std::string files;
  for (const auto& e : fs::recursive_directory_iterator(*dir_))
    if (e.path().extension() == ".glb" || e.path().extension() == ".gltf") files += " " + e.path().string();
  std::string out;
  const int rc = run(kNode + " " + test::source_path("tools/validate_gltf.js").string() + files, out);
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(rc, 0) << j.dump(1);
  EXPECT_EQ(j.size(), 1u + 2u * 3u);  // animation.glb, 3 frames of .glb and of .gltf
  for (const auto& r : j) EXPECT_EQ(r["errors"], 0) << r.dump(1);
}

TEST_F(WrittenRun, AnimationHoldsEveryFrameAsAMorphTarget) {
  std::ifstream in(*dir_ / "animation.glb", std::ios::binary);
  std::uint32_t head[5];
  in.read(reinterpret_cast<char*>(head), sizeof head);
  ASSERT_EQ(head[0], 0x46546C67u);
  std::string js(head[3], ' ');
  in.read(js.data(), head[3]);
  const auto j = nlohmann::json::parse(js);
  EXPECT_EQ(j["meshes"][0]["name"], "strip");
  EXPECT_EQ(j["meshes"][0]["primitives"][0]["targets"].size(), 3u);
  EXPECT_EQ(j["animations"][0]["channels"][0]["target"]["path"], "weights");
  EXPECT_EQ(j["accessors"][j["animations"][0]["samplers"][0]["input"].get<int>()]["max"][0], 4.0f);  // 4 s for lambda 0..1
}

TEST_F(WrittenRun, MeshesReadByAssimpWithNamesAndVertexOrder) {
  const auto& part = (*last_)[0];
  for (const std::string fmt : {"obj", "ply", "stl", "3mf", "glb", "gltf"}) {
    Assimp::Importer imp;
    const fs::path f = *dir_ / "meshes" / fmt / ("frame_000002." + fmt);
    const aiScene* s = imp.ReadFile(f.string(), 0);
    ASSERT_TRUE(s) << fmt << ": " << imp.GetErrorString();
    ASSERT_GE(s->mNumMeshes, 1u) << fmt;
    const aiMesh* am = s->mMeshes[0];
    const auto& F = *F_;
    // 3MF: millimetres, 6 significant digits (assimp's writer).
    const float scale = fmt == "3mf" ? 1e-3f : 1.0f, tol = fmt == "3mf" ? 2e-6f : 1e-6f;
    auto vec = [scale](const aiVector3D& v) -> Eigen::Vector3f { return Eigen::Vector3f(v.x, v.y, v.z) * scale; };
    // Geometry and triangle order, whatever the importer does with shared vertices.
    ASSERT_EQ(am->mNumFaces, F.size()) << fmt;
    for (std::size_t t = 0; t < F.size(); ++t)
      for (int k = 0; k < 3; ++k)
        ASSERT_LT((vec(am->mVertices[am->mFaces[t].mIndices[k]]) - part[F[t][k]]).norm(), tol) << fmt << " triangle " << t << " corner " << k << " index " << F[t][k] << ": read " << vec(am->mVertices[am->mFaces[t].mIndices[k]]).transpose() << ", placed " << part[F[t][k]].transpose();
    if (fmt == "obj" || fmt == "gltf" || fmt == "glb") {  // (STL, PLY and assimp's 3MF have no part names)
      bool named = false;  // the part's name survives (mesh or node name)
      for (unsigned k = 0; k < s->mNumMeshes; ++k) named |= std::string(s->mMeshes[k]->mName.C_Str()) == "strip";
      std::function<void(const aiNode*)> walk = [&](const aiNode* n) {
        named |= std::string(n->mName.C_Str()) == "strip";
        for (unsigned c = 0; c < n->mNumChildren; ++c) walk(n->mChildren[c]);
      };
      walk(s->mRootNode);
      EXPECT_TRUE(named) << fmt;
    }
    if (fmt == "stl") {  // no shared vertices in STL: three per triangle
      EXPECT_EQ(am->mNumVertices, 3 * F.size());
      continue;
    }
    if (fmt == "obj") {  // assimp's OBJ reader unshares vertices: check the order of the file's v lines
      std::ifstream in(f);
      std::string line;
      std::size_t i = 0;
      while (std::getline(in, line))
        if (line.rfind("v ", 0) == 0) {
          std::istringstream ls(line.substr(2));
          Eigen::Vector3f v;
          ls >> v.x() >> v.y() >> v.z();
          ASSERT_LT(i, part.size());
          ASSERT_LT((v - part[i]).norm(), 1e-6f) << "obj v line " << i;
          ++i;
        }
      EXPECT_EQ(i, part.size());
      continue;
    }
    ASSERT_EQ(am->mNumVertices, part.size()) << fmt;
    for (std::size_t i = 0; i < part.size(); ++i)
      ASSERT_LT((vec(am->mVertices[i]) - part[i]).norm(), tol) << fmt << " vertex " << i;
  }
}
