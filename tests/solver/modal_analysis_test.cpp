// tests/solver/modal_analysis_test.cpp — modes about the reference state and about static equilibria against closed
// forms (Euler-Bernoulli cantilever and free-free beam, axial and torsional rods, the pre-stressed pinned beam, a body
// on a sprung hinge), damped roots (dense and by shift-invert, against closed forms, perturbation theory and each
// other), the tangent against finite differences, and the argument checks.
#include "solver/modal_analysis.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/assembly.hpp"
#include "solver/lie/se3.hpp"
#include "solver/static_solver.hpp"
#include "tests/test_utils/compile_yaml.hpp"
#include "tests/test_utils/paths.hpp"

using namespace rf;
using solver::ModalOptions;
using solver::ModalResult;
using solver::Mode;
using solver::ModeKind;
using ::testing::HasSubstr;

namespace {

using rf::test::compile;

// A straight beam 'rod' from the origin to (1, 0, 0) m (section y and z along world y and z), `elements` elements.
std::string rod(int elements, const std::string& section, const std::string& rest = "") {
  return "beams:\n  - {name: rod, start: [0, 0, 0], end: [1, 0, 0], elements: " + std::to_string(elements) +
         ",\n     section: " + section + "}\n" + rest;
}

// Slender and shear-stiff (Euler-Bernoulli): EI3 = 1 N m^2 (deflection along y), EI2 = 2 (along z), mu = 1 kg/m;
// shear (EI/GA = 1e-6 m^2) and rotary inertia (rho I / mu = 1e-7 m^2) lower the third frequency by about 4e-5.
constexpr char kSlender[] =
    "{EA: 1.0e6, GA2: 1.0e6, GA3: 1.0e6, GJ: 1.0, EI2: 2.0, EI3: 1.0, mass_per_length: 1.0, "
    "rotary_inertia: [2.0e-7, 1.0e-7, 1.0e-7]}";

int node_of(const solver::Model& m, const std::string& point) {
  for (const solver::NamedPoint& p : m.points)
    if (p.name == point) return p.node;
  ADD_FAILURE() << "no point " << point;
  return 0;
}

// Share of the mode's kinetic energy (1 for a mass-normalised shape) in body component c of the nodes.
double energy_share(const solver::Model& m, const Mode& mode, int c) {
  double e = 0.0;
  for (int n = 0; n < m.n_nodes; ++n) e += mode.shape[n][c] * m.node_mass[n](c, c) * mode.shape[n][c];
  return e;
}

// Angular frequencies of the regular modes whose energy is mostly in component c, in increasing order.
std::vector<double> family(const solver::Model& m, const ModalResult& r, int c) {
  std::vector<double> w;
  for (const Mode& mode : r.modes)
    if (mode.kind == ModeKind::Regular && energy_share(m, mode, c) > 0.5) w.push_back(mode.angular_frequency);
  return w;
}

ModalOptions shift_invert(int n_modes) {
  ModalOptions o;
  o.n_modes = n_modes;
  o.method = ModalOptions::Method::ShiftInvert;
  return o;
}

// The state of solve_static at load factor 1.
solver::State equilibrium(const solver::Model& m) {
  solver::State s;
  const solver::StaticResult r = solver::solve_static(m, {}, [&](const solver::StaticStep& step) { s = *step.state; });
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_EQ(s.load_factor, 1.0);
  return s;
}

std::string modal_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no std::invalid_argument";
}

constexpr int kY = 1, kX = 0, kRotX = 3;

// Cantilever roots beta_n L of cos(bL) cosh(bL) = -1 and free-free roots of cos(bL) cosh(bL) = 1 (Blevins,
// Formulas for Natural Frequency and Mode Shape, 1979, table 8-1).
constexpr double kClampedFree[3] = {1.8751040687, 4.6940911330, 7.8547574382};
constexpr double kFreeFree[3] = {4.7300407449, 7.8532046241, 10.9956078380};

TEST(ModalAnalysis, CantileverBendingConvergesAtSecondOrderToEulerBernoulli) {
  // omega_n = (beta_n L)^2 sqrt(EI / (mu L^4)) (Euler-Bernoulli clamped-free beam). The lumped mass leaves out the
  // rotary inertia of the translational mass about the nodes and the elements' strain is constant: O(h^2), so
  // successive differences shrink 4 times per halving and their Richardson limit is the beam's frequency, up to
  // the shear and rotary inertia of the section (Timoshenko: about -(beta_n L)^2 (rho I / mu + EI / GA) / (2
  // L^2), 3.4e-5 for the third mode; measured 2.6e-6, 1.8e-5, 4.4e-5).
  std::vector<std::vector<double>> w;  // [mesh][mode] / closed form
  for (int n : {10, 20, 40, 80}) {
    const solver::Model m = compile(rod(n, kSlender, "supports: [{point: rod.start, type: clamp}]\n"));
    const ModalResult r = solver::modal_analysis(m, solver::make_state(m), shift_invert(8));
    const std::vector<double> y = family(m, r, kY);
    ASSERT_GE(y.size(), 3u);
    w.emplace_back();
    for (int k = 0; k < 3; ++k) w.back().push_back(y[k] / (kClampedFree[k] * kClampedFree[k]));
  }
  const double raw_error[3] = {1.7e-4, 1.7e-4, 3.4e-4};  // at 40 elements
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(w[2][k], 1.0, raw_error[k]) << "mode " << k + 1;
    EXPECT_NEAR((w[1][k] - w[2][k]) / (w[2][k] - w[3][k]), 4.0, 0.2) << "mode " << k + 1;
    const double richardson = w[3][k] + (w[3][k] - w[2][k]) / 3.0;
    EXPECT_NEAR(richardson, 1.0, 5e-5) << "mode " << k + 1;
  }
}

