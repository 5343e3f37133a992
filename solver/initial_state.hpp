// solver/initial_state.hpp — the static equilibrium a dynamic analysis may start from: every load and
// drive held at its value at the start time, solved by the static solver.
#pragma once
#include "solver/model.hpp"
#include "solver/static_solver.hpp"

namespace rf::solver {

/// The model with every load scaled by its profile at time t and every drive held at its value at t
/// (profiles replaced by constants), so that statics at load factor 1 is the equilibrium at t.
Model frozen_at(const Model& model, double t);

/// Static equilibrium of the model under its loads and drives at time t (at rest).
StaticResult solve_equilibrium_at(const Model& model, double t, const StaticOptions& options);

}  // namespace rf::solver
