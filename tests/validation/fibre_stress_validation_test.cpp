// tests/validation/fibre_stress_validation_test.cpp — the extreme fibre strains and stresses of elements.csv
// (exporter::fibre_extremes) against beam theory: under a pure end moment a cantilever bends with constant
// curvature kappa = M / EI (exact for the geometrically exact beam: Simo & Vu-Quoc 1986), so its outer fibres
// carry sigma = +-M c / I (Euler-Bernoulli; Timoshenko & Gere, Mechanics of Materials, 1972, §5.4) in every
// element, with c the distance of the outermost fibre from the neutral axis.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "exporter/write_results.hpp"
#include "model/compile_model.hpp"
#include "model/spec.hpp"
#include "solver/static_solver.hpp"
#include "tests/test_utils/compile_yaml.hpp"

namespace {

constexpr double kE = 2.0e6, kM = 1.0e-3, kPi = 3.14159265358979323846;

/// A 0.1 m cantilever of silicone-like material under an end moment (about local y, or z) on `shape`.
std::string cantilever(const std::string& shape, const std::string& moment) {
  return "materials:\n  soft: {E: 2.0e6, nu: 0.45, density: 1100}\nbeams:\n  - name: strip\n    start: [0, 0, 0]\n"
         "    end: [0.1, 0, 0]\n    elements: 6\n    section: {material: soft, shape: " +
         shape +
         "}\n"
         "supports:\n  - {point: strip.start, type: clamp}\nloads:\n  - {type: moment, point: strip.end, value: " +
         moment + "}\nanalysis: {type: static}\n";
}

void expect_outer_fibre_stress(const std::string& yaml, double c_over_I) {
  const rf::solver::Model m = rf::test::compile(yaml);
  const rf::solver::StaticResult r = rf::solver::solve_static(m, rf::solver::StaticOptions{});
  ASSERT_TRUE(r.converged) << r.message;
  rf::solver::Workspace ws = rf::solver::make_workspace(m);
  rf::solver::compute_internal_forces(m, r.X_WN, false, ws);
  const double sigma = kM * c_over_I;
  for (int e = 0; e < m.n_elements; ++e) {
    const rf::exporter::FibreExtremes f = rf::exporter::fibre_extremes(m, e, ws.elem_strain[e]);
    ASSERT_TRUE(f.stress_max && f.stress_min && f.strain_max && f.strain_min);
    EXPECT_NEAR(*f.stress_max, sigma, 1e-9 * sigma) << "element " << e;
    EXPECT_NEAR(*f.stress_min, -sigma, 1e-9 * sigma) << "element " << e;
    EXPECT_NEAR(*f.strain_max, sigma / kE, 1e-9 * sigma / kE) << "element " << e;
  }
}

TEST(FibreStress, RectangleBentAboutEitherAxisCarriesMcOverI) {
  const double w = 0.02, h = 0.01;  // width along local y, height along local z
  // About y: the outer fibres are at z = +-h/2, I_y = w h^3 / 12.
  expect_outer_fibre_stress(cantilever("{type: rectangle, width: 0.02, height: 0.01}", "[0, -1.0e-3, 0]"),
                            (h / 2) / (w * h * h * h / 12));
  // About z: at y = +-w/2, I_z = h w^3 / 12.
  expect_outer_fibre_stress(cantilever("{type: rectangle, width: 0.02, height: 0.01}", "[0, 0, 1.0e-3]"),
                            (w / 2) / (h * w * w * w / 12));
}

TEST(FibreStress, CircleAndTubeCarryMrOverIOnTheirRim) {
  const double r = 0.005, ri = 0.003;
  // A moment about an oblique axis: a round section's outer fibre is where the bending plane meets the rim.
  const std::string oblique = "[0, -6.0e-4, 8.0e-4]";  // |M| = 1e-3
  expect_outer_fibre_stress(cantilever("{type: circle, radius: 0.005}", oblique), r / (kPi * std::pow(r, 4) / 4));
  expect_outer_fibre_stress(cantilever("{type: tube, outer_radius: 0.005, inner_radius: 0.003}", oblique),
                            r / (kPi * (std::pow(r, 4) - std::pow(ri, 4)) / 4));
}

const char* const kExplicit = R"(beams:
  - name: rod
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 2
    section: {EA: 1.0e3, GA2: 1.0e3, GA3: 1.0e3, GJ: 1, EI2: 1, EI3: 1, fibres: [[0, 0], [0.004, 0], [0, 0.006]],
              modulus: 2.0e6}
  - name: plain
    start: [0, 1, 0]
    end: [1, 1, 0]
    elements: 1
    section: {EA: 1.0e3, GA2: 1.0e3, GA3: 1.0e3, GJ: 1, EI2: 1, EI3: 1, fibres: [[0, 0], [0.004, 0], [0, 0.006]]}
  - name: bare
    start: [0, 2, 0]
    end: [1, 2, 0]
    elements: 1
    section: {EA: 1.0e3, GA2: 1.0e3, GA3: 1.0e3, GJ: 1, EI2: 1, EI3: 1}
  - name: stations
    stations:
      - {position: [0, 3, 0], section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1, fibres: [[0, 0], [1, 0], [0, 1]], modulus: 4}}
      - {position: [1, 3, 0], section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1, fibres: [[0, 0], [-2, 0], [0, -2]], modulus: 6}}