TEST(ModalAnalysis, CantileverAxialAndTorsionalModesMatchTheRodFormulas) {
  // Clamped-free rods: omega_n = (2n - 1) pi / (2L) sqrt(EA / mu) and (2n - 1) pi / (2L) sqrt(GJ / (rho Ip))
  // (Rao, Vibration of Continuous Systems, 2007, 9.3 and 10.3); bending is stiff enough to come after them.
  const std::string section =
      "{EA: 100.0, GA2: 1.0e4, GA3: 1.0e4, GJ: 2.0, EI2: 2.0e4, EI3: 1.0e4, mass_per_length: 1.0, "
      "rotary_inertia: [0.01, 0.01, 0.01]}";
  std::vector<std::vector<double>> err;
  for (int n : {20, 40, 80}) {
    const solver::Model m = compile(rod(n, section, "supports: [{point: rod.start, type: clamp}]\n"));
    const ModalResult r = solver::modal_analysis(m, solver::make_state(m), shift_invert(8));
    const std::vector<double> axial = family(m, r, kX), torsion = family(m, r, kRotX);
    ASSERT_GE(axial.size(), 3u);
    ASSERT_GE(torsion.size(), 3u);
    err.emplace_back();
    for (int k = 0; k < 3; ++k) {
      err.back().push_back(axial[k] / ((2 * k + 1) * M_PI / 2 * 10.0) - 1.0);
      err.back().push_back(torsion[k] / ((2 * k + 1) * M_PI / 2 * std::sqrt(200.0)) - 1.0);
    }
  }
  // Measured at 80 elements: 1.6e-5, 1.45e-4, 4.0e-4 (the same for both rods: the same discrete chain).
  const double bound[3] = {1.7e-5, 1.5e-4, 4.1e-4};
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(err[0][k] / err[1][k], 4.0, 0.02) << "mode " << k;
    EXPECT_NEAR(err[1][k] / err[2][k], 4.0, 0.02) << "mode " << k;
    EXPECT_LT(std::abs(err[2][k]), bound[k / 2]) << "mode " << k;
  }
}

TEST(ModalAnalysis, FreeFreeBeamHasExactlySixRigidModesThenBending) {
  // Free-free Euler-Bernoulli beam: six rigid-body modes at omega = 0, then omega_n = (beta_n L)^2 sqrt(EI / (mu L^4))
  // with beta_n L = 4.7300, 7.8532, 10.9956 (Blevins 1979, table 8-1). The rigid modes carry all of the mass
  // (mu L = 1 kg) in every world translation: the sum of their effective masses (Gamma_d^2) is r_d^T M r_d.
  const solver::Model m = compile(rod(40, kSlender));
  std::vector<double> err[2];  // errors at 40 elements, dense and shift-invert
  for (const auto method : {ModalOptions::Method::Dense, ModalOptions::Method::ShiftInvert}) {
    ModalOptions o;
    o.n_modes = 14;
    o.method = method;
    const ModalResult r = solver::modal_analysis(m, solver::make_state(m), o);
    ASSERT_EQ(r.modes.size(), 14u);
    EXPECT_EQ(r.dense, method == ModalOptions::Method::Dense);
    Vec6 rigid_effective = Vec6::Zero();
    for (int k = 0; k < 6; ++k) {
      const Mode& mode = r.modes[k];
      EXPECT_EQ(mode.kind, ModeKind::Rigid) << "mode " << k + 1 << " omega^2 " << mode.eigenvalue;
      EXPECT_EQ(mode.frequency, 0.0);
      EXPECT_EQ(mode.angular_frequency, 0.0);
      EXPECT_LT(std::abs(mode.eigenvalue), o.zero_tolerance * mode.stiffness_scale);
      rigid_effective += mode.effective_mass;
    }
    EXPECT_EQ(r.modes[6].kind, ModeKind::Regular);
    EXPECT_GT(r.modes[6].eigenvalue, 1e-8 * r.modes[6].stiffness_scale);  // far above the rigid modes' noise
    for (int d = 0; d < 3; ++d) {
      EXPECT_NEAR(r.rigid_mass[d], 1.0, 1e-14);
      EXPECT_NEAR(rigid_effective[d], 1.0, 1e-10) << "direction " << d;
      EXPECT_NEAR(rigid_effective[3 + d], r.rigid_mass[3 + d], 1e-10) << "rotation " << d;
    }
    const std::vector<double> y = family(m, r, kY);
    ASSERT_GE(y.size(), 3u);
    for (int k = 0; k < 3; ++k) {
      err[r.dense ? 0 : 1].push_back(y[k] / (kFreeFree[k] * kFreeFree[k]) - 1.0);
    }
    // Bending modes are orthogonal in M to the rigid translations: no effective mass along x.
    EXPECT_LT(r.modes[6].effective_mass[0], 1e-12);
  }
  // O(h^2): successive differences from 20 to 40 to 80 elements shrink 4 times, and their Richardson limit is the
  // closed form up to the section's shear and rotary inertia (about -(beta_n L)^2 (rho I / mu + EI / GA) / 2,
  // 7e-5 for the third mode; measured 9.4e-6, 3.0e-5, 6.3e-5).
  std::vector<double> w[3];  // 20, 40, 80 elements
  for (int i : {0, 2}) {
    const solver::Model other = compile(rod(i == 0 ? 20 : 80, kSlender));
    const std::vector<double> y =
        family(other, solver::modal_analysis(other, solver::make_state(other), shift_invert(14)), kY);
    ASSERT_GE(y.size(), 3u);
    for (int k = 0; k < 3; ++k) w[i].push_back(y[k] / (kFreeFree[k] * kFreeFree[k]));
  }
  // Measured at 40 elements: -1.62e-3, -2.10e-3, -2.05e-3.
  const double bound[3] = {1.63e-3, 2.11e-3, 2.06e-3};
  for (int k = 0; k < 3; ++k) {
    w[1].push_back(1.0 + err[1][k]);
    // The dense solver is exact to rounding times the largest eigenvalue (rotations of small inertia): 2.3e-7 here.
    EXPECT_NEAR(err[0][k], err[1][k], 3e-7) << "mode " << k + 1;
    EXPECT_LT(std::abs(err[1][k]), bound[k]) << "mode " << k + 1;
    const double ratio = (w[0][k] - w[1][k]) / (w[1][k] - w[2][k]), richardson = w[2][k] + (w[2][k] - w[1][k]) / 3.0;
    EXPECT_NEAR(ratio, 4.0, 0.15) << "mode " << k + 1;  // measured 3.97, 3.94, 3.86
    EXPECT_NEAR(richardson, 1.0, 1e-4) << "mode " << k + 1;
  }
}

TEST(ModalAnalysis, DenseAndShiftInvertAgree) {
  // A stocky section (L/r = 100, GA = EA / 2.5): the dense solver's absolute accuracy, rounding times the largest
  // eigenvalue, is then a small part of the lowest ones.
  const solver::Model m = compile(rod(30,
                                      "{EA: 1.0e4, GA2: 4.0e3, GA3: 4.0e3, GJ: 1.0, EI2: 2.0, EI3: 1.0, "
                                      "mass_per_length: 1.0, rotary_inertia: [2.0e-4, 1.0e-4, 1.0e-4]}",
                                      "supports: [{point: rod.start, type: clamp}]\n"));
  ModalOptions dense;
  dense.n_modes = 8;
  dense.method = ModalOptions::Method::Dense;
  const ModalResult a = solver::modal_analysis(m, solver::make_state(m), dense);
  const ModalResult b = solver::modal_analysis(m, solver::make_state(m), shift_invert(8));
  EXPECT_TRUE(a.dense);
  EXPECT_FALSE(b.dense);
  EXPECT_GT(b.iterations, 0);
  for (int k = 0; k < 8; ++k) {
    EXPECT_NEAR(a.modes[k].eigenvalue / b.modes[k].eigenvalue, 1.0, 1e-9) << "mode " << k + 1;
    EXPECT_NEAR(a.modes[k].modal_mass, b.modes[k].modal_mass, 1e-6 * b.modes[k].modal_mass) << "mode " << k + 1;
  }
}

