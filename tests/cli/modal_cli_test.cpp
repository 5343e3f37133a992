// tests/cli/modal_cli_test.cpp — `rodforge solve` of a modal analysis end to end: tables/modes.csv and
// mode_shapes.csv, summary.json's "modes", against the closed forms of the Euler-Bernoulli cantilever
// (samples/benchmarks/cantilever_modes.yaml) and of the pinned-pinned beam under axial tension (about: static).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/test_utils/paths.hpp"
#include "tests/test_utils/process.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

using Rows = std::vector<std::map<std::string, std::string>>;

fs::path modal_temp_dir(const std::string& name) { return rf::test::fresh_temp_dir("rodforge_modal_cli_test", name); }

double number(const std::map<std::string, std::string>& row, const std::string& column) {
  return std::strtod(row.at(column).c_str(), nullptr);
}

// Share of mode `mode`'s squared world translation along axis c (0 x, 1 y, 2 z) in tables/mode_shapes.csv.
double translation_share(const Rows& shapes, int mode, int c) {
  const char* u[3] = {"ux", "uy", "uz"};
  double along = 0.0, all = 0.0;
  for (const auto& row : shapes) {
    if (std::stoi(row.at("mode")) != mode) continue;
    for (int k = 0; k < 3; ++k) {
      const double v = number(row, u[k]);
      all += v * v;
      if (k == c) along += v * v;
    }
  }
  return all > 0.0 ? along / all : 0.0;
}

// Angular frequencies of the modes whose translation is mostly along axis c, in the order of modes.csv.
std::vector<double> family(const Rows& modes, const Rows& shapes, int c) {
  std::vector<double> w;
  for (const auto& row : modes)
    if (translation_share(shapes, std::stoi(row.at("mode")), c) > 0.5) w.push_back(number(row, "angular_frequency"));
  return w;
}

// A GLB's JSON chunk and BIN chunk (glTF 2.0, section 4.4 "Binary glTF layout").
struct ModalGlb {
  nlohmann::json doc;
  std::string bin;
};
ModalGlb read_mode_glb(const fs::path& f) {
  const std::string all = rf::test::read_text(f);
  ModalGlb g;
  std::uint32_t head[5];
  if (all.size() < 28) return g;
  std::memcpy(head, all.data(), 20);
  EXPECT_EQ(head[0], 0x46546C67u);  // "glTF"
  EXPECT_EQ(head[2], all.size());
  g.doc = nlohmann::json::parse(all.substr(20, head[3]));
  std::uint32_t bin_head[2];
  std::memcpy(bin_head, all.data() + 20 + head[3], 8);
  EXPECT_EQ(bin_head[1], 0x004E4942u);  // "BIN"
  g.bin = all.substr(20 + head[3] + 8, bin_head[0]);
  return g;
}

