// solver/static_solver.hpp — large-deformation statics: Newton-Raphson on the Lie group with incremental
// loading and automatic cut-back. Node updates are H <- H exp(hat(dh)) with body-frame increments.
#pragma once
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "solver/assembly.hpp"
#include "solver/model.hpp"
#include "solver/state.hpp"
#include "solver/workspace.hpp"

namespace rf::solver {

struct StaticOptions {
  int load_steps = 1;                  // initial number of equal increments
  int max_load_steps = 1000;           // accepted + rejected increments before giving up
  double min_step = 1e-6;              // smallest load-factor increment
  int max_iterations = 25;             // Newton iterations per increment
  double residual_tolerance = 1e-10;   // ||r|| <= tol * max(||f_ext||, ||g_int||) (moments / model size)
  double increment_tolerance = 1e-10;  // ||dh|| (translations / model size, rotations in rad)
  // Read after every converged increment: once it holds true, solve_static stops there (result.interrupted).
  // Not owned; set from a signal handler, for example. Null: never.
  const std::atomic<bool>* stop = nullptr;
};

/// One converged load increment.
struct StaticStep {
  int step = 0;                 // 1, 2, ... (0 is the unloaded reference)
  double load_factor = 0.0;
  int iterations = 0;
  const std::vector<SE3>* X_WN = nullptr;  // node poses (valid during the callback)
  const Workspace* ws = nullptr;           // forces, strains and stresses at this state
  const Eigen::VectorXd* constraint_forces = nullptr;  // joint multipliers (n_constraints)
  const std::vector<double>* joint_q = nullptr;        // joint coordinates (n_joints), continuous along the path
  const State* state = nullptr;                        // all of the above
};

struct StaticResult {
  bool converged = false;
  bool interrupted = false;     // stopped by options.stop before load factor 1
  std::string message;          // why it stopped, with the load factor reached
  double load_factor = 0.0;     // last converged load factor
  int steps = 0;                // accepted increments
  int rejected_steps = 0;       // increments cut back
  int newton_iterations = 0;    // all iterations, including those of rejected increments
  std::vector<SE3> X_WN;        // node poses at the last converged load factor
  Eigen::VectorXd reactions;    // (6 n_nodes) support reactions on the structure, node body frames
  std::vector<std::string> warnings;  // e.g. an unstable equilibrium passed and the branch switched
  Eigen::VectorXd constraint_forces;  // (n_constraints) joint multipliers: the force (N) or moment (N m)
                                      // each constraint row exerts, at the last converged state
};

/// What one call of step_static did.
struct IncrementReport {
  bool converged = false;        // the state advanced to a converged load factor
  int iterations = 0;            // Newton iterations of the accepted increment
  int newton_iterations = 0;     // all iterations: cut-back attempts and branch switching included
  int rejected = 0;              // increments cut back
  std::string failure;           // why no increment converged (when !converged)
  std::vector<std::string> warnings;  // an unstable equilibrium passed, the branch switched
};

/// Advances `state` by one converged load increment towards load factor 1, with the step control of
/// solve_static: a secant predictor from state.control, cut-back on failure, bisection of a critical load
/// and a switch to a stable branch when the followed equilibrium turns unstable. On success state holds the
/// new poses, multipliers, joint coordinates and load factor, and ws the forces, strains and stresses there;
/// otherwise state is unchanged but for its step control. ws must come from make_workspace(model); keep it
/// from call to call to repeat solve_static bit for bit (its factorisation is refactored in place; a fresh
/// one gives the same solution to the tolerances).
/// Throws std::invalid_argument for bad options or a state that does not fit the model (see check_state), or
/// when state.load_factor is already 1.
IncrementReport step_static(const Model& model, State& state, Workspace& ws, const StaticOptions& options);

/// Throws std::invalid_argument naming the option that is out of range (load_steps >= 1, max_load_steps >= 1,
/// 0 < min_step <= 1, max_iterations >= 1, tolerances > 0).
void check_static_options(const StaticOptions& options);

/// Solves g_int(H) = lambda f_ext(H) from lambda = 0 to 1 by step_static. `on_step` is called after every
/// converged increment (for streaming results to disk). Never throws on non-convergence: see result.message; throws
/// std::invalid_argument for options out of range.
StaticResult solve_static(const Model& model, const StaticOptions& options,
                          const std::function<void(const StaticStep&)>& on_step = {});

}  // namespace rf::solver