// A pinned-pinned beam (EI3 = 1, mu = 1, L = 1) under an axial dead force P at its end (tension > 0): translations
// and the rotation about x held at the start, the end free to slide along x.
solver::Model pinned_beam(int elements, double P) {
  std::ostringstream os;
  os.precision(17);
  os << "supports: [{point: rod.start, type: pin}]\nloads: [{type: force, point: rod.end, value: [" << P
     << ", 0, 0]}]\n";
  solver::Model m =
      compile(rod(elements,
                  "{EA: 1.0e8, GA2: 1.0e6, GA3: 1.0e6, GJ: 1.0, EI2: 2.0, EI3: 1.0, mass_per_length: 1.0, "
                  "rotary_inertia: [2.0e-7, 1.0e-7, 1.0e-7]}",
                  os.str()));
  m.node_fixed[node_of(m, "rod.start")] |= 1u << 3;
  m.node_fixed[node_of(m, "rod.end")] |= (1u << 1) | (1u << 2);
  return m;
}

TEST(ModalAnalysis, PinnedBeamUnderTensionStiffensAsTheStringBeamFormula) {
  // omega_n^2 = ((n pi / L)^4 EI + (n pi / L)^2 T) / mu (Euler-Bernoulli beam under axial tension T, simply
  // supported; Rao 2007, 11.7), about the static equilibrium under T = 10 N: the element's geometric stiffness and the
  // dead load's. Measured at 80 elements: 5.8e-5, 3.75e-4, 9.5e-4 (relative in omega^2).
  const double T = 10.0;
  const solver::Model m = pinned_beam(80, T);
  const ModalResult r = solver::modal_analysis(m, equilibrium(m), shift_invert(6));
  EXPECT_LT(r.asymmetry, 1e-12);
  const std::vector<double> y = family(m, r, kY);
  ASSERT_GE(y.size(), 3u);
  const double bound[3] = {6e-5, 3.8e-4, 9.6e-4};
  for (int k = 0; k < 3; ++k) {
    const double kn = (k + 1) * M_PI;
    const double e = y[k] * y[k] / (std::pow(kn, 4) + kn * kn * T) - 1.0;
    EXPECT_LT(std::abs(e), bound[k]) << "mode " << k + 1;
  }
}

TEST(ModalAnalysis, CompressedPinnedBeamSoftensToZeroAtTheEulerLoadAndIsUnstableBeyond) {
  // omega_1^2 = (pi / L)^2 (P_E - P) / mu with P_E = pi^2 EI / L^2 (the same formula with T = -P): it falls to zero at
  // the Euler load. The discrete frequency and Euler load are both above the closed forms by O(h^2), 1.2e-4 at 80
  // elements, so that the error of omega_1^2 is 1.2e-4 P_E / (P_E - P). Beyond P_E the straight beam (compressed by
  // hand, an exact equilibrium) has an unstable mode with growth rate sqrt((pi / L)^2 (P - P_E) / mu).
  const double PE = M_PI * M_PI;
  double last = INFINITY;
  for (const double fraction : {0.0, 0.5, 0.9, 0.99}) {
    const solver::Model m = pinned_beam(80, -fraction * PE);
    const ModalResult r = solver::modal_analysis(m, equilibrium(m), shift_invert(4));
    ASSERT_EQ(r.modes[0].kind, ModeKind::Regular);
    ASSERT_GT(energy_share(m, r.modes[0], kY), 0.99);
    const double w2 = r.modes[0].eigenvalue, exact = PE * (PE - fraction * PE);
    EXPECT_NEAR(w2 / exact, 1.0, 1.2e-4 / (1.0 - fraction)) << fraction;
    EXPECT_LT(w2, last);
    last = w2;
  }
  const double P = 1.2 * PE;
  const solver::Model m = pinned_beam(80, -P);
  solver::State s = solver::make_state(m);
  s.load_factor = 1.0;
  for (SE3& X : s.X_WN) X.p.x() *= 1.0 - P / 1.0e8;  // axial strain -P / EA: equilibrium of the straight beam
  const ModalResult r = solver::modal_analysis(m, s, shift_invert(4));
  const Mode& mode = r.modes[0];
  EXPECT_EQ(mode.kind, ModeKind::Unstable);
  EXPECT_EQ(r.below_shift, 1);
  EXPECT_EQ(mode.frequency, 0.0);
  EXPECT_EQ(mode.angular_frequency, 0.0);
  EXPECT_NEAR(mode.growth_rate * mode.growth_rate / (PE * (P - PE)), 1.0, 2e-3);
  EXPECT_EQ(r.modes[1].kind, ModeKind::Regular);  // the stiffer plane (EI2 = 2 EI3) is still stable
}

// A rigid body (2 kg, J_c = [0.01, 0.02, 0.03] kg m^2) 0.5 m below (or above) a revolute joint to the ground about y
// with a torsion spring k [N m/rad].
std::string body_on_hinge(double z, const std::string& gravity, double stiffness = 3.0) {
  return "rigid_bodies:\n  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.03], position: [0, 0, " +
         std::to_string(z) +
         "]}\njoints: [{name: hinge, type: revolute, a: ground, b: bob, position: [0, 0, 0], axis: [0, 1, 0], "
         "stiffness: " +
         std::to_string(stiffness) + "}]\n" + gravity;
}