supports:
  - {point: rod.start, type: clamp}
)";

// An explicit section's own fibres: the strain eps + z kappa_y - y kappa_z at each of them, by hand.
TEST(FibreStress, ExplicitFibresGiveTheLinearStrainsExtremes) {
  const rf::solver::Model m = rf::test::compile(kExplicit);
  rf::Vec6 strain;
  strain << 1e-3, 0, 0, 0, 0.5, -0.2;  // axial, shears, twist, curvature_y, curvature_z
  // (0, 0): 1e-3; (0.004, 0): 1e-3 - 0.004 (-0.2) = 1.8e-3; (0, 0.006): 1e-3 + 0.006 0.5 = 4e-3.
  const rf::exporter::FibreExtremes f = rf::exporter::fibre_extremes(m, 0, strain);
  EXPECT_DOUBLE_EQ(*f.strain_max, 4e-3);
  EXPECT_DOUBLE_EQ(*f.strain_min, 1e-3);
  EXPECT_DOUBLE_EQ(*f.stress_max, 2.0e6 * 4e-3);
  EXPECT_DOUBLE_EQ(*f.stress_min, 2.0e6 * 1e-3);
  const rf::exporter::FibreExtremes no_modulus = rf::exporter::fibre_extremes(m, 2, strain);  // beam "plain"
  EXPECT_DOUBLE_EQ(*no_modulus.strain_max, 4e-3);
  EXPECT_FALSE(no_modulus.stress_max);
  const rf::exporter::FibreExtremes unknown = rf::exporter::fibre_extremes(m, 3, strain);  // beam "bare"
  EXPECT_FALSE(unknown.strain_max || unknown.strain_min || unknown.stress_max || unknown.stress_min);
  // Between two stations: the corners of both, the mean modulus. (0, 1): 1e-3 + 0.5 = 0.501 the largest;
  // (-2, 0): 1e-3 - (-2)(-0.2) = -0.399 and (0, -2): 1e-3 - 2 (0.5) = -0.999 the smallest.
  const rf::exporter::FibreExtremes between = rf::exporter::fibre_extremes(m, 4, strain);
  EXPECT_DOUBLE_EQ(*between.strain_max, 0.501);
  EXPECT_DOUBLE_EQ(*between.strain_min, -0.999);
  EXPECT_DOUBLE_EQ(*between.stress_max, 5.0 * 0.501);
}

}  // namespace