// The VEC3 floats of accessor `a` as points.
std::vector<Eigen::Vector3d> mode_glb_points(const ModalGlb& g, int a) {
  const auto& acc = g.doc["accessors"][a];
  const auto& view = g.doc["bufferViews"][acc["bufferView"].get<int>()];
  const std::size_t n = acc["count"].get<std::size_t>();
  std::vector<float> v(3 * n);
  std::memcpy(v.data(), g.bin.data() + view["byteOffset"].get<std::size_t>(), v.size() * 4);
  std::vector<Eigen::Vector3d> p(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = Eigen::Vector3d(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  return p;
}

// Cantilever roots beta_n L of cos(bL) cosh(bL) = -1 (Blevins, Formulas for Natural Frequency and Mode Shape,
// 1979, table 8-1).
constexpr double kClampedFree[3] = {1.8751040687, 4.6940911330, 7.8547574382};

}  // namespace

TEST(ModalCli, CantileverSampleGivesTheEulerBernoulliFrequencies) {
  const fs::path out = modal_temp_dir("cantilever");
  const std::string sample = rf::test::source_path("samples/benchmarks/cantilever_modes.yaml").string();
  const rf::test::ProcessResult r = rf::test::run_rodforge("solve " + sample + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("6 modes about the reference state"));
  const std::string modes_text = rf::test::read_text(out / "tables" / "modes.csv");
  EXPECT_EQ(modes_text.substr(0, modes_text.find('\n')),
            "mode,kind,frequency,angular_frequency,growth_rate,eigenvalue,damping_ratio,damped_frequency,"
            "damped_angular_frequency,natural_angular_frequency,overdamped,modal_mass,modal_inertia,participation_x,"
            "participation_y,participation_z,participation_rx,participation_ry,participation_rz,effective_mass_x,"
            "effective_mass_y,effective_mass_z,effective_mass_rx,effective_mass_ry,effective_mass_rz");
  const Rows modes = rf::test::read_csv(out / "tables" / "modes.csv");
  const Rows shapes = rf::test::read_csv(out / "tables" / "mode_shapes.csv");
  ASSERT_EQ(modes.size(), 6u);
  ASSERT_EQ(shapes.size(), 6u * 41u);  // 41 nodes per mode
  // f_n = (beta_n L)^2 / (2 pi L^2) sqrt(EI / mu), EI = E h^4 / 12, mu = rho h^2 (the sample's steel bar). Each
  // frequency twice: bending along y and along z of the square section. The discrete beam (lumped mass, constant
  // strain per element) is below the closed form by O(h^2), 1.7e-4 to 3.4e-4 at 40 elements for a shear-stiff
  // section (tests/solver/modal_analysis_test.cpp); the real section's shear and rotary inertia (Timoshenko) lower
  // it further. Measured: -2.44e-4, -6.99e-4, -9.28e-4 (the two of a pair equal to 1e-14).
  const double EI = 2.1e11 * std::pow(0.01, 4) / 12.0, mu = 7850.0 * 0.01 * 0.01;
  const double bound[3] = {2.5e-4, 7.1e-4, 9.5e-4};
  for (size_t i = 0; i < modes.size(); ++i) {
    const int n = static_cast<int>(i / 2);
    EXPECT_EQ(std::stoi(modes[i].at("mode")), static_cast<int>(i) + 1);
    EXPECT_EQ(modes[i].at("kind"), "regular");
    const double f = (kClampedFree[n] * kClampedFree[n]) / (2.0 * M_PI) * std::sqrt(EI / mu);
    const double e = number(modes[i], "frequency") / f - 1.0;
    EXPECT_LT(e, 0.0) << "mode " << i + 1;
    EXPECT_LT(std::abs(e), bound[n]) << "mode " << i + 1 << " error " << e;
    EXPECT_DOUBLE_EQ(number(modes[i], "angular_frequency"), 2.0 * M_PI * number(modes[i], "frequency"));
    // A bending mode: no translation along the beam.
    EXPECT_LT(translation_share(shapes, static_cast<int>(i) + 1, 0), 1e-6) << "mode " << i + 1;
  }
  for (int n = 0; n < 3; ++n) {
    // A pair spans the bending along y and along z (in any two orthogonal directions of the square section): its
    // shares of translation along y add up to 1, and so do those along z.
    for (int c : {1, 2})
      EXPECT_NEAR(translation_share(shapes, 2 * n + 1, c) + translation_share(shapes, 2 * n + 2, c), 1.0, 1e-6);
    // Effective mass of a cantilever's bending mode, m_n / (mu L) = 4 sigma_n^2 / (beta_n L)^2 with sigma_n =
    // 0.7341, 1.0185, 0.9992 (Blevins 1979, table 8-1): 0.6131, 0.1883, 0.0647 of the mass in the mode's
    // direction. Measured (y and z of the pair together): -3.3e-4, -3.2e-4, -1.08e-3.
    const double sigma[3] = {0.7340955137, 1.0184673453, 0.9992244967};
    double effective = 0.0;
    for (int k : {2 * n, 2 * n + 1})
      effective += number(modes[k], "effective_mass_y") + number(modes[k], "effective_mass_z");
    const double expected = 2.0 * 4.0 * sigma[n] * sigma[n] / (kClampedFree[n] * kClampedFree[n]) * mu * 1.0;
    EXPECT_NEAR(effective / expected, 1.0, n < 2 ? 3.5e-4 : 1.1e-3) << "mode pair " << n + 1;
  }
  // The clamped node does not move.
  for (const auto& row : shapes)
    if (row.at("node") == shapes.front().at("node"))
      for (const char* c : {"ux", "uy", "uz", "rx", "ry", "rz"}) EXPECT_EQ(number(row, c), 0.0) << c;

  const auto j = nlohmann::json::parse(rf::test::read_text(out / "summary.json"));
  EXPECT_EQ(j["status"], "converged");
  EXPECT_EQ(j["analysis"], "modal");
  const auto& m = j["modes"];
  EXPECT_EQ(m["about"], "reference");
  EXPECT_EQ(m["count"], 6);
  EXPECT_EQ(m["n_dof"], 240);  // 40 free nodes x 6
  EXPECT_EQ(m["redundant_constraints"], 0);
  EXPECT_EQ(m["method"], "shift-invert");
  ASSERT_EQ(m["frequencies"].size(), 6u);
  for (size_t i = 0; i < 6; ++i)  // the same numbers as the table, exactly
    EXPECT_EQ(m["frequencies"][i].get<double>(), number(modes[i], "frequency")) << i;
  EXPECT_LT(m["residual"].get<double>(), 1e-12);
  // The reference state is the one stored frame.
  EXPECT_TRUE(fs::exists(out / "tables" / "nodes.csv"));
  // The ParaView series of the modes: one file per mode, listed by modes.pvd with the mode's number as timestep.
  const std::string pvd = rf::test::read_text(out / "modes.pvd");
  for (int i = 1; i <= 6; ++i) {
    const std::string file = "vtk/modes_00000" + std::to_string(i) + ".vtu";
    EXPECT_TRUE(fs::exists(out / file)) << file;
    EXPECT_THAT(pvd, HasSubstr("file=\"" + file + "\"")) << pvd;
  }
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

// A pinned-pinned beam (L = 1 m, EI3 = 1 N m^2 for bending along y, EI2 = 2 along z, mu = 1 kg/m, 80 elements):
// a universal joint to the ground at the start (twist held), a spherical joint at the end to a slider on a
// prismatic joint along x, pulled by a force T along x.
std::string pinned_beam(double T, const std::string& about) {
  return "beams:\n"
         "  - {name: rod, start: [0, 0, 0], end: [1, 0, 0], elements: 80,\n"
         "     section: {EA: 1.0e8, GA2: 1.0e6, GA3: 1.0e6, GJ: 1.0, EI2: 2.0, EI3: 1.0, mass_per_length: 1.0,\n"
         "               rotary_inertia: [2.0e-7, 1.0e-7, 1.0e-7]}}\n"
         "rigid_bodies:\n"
         "  - {name: slider, mass: 0.01, inertia: [1.0e-6, 1.0e-6, 1.0e-6], position: [1, 0, 0]}\n"
         "joints:\n"
         "  - {name: start_pin, type: universal, a: ground, b: rod.start, axis: [1, 0, 0], x_axis: [0, 1, 0]}\n"
         "  - {name: end_pin, type: spherical, a: slider, b: rod.end}\n"
         "  - {name: slide, type: prismatic, a: ground, b: slider, axis: [1, 0, 0]}\n" +
         (T != 0.0 ? "loads:\n  - {type: force, point: slider, value: [" + std::to_string(T) + ", 0, 0]}\n" : "") +
         "analysis: {type: modal, modes: 6, about: " + about + "}\n";
}

TEST(ModalCli, PinnedBeamUnderTensionStiffensAsTheStringBeamFormula) {
  // omega_n^2 = ((n pi / L)^4 EI + (n pi / L)^2 T) / mu (Euler-Bernoulli beam under axial tension T, simply
  // supported; Rao, Vibration of Continuous Systems, 2007, 11.7). About the reference state (T = 0) and about the
  // static equilibrium under T = 10 N (the geometric stiffness of the pre-stress and of the dead load).
  std::map<double, std::vector<double>> y, z;  // T -> angular frequencies along y and z
  for (const double T : {0.0, 10.0}) {
    const fs::path d = modal_temp_dir(T == 0.0 ? "pinned_free" : "pinned_tension");
    const fs::path model = d / "model.yaml";
    std::ofstream(model) << pinned_beam(T, T == 0.0 ? "reference" : "static");
    const rf::test::ProcessResult r =
        rf::test::run_rodforge("solve " + model.string() + " -q --outputs csv -o " + (d / "out").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Rows modes = rf::test::read_csv(d / "out" / "tables" / "modes.csv");
    const Rows shapes = rf::test::read_csv(d / "out" / "tables" / "mode_shapes.csv");
    y[T] = family(modes, shapes, 1);
    z[T] = family(modes, shapes, 2);
    ASSERT_EQ(y[T].size(), 3u) << T;
    ASSERT_EQ(z[T].size(), 3u) << T;
    const auto j = nlohmann::json::parse(rf::test::read_text(d / "out" / "summary.json"));
    EXPECT_EQ(j["status"], "converged");
    EXPECT_EQ(j["modes"]["about"], T == 0.0 ? "reference" : "static");
    EXPECT_EQ(j["modes"]["n_dof"], 81 * 6 + 6 - (4 + 3 + 5));  // joint rows: universal 4, spherical 3, prismatic 5
    if (T != 0.0) EXPECT_GE(j["steps"].get<int>(), 1);
  }
  // Relative errors in omega^2 of the discrete beam: above the closed form by O(h^2) (lumped mass, constant strain
  // per element), 1.2e-4 n^2 at 80 elements as the core's tests measured the Euler load
  // (tests/solver/modal_analysis_test.cpp). Measured here: 1.18e-4, 4.71e-4, 1.06e-3 along y without tension, less
  // along z and under tension.
  for (const double T : {0.0, 10.0}) {
    for (int k = 0; k < 3; ++k) {
      const double kn = (k + 1) * M_PI, bound = 1.2e-4 * (k + 1) * (k + 1);
      const double ey = y[T][k] * y[T][k] / (std::pow(kn, 4) * 1.0 + kn * kn * T) - 1.0;
      const double ez = z[T][k] * z[T][k] / (std::pow(kn, 4) * 2.0 + kn * kn * T) - 1.0;
      EXPECT_LT(std::abs(ey), bound) << "T " << T << " mode " << k + 1 << " along y: " << ey;
      EXPECT_LT(std::abs(ez), bound) << "T " << T << " mode " << k + 1 << " along z: " << ez;
    }
  }
  // The shift the tension makes, (omega_n(T) / omega_n(0))^2 = 1 + T / ((n pi / L)^2 EI): the tension's part of
  // omega^2 has a smaller discretisation error than the bending part, so the ratio is below the closed form by about
  // the bending part's error times the tension's share (measured 1.20e-4 along y, 5.5e-5 along z, for n = 1 to 3).
  for (int k = 0; k < 3; ++k) {
    const double kn = (k + 1) * M_PI;
    EXPECT_NEAR(std::pow(y[10.0][k] / y[0.0][k], 2), 1.0 + 10.0 / (kn * kn * 1.0), 1.25e-4) << "mode " << k + 1;
    EXPECT_NEAR(std::pow(z[10.0][k] / z[0.0][k], 2), 1.0 + 10.0 / (kn * kn * 2.0), 6e-5) << "mode " << k + 1;
  }
}

TEST(ModalCli, OutputsWithoutCsvWriteNoModeTables) {
  const fs::path out = modal_temp_dir("no_tables");
  const std::string sample = rf::test::source_path("samples/benchmarks/cantilever_modes.yaml").string();
  const rf::test::ProcessResult r = rf::test::run_rodforge("solve " + sample + " -q --outputs vtk -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / "tables" / "modes.csv"));
  EXPECT_FALSE(fs::exists(out / "tables" / "mode_shapes.csv"));
  EXPECT_TRUE(fs::exists(out / "modes.pvd"));
  const auto j = nlohmann::json::parse(rf::test::read_text(out / "summary.json"));
  EXPECT_EQ(j["modes"]["count"], 6);  // summary.json is always written
}

TEST(ModalCli, EachModeIsAnAnimatedGlbOfTheSkinMovedThroughTheExponentialMap) {
  // The cantilever sample's beam surface (generated from its section) in modes/mode_NN.glb: 33 morph targets, a
  // cycle sin(2 pi k / 32). The tip's end face moves as a rigid section (the helicoidal interpolation of poses
  // X exp(a phi), rotations through the exponential map): its vertices keep their distances, where displacing
  // them linearly by the mode's rotation theta would stretch the face by sqrt(1 + theta^2) - 1 (1 % here, theta = 0.14
  // rad).
  const fs::path out = modal_temp_dir("animations");
  const std::string sample = rf::test::source_path("samples/benchmarks/cantilever_modes.yaml").string();
  const rf::test::ProcessResult r = rf::test::run_rodforge("solve " + sample + " -q -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (int i = 1; i <= 6; ++i) EXPECT_TRUE(fs::exists(out / "modes" / ("mode_0" + std::to_string(i) + ".glb"))) << i;
  const ModalGlb g = read_mode_glb(out / "modes" / "mode_01.glb");
  const auto& primitive = g.doc["meshes"][0]["primitives"][0];
  ASSERT_EQ(primitive["targets"].size(), 33u);
  const std::vector<Eigen::Vector3d> base = mode_glb_points(g, primitive["attributes"]["POSITION"].get<int>());
  double x_max = -1e300;
  for (const auto& p : base) x_max = std::max(x_max, p.x());
  std::vector<int> face;
  for (int i = 0; i < static_cast<int>(base.size()); ++i)
    if (base[i].x() > x_max - 1e-6) face.push_back(i);
  ASSERT_GE(face.size(), 4u);
  // Frame 0 is the state (sin 0); frame 8 the largest excursion: the tip by 10 % of the model size (1 m).
  for (const int k : {0, 8, 24}) {
    const std::vector<Eigen::Vector3d> d = mode_glb_points(g, primitive["targets"][k]["POSITION"].get<int>());
    double tip = 0.0;
    for (int i : face) tip = std::max(tip, d[i].norm());
    if (k == 0) {
      EXPECT_EQ(tip, 0.0);
      continue;
    }
    EXPECT_NEAR(tip, 0.1, 0.01) << "frame " << k;
    for (int i : face)
      for (int j : face) {
        const double before = (base[i] - base[j]).norm(), after = (base[i] + d[i] - base[j] - d[j]).norm();
        EXPECT_NEAR(after, before, 1e-6) << "frame " << k << " vertices " << i << ", " << j;
      }
  }
  // The report's modes section: the frequency table, a picture per mode (up to four) and the animations' links.
  const std::string html = rf::test::read_text(out / "report.html");
  EXPECT_THAT(html, HasSubstr("<h2>Modes</h2>"));
  const Rows modes = rf::test::read_csv(out / "tables" / "modes.csv");
  for (int i = 1; i <= 4; ++i) {
    EXPECT_THAT(html, HasSubstr("mode " + std::to_string(i) + ": ")) << i;
    EXPECT_THAT(html, HasSubstr("<a href=\"modes/mode_0" + std::to_string(i) + ".glb\">")) << i;
  }
  EXPECT_THAT(html, ::testing::Not(HasSubstr("mode 5: ")));  // pictures of the first four only
  char f1[32];
  std::snprintf(f1, sizeof f1, "%.6g", number(modes[0], "frequency"));
  EXPECT_THAT(html, HasSubstr("<td>" + std::string(f1) + "</td>"));
  size_t svgs = 0;
  for (size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1)) ++svgs;
  EXPECT_GE(svgs, 4u);
}

TEST(ModalCli, DampedHingeReportsItsDampingRatioInTheTableAndSummary) {
  // A 2 kg body 0.5 m below a revolute joint (J = 0.52 kg m^2 about it) with k = 3 N m/rad, c = 0.2 N m s/rad:
  // zeta = c / (2 sqrt(k J)) = 0.08006, w_d = sqrt(k / J) sqrt(1 - zeta^2) (Meirovitch, Fundamentals of Vibrations,
  // 2001, sec. 2.6); c = 10: overdamped, zeta = 4.003.
  for (const double c : {0.2, 10.0}) {
    const fs::path d = modal_temp_dir(c < 1.0 ? "damped_hinge" : "overdamped_hinge");
    std::ofstream(d / "model.yaml")
        << "rigid_bodies:\n  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.03], position: [0, 0, -0.5]}\n"
        << "joints: [{name: hinge, type: revolute, a: ground, b: bob, position: [0, 0, 0], axis: [0, 1, 0], "
        << "stiffness: 3, damping: " << c << "}]\nanalysis: {type: modal, modes: 1}\n";
    const rf::test::ProcessResult r =
        rf::test::run_rodforge("solve " + (d / "model.yaml").string() + " -q --outputs csv -o " + (d / "out").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Rows modes = rf::test::read_csv(d / "out" / "tables" / "modes.csv");
    ASSERT_EQ(modes.size(), 1u);
    const double J = 0.52, w = std::sqrt(3.0 / J), zeta = c / (2.0 * std::sqrt(3.0 * J));
    EXPECT_NEAR(number(modes[0], "damping_ratio") / zeta, 1.0, 1e-12);
    EXPECT_NEAR(number(modes[0], "natural_angular_frequency") / w, 1.0, 1e-12);
    EXPECT_EQ(modes[0].at("overdamped"), zeta > 1.0 ? "1" : "0");
    const double wd = zeta < 1.0 ? w * std::sqrt(1.0 - zeta * zeta) : 0.0;
    EXPECT_NEAR(number(modes[0], "damped_angular_frequency"), wd, 1e-12 * w);
    EXPECT_NEAR(number(modes[0], "damped_frequency"), wd / (2.0 * M_PI), 1e-12 * w);
    const auto j = nlohmann::json::parse(rf::test::read_text(d / "out" / "summary.json"));
    EXPECT_TRUE(j["modes"]["damped"].get<bool>());
    EXPECT_EQ(j["modes"]["damping_ratios"][0].get<double>(), number(modes[0], "damping_ratio"));
    EXPECT_EQ(j["modes"]["damped_frequencies"][0].get<double>(), number(modes[0], "damped_frequency"));
  }
}