TEST(ModalAnalysis, BodyOnAFlexibleHingeOscillatesAtSqrtKOverJ) {
  // omega^2 = k / J with J = J_c + m d^2 about the hinge (a one-dof torsion pendulum); the five constraint rows of
  // the joint are eliminated through the null space. Under gravity g, about the hanging (standing) equilibrium:
  // omega^2 = (k +- m g d) / J, the multipliers' constraint-force stiffness and the dead load's tangent.
  const double m = 2.0, d = 0.5, g = 9.81, J = 0.02 + m * d * d;
  ModalOptions o;
  o.n_modes = 1;
  struct Case {
    double z, k, expected;
    std::string gravity;
  };
  const std::string gravity = "loads: [{type: gravity, value: [0, 0, -9.81]}]\n";
  // Standing: k = 15 > m g d keeps the upright equilibrium stable.
  for (const Case& c : {Case{-d, 3.0, 3.0 / J, ""}, Case{-d, 3.0, (3.0 + m * g * d) / J, gravity},
                        Case{d, 15.0, (15.0 - m * g * d) / J, gravity}}) {
    const solver::Model model = compile(body_on_hinge(c.z, c.gravity, c.k));
    const solver::State s = c.gravity.empty() ? solver::make_state(model) : equilibrium(model);
    const ModalResult r = solver::modal_analysis(model, s, o);
    EXPECT_EQ(r.n_free, 6);
    EXPECT_EQ(r.n_dof, 1);
    EXPECT_EQ(r.redundant_constraints, 0);
    ASSERT_EQ(r.modes.size(), 1u);
    EXPECT_EQ(r.modes[0].kind, ModeKind::Regular);
    EXPECT_NEAR(r.modes[0].eigenvalue / c.expected, 1.0, 1e-12) << c.gravity << " z " << c.z;
    // The mode is the rotation about the hinge: all of J is effective about y through the hinge, and the centre
    // of gravity's swing m d along x.
    EXPECT_NEAR(r.modes[0].effective_mass[4] / J, 1.0, 1e-12);
    EXPECT_NEAR(r.modes[0].effective_mass[0] / (m * m * d * d / J), 1.0, 1e-12);
    EXPECT_NEAR(r.modes[0].modal_inertia / J, 1.0, 1e-12);
  }
}

TEST(ModalAnalysis, ClosedLoopMechanismHasOneRigidModeAndASpringMakesItOscillate) {
  // A parallelogram four-bar of rigid bodies (crank and rocker 0.2 m, coupler 0.6 m) on revolute joints about z:
  // 18 dofs, 17 independent rows (the compiler drops 3 redundant ones), mobility 1. Without a spring the mechanism
  // moves freely (a rigid mode, omega = 0); a torsion spring k on the crank's joint gives omega^2 = k / J with J the
  // loop's inertia about the crank angle: both links turn at the crank's rate and the coupler translates at
  // 0.2 m times it, so J = (J_crank + m_crank 0.1^2) + (J_rocker + m_rocker 0.1^2) + m_coupler 0.2^2.
  const std::string bodies = R"(rigid_bodies:
  - {name: crank, mass: 0.2, inertia: [1.0e-4, 7.0e-4, 7.0e-4], position: [0.0, 0.1, 0]}
  - {name: coupler, mass: 0.6, inertia: [1.0e-4, 1.8e-2, 1.8e-2], position: [0.3, 0.2, 0]}
  - {name: rocker, mass: 0.5, inertia: [1.0e-4, 1.0e-2, 1.0e-2], position: [0.6, 0.1, 0]}
joints:
)";
  const std::string others = R"(  - {name: j1, type: revolute, a: crank, b: coupler, position: [0, 0.2, 0]}
  - {name: j2, type: revolute, a: coupler, b: rocker, position: [0.6, 0.2, 0]}
  - {name: j3, type: revolute, a: ground, b: rocker, position: [0.6, 0, 0]}
)";
  const double J = (7.0e-4 + 0.2 * 0.01) + (1.0e-2 + 0.5 * 0.01) + 0.6 * 0.04, k = 0.5;
  ModalOptions o;
  o.n_modes = 1;
  const solver::Model free =
      compile(bodies + "  - {name: j0, type: revolute, a: ground, b: crank, position: [0, 0, 0]}\n" + others);
  const ModalResult r = solver::modal_analysis(free, solver::make_state(free), o);
  EXPECT_EQ(r.n_free, 18);
  EXPECT_EQ(r.n_dof, 1);
  EXPECT_EQ(r.redundant_constraints, 0);
  EXPECT_EQ(r.modes[0].kind, ModeKind::Rigid);
  EXPECT_EQ(r.modes[0].frequency, 0.0);
  const solver::Model sprung = compile(
      bodies + "  - {name: j0, type: revolute, a: ground, b: crank, position: [0, 0, 0], stiffness: 0.5}\n" + others);
  const ModalResult s = solver::modal_analysis(sprung, solver::make_state(sprung), o);
  EXPECT_EQ(s.n_dof, 1);
  EXPECT_EQ(s.modes[0].kind, ModeKind::Regular);
  EXPECT_NEAR(s.modes[0].eigenvalue / (k / J), 1.0, 1e-12);
}

TEST(ModalAnalysis, TangentIsTheDerivativeOfTheResidualWithJointsAndPreStress) {
  // The tangent modal_analysis assembles (elements, dead loads, joint springs, constraint-force stiffness of the
  // multipliers) against central differences of the residual g + B^T lambda - f, at a deformed state away from
  // equilibrium with arbitrary multipliers; and B against differences of the constraint values.
  const solver::Model m = compile(
      rod(3, "{EA: 50.0, GA2: 40.0, GA3: 30.0, GJ: 2.0, EI2: 3.0, EI3: 1.5, mass_per_length: 1.0}",
          "rigid_bodies:\n  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.03], position: [1.2, 0.1, 0]}\n"
          "supports: [{point: rod.start, type: clamp}]\n"
          "joints: [{name: hinge, type: revolute, a: rod.end, b: bob, position: [1, 0, 0], axis: [0, 1, 0], "
          "stiffness: 3.0}]\nloads: [{type: gravity, value: [0, 0, -9.81]}, {type: force, point: rod.end, value: "
          "[1, 2, 3]}]\n"));
  solver::State s = solver::make_state(m);
  s.load_factor = 0.7;
  for (int n = 0; n < m.n_nodes; ++n) {
    Vec6 xi;
    xi << 0.01 * n, -0.02 * n, 0.03, 0.1 * n, -0.05, 0.07 * n;
    s.X_WN[n] = s.X_WN[n] * lie::exp_se3(xi);
  }
  for (int r = 0; r < s.lambda.size(); ++r) s.lambda[r] = 0.3 * r - 0.5;
  solver::Workspace ws = solver::make_workspace(m);
  auto residual = [&](const std::vector<SE3>& X, bool tangent) {
    const solver::DriveTime when{NAN, s.load_factor};
    solver::compute_internal_forces(m, X, tangent, ws, when);
    solver::compute_constraints(m, X, s.lambda, tangent, ws, when);
    solver::compute_joint_springs(m, X, s.joint_q, nullptr, tangent, 0.0, ws, when);
    solver::compute_external_forces(m, X, s.load_factor, tangent, ws);
    Eigen::VectorXd r(ws.n_free + ws.n_constraints);
    for (int i = 0; i < ws.n_dof; ++i)
      if (ws.free_index[i] >= 0) r[ws.free_index[i]] = ws.g[i] - ws.f[i];
    r.tail(ws.n_constraints) = ws.phi;
    return r;
  };
  residual(s.X_WN, true);
  const Eigen::MatrixXd K = Eigen::MatrixXd(ws.K).leftCols(ws.n_free);
  Eigen::MatrixXd K_fd(K.rows(), ws.n_free);
  const double h = 1e-6;
  for (int i = 0; i < ws.n_dof; ++i) {
    const int fi = ws.free_index[i];
    if (fi < 0) continue;
    Vec6 dh = Vec6::Zero();
    dh[i % 6] = h;
    std::vector<SE3> Xp = s.X_WN, Xm = s.X_WN;
    Xp[i / 6] = Xp[i / 6] * lie::exp_se3(dh);
    Xm[i / 6] = Xm[i / 6] * lie::exp_se3(-dh);
    K_fd.col(fi) = (residual(Xp, false) - residual(Xm, false)) / (2 * h);
  }
  EXPECT_LT((K - K_fd).cwiseAbs().maxCoeff() / K.cwiseAbs().maxCoeff(), 1e-8);
}

