// solver/initial_state.cpp — freezing the time histories at one instant for a static pre-solve.
#include "solver/initial_state.hpp"

namespace rf::solver {

Model frozen_at(const Model& model, double t) {
  Model m = model;
  for (NodalLoad& l : m.loads) {
    if (l.profile < 0) continue;
    const double factor = model.profiles[l.profile].value(t);
    l.force *= factor;
    l.moment *= factor;
    l.profile = -1;
  }
  for (BeamActuation& a : m.actuations) {
    if (a.profile < 0) continue;
    const double factor = model.profiles[a.profile].value(t);
    for (Vec6& shift : a.rest_strain_shift) shift *= factor;
    a.profile = -1;
  }
  // Drives keep their profile slot, now a constant: statics uses load_factor times its final value.
  for (Joint& j : m.joints) {
    if (j.profile < 0) continue;
    TimeProfile held;
    held.to = model.profiles[j.profile].value(t);
    m.profiles[j.profile] = held;
  }
  return m;
}

StaticResult solve_equilibrium_at(const Model& model, double t, const StaticOptions& options) {
  return solve_static(frozen_at(model, t), options);
}

}  // namespace rf::solver
