// solver/controllers.hpp — feedback controllers in the loop of the dynamics (the model file's `controllers:`): each
// samples a measurement through its sensor (delay, quantisation), compares it with a target history and writes one
// solver input (state.hpp's Inputs: a joint force, a motion drive's target, a load's or an actuation's level), held
// between samples (zero-order hold). The compiled description lives in Model::controllers, what changes from sample
// to sample in State::controllers; step_dynamic lands on the sampling instants and updates them after every
// accepted step, initial_dynamic_state at t = 0, so solve_dynamic, the library's Simulation and `rodforge run` all
// run them the same way.
#pragma once
#include <Eigen/Core>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/types.hpp"
#include "solver/time_profile.hpp"

namespace rf::solver {

struct Model;
struct State;

/// Where a solver input is in Inputs: which vector and which entry.
struct InputSlot {
  enum class Kind { JointForce, JointTarget, LoadLevel } kind = Kind::LoadLevel;
  int index = -1;  // joint (JointForce, JointTarget) or model-file load (LoadLevel)
};

/// A PID controller: u = offset + kp e + I + D with e = target - measurement, the derivative term low-pass
/// filtered, the command saturated to [min, max] with anti-windup of the integral. Or a state feedback:
/// u = offset - K x on the state x = [z; z'] of the linear model about an equilibrium (state_space.hpp), one
/// command per row of K, each saturated to [min, max].
struct Controller {
  std::string name;
  enum class Law { Pid, StateFeedback } law = Law::Pid;

  // ---- what is measured: a joint's coordinate q [rad | m], a component of a named point's world position [m], or
  // of its rotation from the reference state, the rotation vector log(R R_0^T) in world axes [rad] (|angle| < pi)
  enum class Measure { JointCoordinate, PointPosition, PointRotation } measure = Measure::JointCoordinate;
  int joint = -1;     // JointCoordinate
  int point = -1;     // PointPosition, PointRotation: Model::points
  int component = 0;  // PointPosition, PointRotation: 0, 1, 2 for x, y, z

  // ---- the sensor: the controller sees the measurement `delay` seconds late (linearly interpolated between the
  // states at step ends; before t = 0 the initial value), rounded to a multiple of `quantization` (0: exact). A
  // state feedback's sensor does so on each component of x, with that component's resolution.
  double delay = 0.0;
  double quantization = 0.0;
  Eigen::VectorXd state_quantization;  // state feedback: (2 n_dof) resolution of each component of x; 0: exact

  TimeProfile target;  // r(t), in the measurement's unit

  // ---- the law
  double kp = 0.0, ki = 0.0, kd = 0.0;
  double derivative_filter = 0.0;          // [s] time constant T_f of D' = (kd e' - D) / T_f (backward Euler); 0: none
  bool derivative_on_measurement = false;  // D from -y instead of e (no kick when the target jumps)
  double offset = 0.0;                     // command at zero error (a feed-forward or bias)
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  enum class AntiWindup { Clamp, BackCalculation, None } anti_windup = AntiWindup::Clamp;
  double tracking_time = 0.0;  // [s] back-calculation: I' += (u_sat - u) / tracking_time

  double sample_period = 0.0;  // [s] 0: every accepted step

  InputSlot command;         // the input it writes (a state feedback: its first command)
  std::string command_name;  // "joint.shoulder.force" (tables, messages)

  // ---- state feedback: z from the node increments dh = log(X_about^-1 X) on the free dofs by the least-squares
  // inverse of the linear model's N (z' likewise from the body twists), so that x is the linear model's state.
  Eigen::MatrixXd gain;                    // K (n_commands x 2 n_dof)
  Eigen::MatrixXd N_pinv;                  // (N^T N)^-1 N^T (n_dof x n_free)
  std::vector<int> free_dof;               // (n_free) node dof 6 node + k of each free dof, as StateSpaceModel's
  std::vector<SE3> about_X_WN;             // (n_nodes) the poses x is measured from
  std::vector<InputSlot> commands;         // (n_commands) the inputs written, one per row of K
  std::vector<std::string> command_names;  // (n_commands)
  Eigen::VectorXd offsets;                 // (n_commands) u_ref
};

/// What a controller carries from sample to sample, and its signals at the last one (tables/controllers.csv).
struct ControllerMemory {
  double next_sample = 0.0;  // [s] the next sampling instant (every step: 0, i.e. at every update)
  double last_sample = std::numeric_limits<double>::quiet_NaN();  // [s] time of the last sample, NaN before the first
  double integral = 0.0;                                          // I
  double derivative = 0.0;                                        // D (filtered)
  double last_signal = 0.0;  // e (or -y) at the last sample, for the difference quotient
  // The signals at the last sample.
  double target = 0.0, measurement = 0.0, error = 0.0, command = 0.0;
  bool saturated = false;
  // A state feedback's state x as its sensor gives it and commands u at the last sample (target, measurement and
  // error stand for x_1, command for u_1 in the tables).
  Eigen::VectorXd state, commands;
  // A state feedback's scratch, sized with the memory so that sampling allocates nothing: the free dofs'
  // increments and twists (n_free), the exact x at the state (2 n_dof) and the commands before saturation.
  Eigen::VectorXd dh, twist, raw_state, unsaturated;
  // The sensor's history for the delay: (time, raw value) at step ends, `history_width` values per time (1, or
  // 2 n_dof for a state feedback's x), a ring buffer grown by doubling (so a steady run allocates nothing once it
  // holds `delay` worth of steps).
  std::vector<double> history_t, history_y;
  int history_head = 0, history_size = 0, history_width = 1;
};

/// A controller's measurement or command that is not finite: the run stops there (solve_dynamic reports it as its
/// failure, with the results so far).
struct ControllerError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The controllers' state at the start of a run: nothing sampled yet, a state feedback's vectors sized.
std::vector<ControllerMemory> make_controller_memory(const Model& model);

/// The earliest sampling instant after state.time of a controller with a sample period, or +inf (none, or all
/// sample at every step): step_dynamic shortens a step to end there.
double next_sampling_time(const Model& model, const State& state);

/// After an accepted step (and at t = 0): records the measurements in the sensors' histories, samples the
/// controllers due at state.time and writes their commands into state.inputs (sized on first use, NaN elsewhere).
/// Reads the poses and joint coordinates of `state` only. Throws ControllerError naming the controller and the time
/// when a measurement or a command is not finite.
void update_controllers(const Model& model, State& state);

/// A state feedback's exact x = [z; z'] at the state (before its sensor): z = N^+ dh with dh = log(X_about^-1 X_WN) on
/// the free dofs (the solvers' right-trivialised increments, H <- H exp(dh)), z' = N^+ v with v the body twists there.
Eigen::VectorXd feedback_state(const Controller& c, const State& state);

/// The measured quantity of `c` at the state (before its sensor).
double controller_measurement(const Model& model, const Controller& c, const State& state);

}  // namespace rf::solver
