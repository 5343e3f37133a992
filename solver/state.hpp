// solver/state.hpp — what the solvers advance: the configuration and motion at one time (or load factor),
// with the step control and energy balance carried from step to step. Scratch lives in the Workspace.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "common/types.hpp"
#include "solver/model.hpp"

namespace rf::solver {

/// How the next step or increment is sized, carried from one call of step_dynamic / step_static to the next.
struct StepControl {
  // ---- dynamics
  double h = 0.0;              // [s] next time step to try; 0: DynamicOptions::step
  int easy_steps = 0;          // steps in a row that converged in a few iterations (step growth without error control)
  // ---- statics
  double dlambda = 0.0;        // next load increment to try; 0: 1 / StaticOptions::load_steps
  double last_dlambda = 0.0;   // last accepted increment for the secant predictor, 0: no prediction
  std::vector<SE3> X_prev;     // node poses of the converged state before this one (the predictor's base)
  int reference_sign = 0;      // sign of det K at the start of the load path (0: not yet factorized)
  int attempts = 0;            // load increments tried, accepted and rejected
};

/// Energy balance of a trajectory: integrals since t = 0 (trapezoidal rule) and the rates at the state.
struct EnergyBalance {
  double gravitational = 0.0;     // [J] potential of the gravity loads, -sum m g . x
  double external_work = 0.0;     // [J] work of the other external loads
  double dissipated = 0.0;        // [J] energy dissipated by joint dampers
  double drive_work = 0.0;        // [J] work of the joint drives and beam actuations
  double load_power = 0.0;        // [W] power of the non-gravity loads at the state
  double dissipation_rate = 0.0;  // [W] power dissipated by joint dampers at the state
  double drive_power = 0.0;       // [W] power of the drives and actuations at the state
};

/// Values set from outside while stepping (a controller's commands), each replacing what the model's profile
/// would give from the next step on; NaN: the model's own. An empty vector: no input of that kind, as make_state
/// leaves them (results are then those of the model alone, bit for bit). Read by the assembly through DriveTime.
/// In statics each value grows with the load factor, as the profile's final value it stands for does.
struct Inputs {
  // (n_joints) generalized force on a revolute or prismatic joint's coordinate [N m] or [N]: replaces a force
  // drive's tau(t); on any other joint with a coordinate that is not rigidly driven it acts alongside its spring.
  std::vector<double> joint_force;
  // (n_joints) prescribed coordinate q_d of a motion drive (rigid, or a series elastic actuator's far end)
  // [rad] or [m], held: its rate and acceleration are 0.
  std::vector<double> joint_target;
  // (Model::n_load_items) multiplier of the model file's loads[i] (a force, moment, gravity, distributed load or
  // active stress), replacing its profile's value (1 for a constant load).
  std::vector<double> load_level;
};

struct State {
  double time = 0.0;              // [s] (dynamics)
  double load_factor = 0.0;       // statics: fraction of the loads and drives applied; dynamics: 1
  std::vector<SE3> X_WN;          // (n_nodes) node poses in world
  std::vector<Vec6> v;            // (n_nodes) node body twists [v; w]
  std::vector<Vec6> vdot;         // (n_nodes) node body accelerations
  std::vector<Vec6> a;            // (n_nodes) generalized-alpha pseudo-accelerations
  Eigen::VectorXd lambda;         // (n_constraints) joint multipliers: force (N) or moment (N m) of each row
  std::vector<double> joint_q;    // (n_joints) joint coordinates, continuous along the path: revolute angles
                                  // past +-pi keep counting the turns (atan2 alone would wrap them, and a
                                  // torsion spring would snap); NaN for joints without a coordinate
  StepControl control;
  EnergyBalance energy;           // dynamics
  Inputs inputs;                  // set by a caller between steps, and by the model's controllers; empty: none
  // The inputs the last step (or the initial state) made vdot, a, lambda and the energy's powers with: step_dynamic
  // first corrects them for what changed since (dynamic_solver.cpp, correct_for_input_jump).
  Inputs stepped_inputs;
  std::vector<ControllerMemory> controllers;  // (Model::controllers) dynamics: their memory and last signals
};

/// The reference configuration at rest: node_X0, zero twists, accelerations and multipliers, t = 0, load factor 0.
State make_state(const Model& model);

/// Throws std::invalid_argument naming the field when a size of `state` does not match the model or a pose,
/// twist, acceleration or multiplier is not finite.
void check_state(const Model& model, const State& state);

}  // namespace rf::solver
