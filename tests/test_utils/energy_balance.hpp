// tests/test_utils/energy_balance.hpp — the energy balance of a dynamic run, for validation tests: what the
// integrator conserves (kinetic + elastic + gravitational energy - the loads' and drives' work + the dampers'
// dissipation), and its largest drift over a solve.
#pragma once
#include <algorithm>
#include <cmath>

#include "solver/dynamic_solver.hpp"

namespace rf::test {

inline double conserved_energy(const solver::DynamicFrame& f) {
  return f.kinetic + f.elastic + f.gravitational - f.external_work - f.drive_work + f.dissipated;
}

struct EnergyDrift {
  double drift = 0.0;  // [J] largest |conserved_energy - its value at the first frame|
  double work = 0.0;   // [J] largest |drive_work|: the scale of the drift
  solver::DynamicResult result;
};

inline EnergyDrift energy_drift(const solver::Model& m, const solver::DynamicOptions& o) {
  EnergyDrift out;
  double start = NAN;
  out.result = solver::solve_dynamic(m, o, [&](const solver::DynamicFrame& f) {
    const double e = conserved_energy(f);
    if (std::isnan(start)) start = e;
    out.drift = std::max(out.drift, std::abs(e - start));
    out.work = std::max(out.work, std::abs(f.drive_work));
  });
  return out;
}

}  // namespace rf::test
