// solver/dynamic_solver.hpp — time integration on the Lie group: the generalized-alpha method of Bruls,
// Cardona & Arnold (Mech. Mach. Theory 48 (2012) 121-137) for M v_dot - ad(v)^T M v + g_int(H) = f_ext(H, t),
// with body twists v, H <- H exp(h dq) and Newton iterations on the accelerations.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "solver/assembly.hpp"
#include "solver/model.hpp"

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
};

struct DynamicResult {
  bool completed = false;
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

/// Integrates from the reference state at rest (or from `initial_pose`, e.g. a static equilibrium, and
/// with `initial_velocity`, node body twists) over options.duration. Calls on_frame at t = 0 and at
/// every output time.
DynamicResult solve_dynamic(const Model& model, const DynamicOptions& options,
                            const std::function<void(const DynamicFrame&)>& on_frame = {},
                            const std::vector<Vec6>* initial_velocity = nullptr,
                            const std::vector<SE3>* initial_pose = nullptr);

/// Elastic energy of all elements from the strains in ws (after compute_internal_forces).
double elastic_energy(const Model& model, const Workspace& ws);

}  // namespace rf::solver
