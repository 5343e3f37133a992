// solver/dynamic_solver.hpp — time integration on the Lie group: the generalized-alpha method of Bruls,
// Cardona & Arnold (Mech. Mach. Theory 48 (2012) 121-137) for M v_dot - ad(v)^T M v + g_int(H) = f_ext(H, t),
// with body twists v, H <- H exp(h dq) and Newton iterations on the accelerations.
#pragma once
#include <atomic>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "solver/assembly.hpp"
#include "solver/model.hpp"
#include "solver/state.hpp"
#include "solver/workspace.hpp"

namespace rf::solver {

struct DynamicOptions {
  double duration = 1.0;         // [s]
  double step = 1e-3;            // [s] time step (the largest one when adaptive)
  double output_interval = 0.0;  // [s] 0: every step
  double rho_inf = 0.9;          // spectral radius at infinite frequency, in [0, 1]
  int max_iterations = 20;       // Newton iterations per step
  double tolerance = 1e-8;       // on the scaled Newton correction, relative to the step's motion
  bool adaptive = true;          // halve the step when Newton fails, grow back after easy steps
  double min_step = 1e-9;        // [s] give up below this step
  // Local error control (adaptive only; 0: off): the step is rejected and shrunk when the estimate
  // h^2 |beta - 1/6| |a_{n+1} - a_n| of its local error (Zienkiewicz & Xie 1991, on the pseudo-
  // accelerations; translations over the model size, rotations in rad) exceeds this, and grown when it
  // is well below.
  double error_tolerance = 0.0;
  // Read after every accepted step: once it holds true, solve_dynamic stops there (result.interrupted). Not
  // owned; set from a signal handler, for example. Null: never.
  const std::atomic<bool>* stop = nullptr;
  // solve_dynamic calls it with the state at t = 0 and after every accepted step (and its frame), before the
  // next step: a controller sets state.inputs there. An exception from it ends the solve and propagates.
  std::function<void(State&, const Workspace&)> control;
  // Inputs from t = 0 (initial_dynamic_state's), or null: none. Not owned.
  const Inputs* inputs = nullptr;
};

/// One stored state.
struct DynamicFrame {
  int step = 0;                   // output counter (0 = initial state)
  double time = 0.0;
  const std::vector<SE3>* X_WN = nullptr;
  const std::vector<Vec6>* v = nullptr;     // body twists
  const std::vector<Vec6>* vdot = nullptr;  // body accelerations
  const Workspace* ws = nullptr;            // internal and external forces, strains, stresses
  double kinetic = 0.0;                     // [J]
  double elastic = 0.0;                     // [J]
  double gravitational = 0.0;               // [J] potential of the gravity loads, -sum m g . x
  double external_work = 0.0;               // [J] work of the other external loads since t = 0
  double dissipated = 0.0;                  // [J] energy dissipated by joint dampers since t = 0
  double drive_work = 0.0;                  // [J] work of the joint drives (motions and forces) since t = 0
  int iterations = 0;                       // Newton iterations of the step that reached this frame
  const Eigen::VectorXd* constraint_forces = nullptr;  // joint multipliers (n_constraints)
  const std::vector<double>* joint_q = nullptr;        // joint coordinates (n_joints), continuous in time
  const State* state = nullptr;                        // all of the above
};

struct DynamicResult {
  bool completed = false;
  bool interrupted = false;      // stopped by options.stop before the end
  std::string message;
  double time = 0.0;             // time reached
  int steps = 0;                 // accepted time steps
  int rejected_steps = 0;
  int newton_iterations = 0;
  int factorizations = 0;        // numerical factorizations of the iteration matrix (the symbolic one is done once)
  int frames = 0;                // stored frames, initial one included
  std::vector<SE3> X_WN;
  std::vector<Vec6> v;
};

/// What one call of step_dynamic did.
struct StepReport {
  bool accepted = false;       // the state advanced by one time step
  double h = 0.0;              // [s] the accepted step
  int iterations = 0;          // Newton iterations of the accepted step
  int newton_iterations = 0;   // all iterations, rejected attempts included
  int rejected = 0;            // attempts rejected (Newton failed, or the local error was too large)
  int factorizations = 0;      // numerical factorisations of the iteration matrix
  bool on_output = false;      // the step ended on t_output or on options.duration
  std::string failure;         // why no step was accepted (when !accepted)
  // The step was accepted but a controller could not sample its end (a measurement or command not finite,
  // controllers.hpp's ControllerError): why. The run cannot go on from this state.
  std::string controller_failure;
};

/// The state at t = 0: the reference poses at rest, or `initial_pose` (e.g. a static equilibrium, n_nodes)
/// with `initial_velocity` (node body twists, n_nodes; else Model::node_v0), held dofs at rest, consistent
/// accelerations and multipliers, and the energy rates at t = 0. ws (from make_workspace(model)) is left with
/// the forces, strains and stresses of that state. Throws std::invalid_argument when a given initial pose or
/// velocity has the wrong size or a non-finite entry.
/// `inputs` (sized as State::inputs; null: none) are the state's from t = 0, in its accelerations and multipliers.
State initial_dynamic_state(const Model& model, Workspace& ws, const std::vector<Vec6>* initial_velocity = nullptr,
                            const std::vector<SE3>* initial_pose = nullptr, const Inputs* inputs = nullptr);

/// Advances `state` by one accepted time step with the step control of solve_dynamic: the step tried is
/// state.control.h (options.step at first), shortened to end on options.duration or, when t_output is
/// finite, on t_output if it would reach it; Newton failures halve it and a too large local error shrinks
/// it (adaptive), and the next step is sized from this one into state.control. On success state holds the
/// new poses, twists, accelerations, multipliers, joint coordinates, time and energy balance, and ws the
/// forces, strains and stresses there; otherwise state is unchanged but for its step control.
/// ws must come from make_workspace(model); keep it from step to step to repeat solve_dynamic bit for bit
/// (it holds the iteration matrix reused across steps; a fresh one is rebuilt, to the same tolerances).
/// Throws std::invalid_argument for bad options, a state that does not fit the model (see check_state),
/// a state at or past options.duration, or t_output not after state.time.
StepReport step_dynamic(const Model& model, State& state, Workspace& ws, const DynamicOptions& options,
                        double t_output = INFINITY);

/// Throws std::invalid_argument naming the option that is out of range (duration >= 0, step > 0,
/// output_interval >= 0, rho_inf in [0, 1], max_iterations >= 1, tolerance > 0, min_step > 0,
/// error_tolerance >= 0, all finite).
void check_dynamic_options(const DynamicOptions& options);

/// Integrates from initial_dynamic_state(model, ws, initial_velocity, initial_pose) over options.duration
/// by step_dynamic, landing on every output time. Calls on_frame at t = 0 and at every output time.
/// Never throws on non-convergence (see result.message); throws std::invalid_argument as step_dynamic and
/// initial_dynamic_state do.
DynamicResult solve_dynamic(const Model& model, const DynamicOptions& options,
                            const std::function<void(const DynamicFrame&)>& on_frame = {},
                            const std::vector<Vec6>* initial_velocity = nullptr,
                            const std::vector<SE3>* initial_pose = nullptr);

/// Elastic energy of all elements from the strains in ws (after compute_internal_forces).
double elastic_energy(const Model& model, const Workspace& ws);

}  // namespace rf::solver