TEST(ModalAnalysis, RejectsTooManyModesBadStatesFollowerLoadsAndStatesOffEquilibrium) {
  const solver::Model hinge = compile(body_on_hinge(-0.5, ""));
  ModalOptions o;
  o.n_modes = 2;
  EXPECT_THAT(modal_error_of([&] { solver::modal_analysis(hinge, solver::make_state(hinge), o); }),
              HasSubstr("options.n_modes = 2 is more than the 1 degrees of freedom the model has once its supports (0 "
                        "held dofs) and joint constraints (5 independent rows) are removed"));
  o.n_modes = 0;
  EXPECT_THAT(modal_error_of([&] { solver::modal_analysis(hinge, solver::make_state(hinge), o); }),
              HasSubstr("options.n_modes must be >= 1, got 0"));
  solver::State bad = solver::make_state(hinge);
  bad.X_WN[0].p.x() = NAN;
  EXPECT_THAT(modal_error_of([&] { solver::modal_analysis(hinge, bad, {}); }),
              HasSubstr("state.X_WN[0] is not finite"));

  const std::string clamp = "supports: [{point: rod.start, type: clamp}]\n";
  const solver::Model follower =
      compile(rod(4, kSlender, clamp + "loads: [{type: force, point: rod.end, value: [0, 1, 0], follower: true}]\n"));
  solver::State loaded = solver::make_state(follower);
  loaded.load_factor = 1.0;
  EXPECT_THAT(modal_error_of([&] { solver::modal_analysis(follower, loaded, {}); }),
              HasSubstr("a follower load (at node 'rod.4') is not conservative"));
  EXPECT_NO_THROW(solver::modal_analysis(follower, solver::make_state(follower), {}));  // at load factor 0

  // A dead tip load at the reference state (not solved for): the tangent's asymmetry says it is no equilibrium.
  const solver::Model dead =
      compile(rod(4, kSlender, clamp + "loads: [{type: force, point: rod.end, value: [0, 0.1, 0]}]\n"));
  solver::State unsolved = solver::make_state(dead);
  unsolved.load_factor = 1.0;
  EXPECT_THAT(
      modal_error_of([&] { solver::modal_analysis(dead, unsolved, {}); }),
      HasSubstr("the state is not an equilibrium at its load factor 1 (residual 0.1 N is 1 of the forces, above "
                "options.equilibrium_tolerance 1e-06)"));
  EXPECT_NO_THROW(solver::modal_analysis(dead, equilibrium(dead), {}));

  // A free dof without inertia.
  const solver::Model massless = compile(rod(4, "{EA: 1.0, GA2: 1.0, GA3: 1.0, GJ: 1.0, EI2: 1.0, EI3: 1.0}", clamp));
  EXPECT_THAT(modal_error_of([&] { solver::modal_analysis(massless, solver::make_state(massless), {}); }),
              HasSubstr("node 'rod.1' has no inertia in its translation x"));
  // No inertia in the only motion that a hinge to the ground leaves its massless node (rod.end).
  const solver::Model hinged = compile(rod(
      1, "{EA: 1.0, GA2: 1.0, GA3: 1.0, GJ: 1.0, EI2: 1.0, EI3: 1.0}",
      clamp +
          "joints: [{name: hinge, type: revolute, a: ground, b: rod.end, position: [1, 0, 0], axis: [0, 1, 0]}]\n"));
  o.n_modes = 1;
  EXPECT_THAT(modal_error_of([&] { solver::modal_analysis(hinged, solver::make_state(hinged), o); }),
              HasSubstr("node 'rod.1' has no inertia in its rotation y"));
}

TEST(ModalAnalysis, ShapesAreMassNormalisedAndHeldDofsDoNotMove) {
  const solver::Model m = compile(rod(10, kSlender, "supports: [{point: rod.start, type: clamp}]\n"));
  const ModalResult r = solver::modal_analysis(m, solver::make_state(m), {});
  ASSERT_EQ(r.modes.size(), 10u);
  EXPECT_EQ(r.n_dof, 60);
  for (const Mode& mode : r.modes) {
    double mass = 0.0;
    for (int n = 0; n < m.n_nodes; ++n) mass += mode.shape[n].dot(m.node_mass[n] * mode.shape[n]);
    EXPECT_NEAR(mass, 1.0, 1e-12);
    EXPECT_EQ(mode.shape[node_of(m, "rod.start")], Vec6::Zero());
    EXPECT_GT(mode.modal_mass, 0.0);
  }
  // The first mode's generalized mass for a unit tip deflection: 1/4 of the beam's (Euler-Bernoulli cantilever,
  // integral of the shape squared; Blevins 1979, table 8-1), to O(h^2).
  EXPECT_NEAR(r.modes[0].modal_mass, 0.25, 2e-3);
}

TEST(ModalAnalysis, TheGrmAtRestIsAnEquilibriumDespiteRounding) {
  // samples/grm/grm_flexible_joints.yaml unloaded: the reference state's internal forces are rounding (1e-8 N) in
  // the stiff terms of its soft tip, with no load to measure them against; they must not read as a residual. Its
  // 77 dofs (114 free, 37 joint rows) all have stiffness: no rigid mode.
  DiagnosticSink sink;
  const model::Spec spec =
      model::read_spec(rf::test::source_path("samples/grm/grm_flexible_joints.yaml").string(), sink);
  const solver::Model m = model::compile_model(spec, sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  const ModalResult r = solver::modal_analysis(m, solver::make_state(m), {});
  EXPECT_GT(r.residual, 0.0);
  EXPECT_EQ(r.n_dof, 77);
  EXPECT_EQ(r.modes[0].kind, ModeKind::Regular);
}

}  // namespace

