// tests/validation/modal_validation_test.cpp — modes of a stocky beam against the Timoshenko beam's frequency
// equation (shear deformation and rotary inertia), where Euler-Bernoulli is off by percents; the GRM sample's
// natural frequencies against the spectrum peaks of its small-amplitude dynamics.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "solver/dynamic_solver.hpp"
#include "solver/inertia.hpp"
#include "solver/modal_analysis.hpp"
#include "tests/test_utils/compile_yaml.hpp"
#include "tests/test_utils/paths.hpp"

using namespace rf;

namespace {

// Steel (E = 2.1e11 Pa, G = E / 2.6, rho = 7850 kg/m^3), square section h = 0.1 m, L = 1 m (L / h = 10), shear
// coefficient kappa = 5/6: EI = E h^4 / 12, kappa G A, mu = rho h^2, rho I per length.
constexpr double kE = 2.1e11, kG = 2.1e11 / 2.6, kRho = 7850.0, kH = 0.1, kKappa = 5.0 / 6.0;
constexpr double kA = kH * kH, kI = kH * kH * kH * kH / 12.0;

// Pinned at both ends (a universal joint at the start holding the twist, a spherical joint at the end to a light
// slider on a prismatic joint along the axis), `elements` elements.
std::string stocky_pinned_beam(int elements) {
  auto num = [](double v) {
    char s[32];
    std::snprintf(s, sizeof s, "%.17g", v);
    return std::string(s);
  };
  const double kGA = kKappa * kG * kA;
  return "beams:\n  - {name: rod, start: [0, 0, 0], end: [1, 0, 0], elements: " + std::to_string(elements) +
         ",\n     section: {EA: " + num(kE * kA) + ", GA2: " + num(kGA) + ", GA3: " + num(kGA) +
         ", GJ: " + num(kG * 0.1406 * kH * kH * kH * kH) + ", EI2: " + num(kE * kI) + ", EI3: " + num(kE * kI) +
         ", mass_per_length: " + num(kRho * kA) + ", rotary_inertia: [" + num(2.0 * kRho * kI) + ", " + num(kRho * kI) +
         ", " + num(kRho * kI) +
         "]}}\n"
         "rigid_bodies:\n  - {name: slider, mass: 0.01, inertia: [1.0e-6, 1.0e-6, 1.0e-6], position: [1, 0, 0]}\n"
         "joints:\n"
         "  - {name: start_pin, type: universal, a: ground, b: rod.start, axis: [1, 0, 0], x_axis: [0, 1, 0]}\n"
         "  - {name: end_pin, type: spherical, a: slider, b: rod.end}\n"
         "  - {name: slide, type: prismatic, a: ground, b: slider, axis: [1, 0, 0]}\n";
}

// The lowest root omega^2 of the hinged-hinged Timoshenko beam's frequency equation for w = W sin(k x), psi = Psi
// cos(k x), k = n pi / L: mu J w^4 - (mu (EI k^2 + kGA) + J kGA k^2) w^2 + kGA EI k^4 = 0 (Timoshenko 1921; Han,
// Benaroya and Wei, "Dynamics of transversely vibrating beams using four engineering theories", J. Sound Vib. 225
// (1999) 935-988, the hinged-hinged beam).
double timoshenko_pinned_omega2(int n) {
  const double k = n * M_PI, EI = kE * kI, kGA = kKappa * kG * kA, mu = kRho * kA, J = kRho * kI;
  const double a = mu * J, b = mu * (EI * k * k + kGA) + J * kGA * k * k, c = kGA * EI * k * k * k * k;
  return (b - std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
}

}  // namespace

TEST(ModalValidation, StockyPinnedBeamMatchesTheTimoshenkoFrequencyEquation) {
  // L / h = 10: shear and rotary inertia lower omega_1, omega_2, omega_3 by 1.6 %, 5.8 %, 11.5 % below Euler-Bernoulli
  // ((n pi / L)^2 sqrt(EI / mu)); the discrete beam (shear-deformable helicoidal elements, lumped translational and
  // rotary inertia) converges to the Timoshenko roots at O(h^2).
  std::vector<double> error_40, error_80;
  for (const int elements : {40, 80}) {
    const test::Compiled c = test::compile_yaml(stocky_pinned_beam(elements));
    solver::ModalOptions o;
    o.n_modes = 12;
    const solver::ModalResult r = solver::modal_analysis(c.model, solver::make_state(c.model), o);
    // Bending modes along y (the section is square: each frequency twice, along y and z): the regular modes with
    // most of their kinetic energy (1 for the mass-normalised shape) in translation along y, in order.
    const std::vector<Mat6> mass = solver::compute_node_masses(c.model);
    std::vector<double> w2;
    for (const solver::Mode& mode : r.modes) {
      double y = 0.0;
      for (std::size_t n = 0; n < mode.shape.size(); ++n) y += mass[n](1, 1) * mode.shape[n][1] * mode.shape[n][1];
      if (mode.kind == solver::ModeKind::Regular && y > 0.5) w2.push_back(mode.eigenvalue);
    }
    ASSERT_GE(w2.size(), 3u) << elements;
    for (int n = 1; n <= 3; ++n) {
      const double expected = timoshenko_pinned_omega2(n), k = n * M_PI;
      const double euler_bernoulli = k * k * k * k * kE * kI / (kRho * kA);
      EXPECT_LT(expected / euler_bernoulli, 1.0 - 0.03 * n);  // the Timoshenko effect is large here
      const double e = std::sqrt(w2[n - 1] / expected) - 1.0;
      (elements == 40 ? error_40 : error_80).push_back(e);
      RecordProperty("error_" + std::to_string(elements) + "_" + std::to_string(n), std::to_string(e));
    }
  }
  for (int n = 0; n < 3; ++n) {
    EXPECT_LT(std::abs(error_80[n]), 2e-4 * (n + 1) * (n + 1)) << "mode " << n + 1 << ": " << error_80[n];
    // O(h^2): the error quarters per halving of the elements.
    EXPECT_NEAR(error_40[n] / error_80[n], 4.0, 0.2) << "mode " << n + 1;
  }
}

namespace {

// samples/grm/grm_flexible_joints.yaml with its drives held at 0 for the run (they start at t = 1000 s) and, instead
// of its loads, small forces f at the tip and at every body, each in its own direction, switched on in 1 ms (almost
// ideal steps: every mode is excited, about the reference state, which is the drives' and the springs' rest).
const char* const kGrmTapped[] = {"tip_c.end", "crank", "coupler", "rocker", "guide", "slider", "wrist"};

std::string grm_tapped(double f) {
  std::ifstream in(rf::test::source_path("samples/grm/grm_flexible_joints.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str().substr(0, text.str().find("\nloads:") + 1);
  for (std::size_t at = yaml.find("start: 0, end: 1}"); at != std::string::npos; at = yaml.find("start: 0, end: 1}"))
    yaml.replace(at, 17, "start: 1000, end: 1001}");
  yaml += "loads:\n";
  for (int i = 0; i < 7; ++i) {
    char load[200];
    std::snprintf(load, sizeof load,
                  "  - {type: force, point: %s, value: [%.17g, %.17g, %.17g], profile: {type: bang_bang, start: 0, "
                  "end: 0.001}}\n",
                  kGrmTapped[i], f * std::cos(1.1 * i), f * std::sin(1.1 * i), 0.5 * f * std::cos(2.3 * i));
    yaml += load;
  }
  return yaml + "analysis: {type: dynamic, duration: 1, step: 0.001}\n";
}

// |sum_k w_k x_k exp(-2 pi i f t_k)|^2 with the Hann window w_k: the windowed spectrum of x (mean removed) at f. The
// phasor is advanced by one complex product per sample.
double hann_power(const std::vector<double>& x, double dt, double f) {
  const std::size_t n = x.size();
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);
  const std::complex<double> step = std::polar(1.0, -2.0 * M_PI * f * dt);
  std::complex<double> phasor = 1.0, sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double w = 0.5 - 0.5 * std::cos(2.0 * M_PI * static_cast<double>(k) / static_cast<double>(n - 1));
    sum += w * (x[k] - mean) * phasor;
    phasor *= step;
  }
  return std::norm(sum);
}

}  // namespace

TEST(ModalValidation, GrmFrequenciesAreThePeaksOfItsSmallAmplitudeSpectrum) {
  // The GRM (flexible joints, K = 10) tapped at the tip and at its six bodies by 1 mN each: the trajectories of the
  // tapped points (x, y and z of each: 21 signals, each scaled to unit variance) oscillate about the deflected state in
  // its modes. Their summed Hann-windowed power spectrum over T = 240 s, evaluated by a hand-written DFT on a grid of
  // 1/16 of the resolution 1/T = 4.2 mHz, peaks within the resolution of each of the first 10 modes (0.306 to 1.896
  // Hz; each at least 4/T from its neighbours, the Hann main lobe's half width being 2/T). Generalized-alpha at
  // omega dt < 0.1 (dt = 8 ms) lengthens the periods by about (omega dt)^2 / 12 (the trapezoidal rule's; Chung &
  // Hulbert, J. Appl. Mech. 60 (1993) 371-375, for the generalized-alpha method), 7.5e-4 at 1.9 Hz: measured, the
  // peaks of modes 5 to 10 lie 0.26 to 1.56 mHz below the modal frequencies, those of modes 1 to 4 on them.
  const test::Compiled c = test::compile_yaml(grm_tapped(1e-3), rf::test::source_path("samples/grm/tapped.yaml"));
  ASSERT_TRUE(c.ok) << c.diagnostics;
  solver::ModalOptions mo;
  mo.n_modes = 10;
  const solver::ModalResult modes = solver::modal_analysis(c.model, solver::make_state(c.model), mo);
  std::vector<double> f;
  for (const solver::Mode& m : modes.modes) {
    ASSERT_EQ(m.kind, solver::ModeKind::Regular);
    f.push_back(m.frequency);
  }
  const double T = 240.0, dt = 8e-3;
  ASSERT_LT(2.0 * M_PI * f.back() * dt, 0.1);
  solver::DynamicOptions o;
  o.duration = T;
  o.step = dt;
  o.adaptive = false;
  o.rho_inf = 0.95;
  std::vector<int> observed;  // the tapped points
  for (const char* name : kGrmTapped)
    for (std::size_t p = 0; p < c.model.points.size(); ++p)
      if (c.model.points[p].name == name) observed.push_back(static_cast<int>(p));
  ASSERT_EQ(observed.size(), 7u);
  std::vector<std::vector<double>> signals(3 * observed.size());
  const solver::DynamicResult r = solver::solve_dynamic(c.model, o, [&](const solver::DynamicFrame& fr) {
    for (std::size_t p = 0; p < observed.size(); ++p) {
      const Vec3 x = solver::point_pose(c.model, *fr.X_WN, c.model.points[observed[p]]).p;
      for (int k = 0; k < 3; ++k) signals[3 * p + k].push_back(x[k]);
    }
  });
  ASSERT_TRUE(r.completed) << r.message;
  auto power = [&](double freq) {
    double sum = 0.0;
    for (const auto& x : signals) {
      // Each signal scaled to unit variance, so that a quiet coordinate's peaks count as much as a loud one's.
      double mean = 0.0, var = 0.0;
      for (double v : x) mean += v;
      mean /= static_cast<double>(x.size());
      for (double v : x) var += (v - mean) * (v - mean);
      if (var > 0.0) sum += hann_power(x, dt, freq) / var;
    }
    return sum;
  };
  const double resolution = 1.0 / T, grid = resolution / 16.0;
  int checked = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double gap = std::min(i > 0 ? f[i] - f[i - 1] : INFINITY, i + 1 < f.size() ? f[i + 1] - f[i] : INFINITY);
    if (gap < 4.0 * resolution) continue;
    // The largest power within +-2/T of the mode, and that it is a local maximum of the spectrum.
    double best_f = 0.0, best = -1.0;
    for (double g = f[i] - 2.0 * resolution; g <= f[i] + 2.0 * resolution; g += grid)
      if (const double p = power(g); p > best) best = p, best_f = g;
    EXPECT_LT(std::abs(best_f - f[i]), resolution) << "mode " << i + 1 << " at " << f[i] << " Hz: peak at " << best_f;
    EXPECT_GT(best, power(best_f - 2.0 * resolution)) << "mode " << i + 1;
    EXPECT_GT(best, power(best_f + 2.0 * resolution)) << "mode " << i + 1;
    RecordProperty("mode_" + std::to_string(i + 1), std::to_string(f[i]) + " Hz, peak " + std::to_string(best_f));
    ++checked;
  }
  EXPECT_EQ(checked, 10);  // 0.306 to 1.896 Hz, the closest two 0.039 Hz apart
}
