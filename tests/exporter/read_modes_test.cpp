// tests/exporter/read_modes_test.cpp — tables/modes.csv and mode_shapes.csv read back (exporter/read_modes.hpp)
// equal the modes that were written: shapes in the node frames of a beam whose frames are turned from world, and
// the roots of an underdamped and an overdamped mode.
#include "exporter/read_modes.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "exporter/write_modes.hpp"
#include "solver/modal_analysis.hpp"
#include "solver/state.hpp"
#include "tests/test_utils/compile_yaml.hpp"
#include "tests/test_utils/process.hpp"

namespace fs = std::filesystem;

namespace {

// Writes r's tables into a fresh folder and reads them back.
std::vector<rf::solver::Mode> round_trip(const std::string& name, const rf::solver::Model& m,
                                         const std::vector<rf::SE3>& X_WN, const rf::solver::ModalResult& r) {
  const fs::path d = rf::test::fresh_temp_dir("rodforge_read_modes_test", name);
  rf::exporter::write_modes_table(d / "modes.csv", r);
  rf::exporter::write_mode_shapes_table(d / "mode_shapes.csv", m, X_WN, r);
  return rf::exporter::read_modes(d, m, X_WN);
}

}  // namespace

TEST(ReadModes, ShapesComeBackInTheNodeFramesOfATurnedBeam) {
  // Along (1, 2, 2) / 3: every node frame is turned from world, so a shape read as world axes would differ.
  const rf::solver::Model m = rf::test::compile(
      "materials: {steel: {E: 2.1e11, nu: 0.3, density: 7850}}\n"
      "beams: [{name: bar, start: [0, 0, 0], end: [1, 2, 2], elements: 12,\n"
      "         section: {material: steel, shape: {type: rectangle, width: 0.02, height: 0.01}}}]\n"
      "supports: [{point: bar.start, type: clamp}]\nanalysis: {type: modal, modes: 5}\n");
  const rf::solver::State s = rf::solver::make_state(m);
  rf::solver::ModalOptions o;
  o.n_modes = 5;
  const rf::solver::ModalResult r = rf::solver::modal_analysis(m, s, o);
  ASSERT_EQ(r.modes.size(), 5u);
  ASSERT_GT((s.X_WN[3].R - rf::Mat3::Identity()).norm(), 0.5);
  const std::vector<rf::solver::Mode> back = round_trip("turned", m, s.X_WN, r);
  ASSERT_EQ(back.size(), r.modes.size());
  for (size_t i = 0; i < back.size(); ++i) {
    const rf::solver::Mode &a = r.modes[i], &b = back[i];
    EXPECT_EQ(b.kind, a.kind);
    EXPECT_EQ(b.frequency, a.frequency);  // 17 significant digits: exact
    EXPECT_EQ(b.eigenvalue, a.eigenvalue);
    EXPECT_EQ(b.modal_mass, a.modal_mass);
    EXPECT_EQ(b.participation, a.participation);
    EXPECT_EQ(b.effective_mass, a.effective_mass);
    double largest = 0.0, error = 0.0;
    for (int n = 0; n < m.n_nodes; ++n) {
      largest = std::max(largest, a.shape[n].cwiseAbs().maxCoeff());
      error = std::max(error, (b.shape[n] - a.shape[n]).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(error, 1e-14 * largest) << "mode " << i + 1;  // R^T (R u): rounding of two rotations
  }
}

TEST(ReadModes, RootsOfUnderdampedAndOverdampedModesAreRebuilt) {
  for (const double c : {0.2, 10.0}) {  // zeta 0.08 and 4.0 (tests/cli/modal_cli_test.cpp's hinge)
    const rf::solver::Model m = rf::test::compile(
        "rigid_bodies:\n  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.03], position: [0, 0, -0.5]}\n"
        "joints: [{name: hinge, type: revolute, a: ground, b: bob, position: [0, 0, 0], axis: [0, 1, 0], "
        "stiffness: 3, damping: " +
        std::to_string(c) + "}]\nanalysis: {type: modal, modes: 1}\n");
    const rf::solver::State s = rf::solver::make_state(m);
    rf::solver::ModalOptions o;
    o.n_modes = 1;
    const rf::solver::ModalResult r = rf::solver::modal_analysis(m, s, o);
    ASSERT_TRUE(r.damped);
    const std::vector<rf::solver::Mode> back = round_trip(c < 1 ? "underdamped" : "overdamped", m, s.X_WN, r);
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].overdamped, c > 1.0);
    const double scale = std::abs(r.modes[0].roots[0]) + std::abs(r.modes[0].roots[1]);
    for (int k = 0; k < 2; ++k)
      EXPECT_LT(std::abs(back[0].roots[k] - r.modes[0].roots[k]), 1e-13 * scale)
          << "c = " << c << ", root " << k << ": " << back[0].roots[k] << " vs " << r.modes[0].roots[k];
  }
}