namespace {

// Exactly, as model files are read.
std::string modal_exact_text(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

// A body on a sprung, damped hinge (body_on_hinge's, without gravity) and a chain ground - b1 - b2 of two 1 kg bodies
// on sprung, damped prismatic joints along x.
std::string damped_hinge(double stiffness, double damping) {
  return "rigid_bodies:\n  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.03], position: [0, 0, -0.5]}\n"
         "joints: [{name: hinge, type: revolute, a: ground, b: bob, position: [0, 0, 0], axis: [0, 1, 0], "
         "stiffness: " +
         modal_exact_text(stiffness) + ", damping: " + modal_exact_text(damping) + "}]\n";
}

std::string damped_chain(double k1, double c1, double k2, double c2) {
  auto joint = [](const std::string& name, const std::string& a, const std::string& b, double x, double k, double c) {
    return "  - {name: " + name + ", type: prismatic, a: " + a + ", b: " + b + ", position: [" + std::to_string(x) +
           ", 0, 0], axis: [1, 0, 0], stiffness: " + modal_exact_text(k) + ", damping: " + modal_exact_text(c) + "}\n";
  };
  return "rigid_bodies:\n  - {name: b1, mass: 1.0, inertia: [0.01, 0.01, 0.01], position: [1, 0, 0]}\n"
         "  - {name: b2, mass: 1.0, inertia: [0.01, 0.01, 0.01], position: [2, 0, 0]}\njoints:\n" +
         joint("j1", "ground", "b1", 0.5, k1, c1) + joint("j2", "b1", "b2", 1.5, k2, c2);
}

// A fixed-free chain ground - b1 - ... - bN of 1 kg bodies 1 m apart on sprung prismatic joints along x, joint i with
// stiffness k(i) and damping c(i).
std::string damped_long_chain(int bodies, const std::function<double(int)>& k, const std::function<double(int)>& c) {
  std::string text = "rigid_bodies:\n";
  for (int i = 1; i <= bodies; ++i)
    text += "  - {name: b" + std::to_string(i) + ", mass: 1.0, inertia: [0.01, 0.01, 0.01], position: [" +
            std::to_string(i) + ", 0, 0]}\n";
  text += "joints:\n";
  for (int i = 1; i <= bodies; ++i)
    text += "  - {name: j" + std::to_string(i) +
            ", type: prismatic, a: " + (i == 1 ? "ground" : "b" + std::to_string(i - 1)) + ", b: b" +
            std::to_string(i) + ", position: [" + std::to_string(i - 0.5) +
            ", 0, 0], axis: [1, 0, 0], stiffness: " + modal_exact_text(k(i)) + ", damping: " + modal_exact_text(c(i)) +
            "}\n";
  return text;
}

int count_occurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// omega_j of the fixed-free chain of N unit masses on springs k: 2 sqrt(k) sin((2j - 1) pi / (2 (2N + 1))), j = 1..N
// (e.g. Meirovitch, Fundamentals of Vibrations, 2001, sec. 8.11).
double chain_omega(int bodies, double k, int j) {
  return 2.0 * std::sqrt(k) * std::sin((2.0 * j - 1.0) * M_PI / (2.0 * (2.0 * bodies + 1.0)));
}

// Checks each mode's roots against those of s^2 + beta omega^2 s + omega^2 = 0 (damping c = beta k on every joint is
// stiffness-proportional: the modes decouple with zeta = beta omega / 2; Caughey 1960).
void expect_proportional_roots(const ModalResult& r, int bodies, double k, double beta, double tolerance) {
  for (size_t j = 0; j < r.modes.size(); ++j) {
    const Mode& mode = r.modes[j];
    const double w = chain_omega(bodies, k, static_cast<int>(j) + 1), zeta = beta * w / 2.0;
    EXPECT_NEAR(mode.angular_frequency / w, 1.0, tolerance) << "mode " << j + 1;
    EXPECT_NEAR(mode.damping_ratio / zeta, 1.0, tolerance) << "mode " << j + 1;
    EXPECT_NEAR(mode.natural_angular_frequency / w, 1.0, tolerance) << "mode " << j + 1;
    ASSERT_EQ(mode.overdamped, zeta > 1.0) << "mode " << j + 1;
    if (zeta < 1.0) {
      const std::complex<double> s(-zeta * w, w * std::sqrt(1.0 - zeta * zeta));
      EXPECT_LT(std::abs(mode.roots[0] - s), tolerance * w) << "mode " << j + 1;
      EXPECT_EQ(mode.roots[1], std::conj(mode.roots[0]));
    } else {
      const double q = std::sqrt(zeta * zeta - 1.0);
      EXPECT_NEAR(mode.roots[0].real() / (-w * (zeta + q)), 1.0, tolerance) << "mode " << j + 1;
      EXPECT_NEAR(mode.roots[1].real() / (-w * (zeta - q)), 1.0, tolerance) << "mode " << j + 1;
    }
  }
}

}  // namespace

TEST(ModalAnalysis, DampedHingeHasTheDampedOscillatorsRoots) {
  // One dof J theta'' + c theta' + k theta = 0 (J = J_c + m d^2 = 0.52 kg m^2 about the hinge): s = -zeta w +- i w
  // sqrt(1 - zeta^2), w = sqrt(k / J), zeta = c / (2 sqrt(k J)) (e.g. Meirovitch, Fundamentals of Vibrations, 2001,
  // sec. 2.6). Overdamped (zeta > 1): two real roots s = -w (zeta -+ sqrt(zeta^2 - 1)).
  const double J = 0.02 + 2.0 * 0.25, k = 3.0;
  const double w = std::sqrt(k / J);
  ModalOptions o;
  o.n_modes = 1;
  for (const double zeta : {0.05, 0.5, 2.0}) {
    const double c = 2.0 * zeta * std::sqrt(k * J);
    const solver::Model model = compile(damped_hinge(k, c));
    const ModalResult r = solver::modal_analysis(model, solver::make_state(model), o);
    ASSERT_TRUE(r.damped);
    ASSERT_EQ(r.modes.size(), 1u);
    const Mode& mode = r.modes[0];
    EXPECT_EQ(mode.kind, ModeKind::Regular);
    EXPECT_NEAR(mode.angular_frequency / w, 1.0, 1e-12);  // the undamped mode is unchanged
    EXPECT_NEAR(mode.natural_angular_frequency / w, 1.0, 1e-12) << zeta;
    EXPECT_NEAR(mode.damping_ratio / zeta, 1.0, 1e-12) << zeta;
    if (zeta < 1.0) {
      EXPECT_FALSE(mode.overdamped);
      EXPECT_NEAR(mode.damped_angular_frequency / (w * std::sqrt(1.0 - zeta * zeta)), 1.0, 1e-12);
      EXPECT_NEAR(mode.damped_frequency, mode.damped_angular_frequency / (2.0 * M_PI), 1e-15);
      EXPECT_NEAR(mode.roots[0].real() / (-zeta * w), 1.0, 1e-12);
      EXPECT_EQ(mode.roots[1], std::conj(mode.roots[0]));
    } else {
      EXPECT_TRUE(mode.overdamped);
      EXPECT_EQ(mode.damped_angular_frequency, 0.0);
      const double q = std::sqrt(zeta * zeta - 1.0);
      EXPECT_NEAR(mode.roots[0].real() / (-w * (zeta + q)), 1.0, 1e-12);
      EXPECT_NEAR(mode.roots[1].real() / (-w * (zeta - q)), 1.0, 1e-12);
    }
  }
  // Without the damper: no damped roots.
  const solver::Model undamped = compile(damped_hinge(k, 0.0));
  const ModalResult r0 = solver::modal_analysis(undamped, solver::make_state(undamped), o);
  EXPECT_FALSE(r0.damped);
  EXPECT_EQ(r0.modes[0].damping_ratio, 0.0);
  EXPECT_EQ(r0.modes[0].natural_angular_frequency, r0.modes[0].angular_frequency);
}

TEST(ModalAnalysis, TwoMassChainWithProportionalDampingHasZetaOfHalfBetaOmega) {
  // m1 = m2 = 1 kg, k1 = k2 = k: w^2 = (k / m) (3 -+ sqrt 5) / 2. Dampers c_i = beta k_i make D = beta K
  // (stiffness-proportional Rayleigh damping): the undamped modes decouple and zeta_i = beta w_i / 2 (Caughey 1960;
  // Chopra, Dynamics of Structures, eq. 11.4.4). beta = 0.1 s: zeta = 0.031, 0.081; beta = 1.5 s: the second mode
  // (w = 1.618 sqrt k) overdamped at zeta = 1.21 with k = 1.
  for (const double beta : {0.1, 1.5}) {
    const double k = 1.0;
    const solver::Model model = compile(damped_chain(k, beta * k, k, beta * k));
    ModalOptions o;
    o.n_modes = 2;
    const ModalResult r = solver::modal_analysis(model, solver::make_state(model), o);
    ASSERT_EQ(r.n_dof, 2);
    ASSERT_TRUE(r.damped);
    const double w[2] = {std::sqrt(k * (3.0 - std::sqrt(5.0)) / 2.0), std::sqrt(k * (3.0 + std::sqrt(5.0)) / 2.0)};
    for (int i = 0; i < 2; ++i) {
      const Mode& mode = r.modes[i];
      const double zeta = beta * w[i] / 2.0;
      EXPECT_NEAR(mode.angular_frequency / w[i], 1.0, 1e-12);
      EXPECT_NEAR(mode.natural_angular_frequency / w[i], 1.0, 1e-10) << beta << " mode " << i;
      EXPECT_NEAR(mode.damping_ratio / zeta, 1.0, 1e-10) << beta << " mode " << i;
      EXPECT_EQ(mode.overdamped, zeta > 1.0);
      if (zeta < 1.0) EXPECT_NEAR(mode.damped_angular_frequency / (w[i] * std::sqrt(1.0 - zeta * zeta)), 1.0, 1e-10);
    }
  }
}

TEST(ModalAnalysis, DampedRootsSolveTheCharacteristicPolynomialOfANonProportionalChain) {
  // A damper on the first joint only (c1 = 0.4, c2 = 0): D is not proportional to K and the modes do not decouple.
  // The roots are those of det(s^2 M + s D + K) = s^4 + c1 s^3 + (k1 + 2 k2) s^2 + c1 k2 s + k1 k2 (m = 1 kg), and
  // the sum of the four roots is -c1 (Vieta).
  const double k1 = 1.0, k2 = 2.0, c1 = 0.4;
  const solver::Model model = compile(damped_chain(k1, c1, k2, 0.0));
  ModalOptions o;
  o.n_modes = 2;
  const ModalResult r = solver::modal_analysis(model, solver::make_state(model), o);
  std::complex<double> sum = 0.0;
  for (const Mode& mode : r.modes)
    for (const std::complex<double> s : mode.roots) {
      const std::complex<double> p = s * s * s * s + c1 * s * s * s + (k1 + 2.0 * k2) * s * s + c1 * k2 * s + k1 * k2;
      EXPECT_LT(std::abs(p), 1e-12 * (k1 * k2 + std::norm(s) * std::norm(s)));
      EXPECT_LT(mode.damping_ratio, 1.0);
      EXPECT_GT(mode.damping_ratio, 0.0);
      sum += s;
    }
  EXPECT_NEAR(sum.real(), -c1, 1e-12);
  EXPECT_NEAR(sum.imag(), 0.0, 1e-12);
}

TEST(ModalAnalysis, DampedModesOfASixHundredDofBeamOnADampedHingeByShiftInvert) {
  // A 100-element rod (601 dofs, beyond any dense first-order solve) on a sprung hinge about y with a light damper
  // c: each mode's roots are those of first-order perturbation theory, s = -phi^T D phi / 2 +- i omega with
  // phi^T D phi = c theta^2 (theta: the mass-normalised shape's rotation at the hinge), up to O(c^2) (e.g. Meirovitch,
  // Computational Methods in Structural Dynamics, 1980, sec. 5.9). Modes bending about z, twisting or stretching do not
  // turn the hinge and stay undamped.
  const double c = 1e-4;
  const solver::Model model = compile(
      rod(100, kSlender,
          "joints: [{name: hinge, type: revolute, a: ground, b: rod.start, position: [0, 0, 0], axis: [0, 1, 0], "
          "stiffness: 10.0, damping: " +
              modal_exact_text(c) + "}]\n"));
  ModalOptions o;
  o.n_modes = 10;
  const ModalResult r = solver::modal_analysis(model, solver::make_state(model), o);
  ASSERT_EQ(r.n_dof, 601);
  ASSERT_TRUE(r.damped);
  ASSERT_FALSE(r.dense);
  int damped = 0;
  for (size_t j = 0; j < r.modes.size(); ++j) {
    const Mode& mode = r.modes[j];
    const double w = mode.angular_frequency, theta = mode.shape[0][4], half_d = 0.5 * c * theta * theta;
    EXPECT_NEAR(mode.roots[0].imag() / w, 1.0, 1e-7) << "mode " << j + 1;
    EXPECT_EQ(mode.roots[1], std::conj(mode.roots[0]));
    if (half_d > 1e-6 * c) {
      ++damped;
      EXPECT_NEAR(mode.roots[0].real() / -half_d, 1.0, 1e-3) << "mode " << j + 1;
      EXPECT_NEAR(mode.damping_ratio / (half_d / w), 1.0, 1e-3) << "mode " << j + 1;
    } else {
      EXPECT_LT(std::abs(mode.roots[0].real()), 1e-9 * w) << "mode " << j + 1;
    }
  }
  EXPECT_GE(damped, 3);
}

TEST(ModalAnalysis, AChainOfFourHundredBodiesHasTheClosedFormDampedModes) {
  // 400 bodies on 400 joints, one group of 2400 dofs and 2000 constraint rows: the joints' null space by sparse QR.
  // The first 10 modes of the proportionally damped chain, k = 1e4 N/m, c = 0.05 s k (zeta from 9.8e-3 to 0.19).
  const int bodies = 400;
  const double k = 1e4, beta = 0.05;
  const solver::Model model = compile(damped_long_chain(
      bodies, [&](int) { return k; }, [&](int) { return beta * k; }));
  ModalOptions o;
  o.n_modes = 10;
  const ModalResult r = solver::modal_analysis(model, solver::make_state(model), o);
  ASSERT_EQ(r.n_dof, bodies);
  EXPECT_EQ(r.redundant_constraints, 0);
  ASSERT_TRUE(r.damped);
  expect_proportional_roots(r, bodies, k, beta, 1e-8);
}

TEST(ModalAnalysis, AClosedLongChainKeepsOnlyItsIndependentRows) {
  // 60 bodies on prismatic joints, the last one also hinged to the ground: of the hinge's five rows only the one along
  // the chain is new (the other four repeat the chain's and are left out with a warning each), so the last body is
  // held and 59 unit masses sit between two walls on 60 springs: omega_j = 2 sqrt(k) sin(j pi / (2 (N + 1))), N = 59
  // (Meirovitch 2001, sec. 8.11). 360 dofs in one group of joints: the sparse paths of the compiler and of the null
  // space.
  const int bodies = 60;
  const double k = 4.0;
  std::string text = damped_long_chain(
      bodies, [&](int) { return k; }, [](int) { return 0.0; });
  text += "  - {name: wall, type: revolute, a: ground, b: b" + std::to_string(bodies) + ", position: [" +
          std::to_string(bodies) + ", 0, 0], axis: [0, 0, 1]}\n";
  const test::Compiled c = test::compile_yaml(text);
  ASSERT_TRUE(c.ok) << c.diagnostics;
  EXPECT_EQ(count_occurrences(c.diagnostics, "joint 'wall': the constraint on "), 4) << c.diagnostics;
  ModalOptions o;
  o.n_modes = 10;
  const ModalResult r = solver::modal_analysis(c.model, solver::make_state(c.model), o);
  ASSERT_EQ(r.n_dof, bodies - 1);
  EXPECT_EQ(r.redundant_constraints, 0);
  for (int j = 1; j <= 10; ++j) {
    const double w = 2.0 * std::sqrt(k) * std::sin(j * M_PI / (2.0 * bodies));
    EXPECT_NEAR(r.modes[j - 1].angular_frequency / w, 1.0, 1e-9) << "mode " << j;
  }
}

TEST(ModalAnalysis, OverdampedModesFindTheirFastRootsByShiftInvert) {
  // 40 bodies, c = beta k with beta chosen so that zeta = beta omega / 2 passes 1 at the fourth mode: modes 4 to 10 are
  // overdamped, their slow roots crowd near -1 / beta and their fast roots (about -beta omega^2) lie far beyond the
  // roots nearest the origin.
  const int bodies = 40;
  const double k = 1.0, beta = 2.0 / (0.5 * (chain_omega(bodies, k, 3) + chain_omega(bodies, k, 4)));
  const solver::Model model = compile(damped_long_chain(
      bodies, [&](int) { return k; }, [&](int) { return beta * k; }));
  ModalOptions o;
  o.n_modes = 10;
  const ModalResult r = solver::modal_analysis(model, solver::make_state(model), o);
  ASSERT_FALSE(r.dense);
  expect_proportional_roots(r, bodies, k, beta, 1e-8);
  EXPECT_FALSE(r.modes[2].overdamped);
  EXPECT_TRUE(r.modes[3].overdamped);
}

TEST(ModalAnalysis, ShiftInvertDampedRootsEqualTheDenseOnesWithoutProportionalDamping) {
  // Dampers on every third joint only and springs varying along the chain: D is not proportional to K, the modes do
  // not decouple, and the shift-invert roots must be the dense first-order solver's (each the same root of
  // det(s^2 M + s D + K) = 0, paired with the same undamped mode). Second variant: the first joint has no spring but a
  // damper, so the chain slides as a whole: a rigid mode with roots 0 and a real negative one.
  const int bodies = 45;
  for (const bool sliding : {false, true}) {
    const solver::Model model = compile(damped_long_chain(
        bodies, [&](int i) { return sliding && i == 1 ? 0.0 : 1.0 + 0.05 * i; },
        [&](int i) { return i % 3 == 0 || (sliding && i == 1) ? 0.3 : 0.0; }));
    ModalOptions o;
    o.n_modes = 8;
    const ModalResult sparse = solver::modal_analysis(model, solver::make_state(model), o);
    o.method = ModalOptions::Method::Dense;
    const ModalResult dense = solver::modal_analysis(model, solver::make_state(model), o);
    ASSERT_FALSE(sparse.dense);
    ASSERT_TRUE(dense.dense);
    ASSERT_EQ(sparse.modes.size(), dense.modes.size());
    EXPECT_EQ(dense.modes[0].kind, sliding ? ModeKind::Rigid : ModeKind::Regular);
    const double scale = std::abs(dense.modes.back().roots[0]);
    for (size_t j = 0; j < dense.modes.size(); ++j) {
      const Mode &a = sparse.modes[j], &b = dense.modes[j];
      ASSERT_EQ(a.kind, b.kind) << "mode " << j + 1;
      for (int i = 0; i < 2; ++i)
        EXPECT_LT(std::abs(a.roots[i] - b.roots[i]), 1e-9 * (b.kind == ModeKind::Rigid ? scale : std::abs(b.roots[i])))
            << "mode " << j + 1 << " root " << i << ": " << a.roots[i] << " against " << b.roots[i];
      if (b.kind == ModeKind::Rigid) {
        EXPECT_LT(b.roots[0].real(), -1e-3 * scale);  // the damper's root
        EXPECT_LT(std::abs(b.roots[1]), 1e-9 * scale);
        continue;
      }
      EXPECT_GT(b.damping_ratio, 0.0) << "mode " << j + 1;
      EXPECT_NEAR(a.damping_ratio, b.damping_ratio, 1e-9) << "mode " << j + 1;
      EXPECT_EQ(a.overdamped, b.overdamped);
    }
  }
}
