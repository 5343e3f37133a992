// include/rodforge/simulation.hpp — library API: a model or project file (or one built in code) as a simulation stepped
// from code, with inputs set between steps (a controller's commands), its state read back, and the CLI's outputs
// (docs/library.md).
#pragma once
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "rodforge/document.hpp"

namespace rodforge {

/// A bad file, value or input name, or a failed step. For a model or project file, what() holds every error as
/// the CLI prints it: "FILE:LINE:COL: error: ...", one per line; for a Document, each names its key path instead:
/// "model (built in code): beams[0].section.radius: error: ...".
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<double, 9>;  // row-major

/// A frame moving in world: position, rotation R_WF (row-major; columns are the frame's axes in world),
/// quaternion [w, x, y, z], and velocities in world (dynamics; 0 at rest).
struct FrameState {
  Vec3 position{};
  Mat3 rotation{};
  std::array<double, 4> quaternion{};
  Vec3 velocity{};          // [m/s] of the frame's origin
  Vec3 angular_velocity{};  // [rad/s]
};

/// A node of the compiled model: its pose and its body twist [v; w] (components in the node frame, as
/// tables/nodes.csv writes them).
struct NodeState {
  std::string name;
  FrameState frame;
  std::array<double, 6> twist{};  // [v; w] body frame
};

/// A joint: coordinate q (revolute angle, continuous past +-pi, or prismatic translation; NaN for other types) with
/// its rates, the actuator's generalized force (driven or force-input joints, else NaN), and the wrench
/// [force; moment] the joint exerts on its child in the child's joint frame (as tables/joints.csv).
struct JointState {
  std::string name;
  std::string type;  // "revolute", "prismatic", ...
  double q = 0.0, q_dot = 0.0, q_ddot = 0.0;
  double drive_force = 0.0;
  std::array<double, 6> wrench{};
};

/// One beam element's section: strain from the reference shape [axial, shear y, shear z, torsion, bend y,
/// bend z] and section forces [N, Vy, Vz, T, My, Mz] in the section frame (as tables/elements.csv).
struct SectionState {
  double s = 0.0;  // [m] arc length of the element's middle along its beam
  std::array<double, 6> strain{};
  std::array<double, 6> stress{};
};

/// Everything at once (Simulation::state()); the per-item accessors compute one item only.
struct State {
  double time = 0.0;
  std::vector<NodeState> nodes;
  std::map<std::string, FrameState> points, bodies;
  std::map<std::string, JointState> joints;
  std::map<std::string, std::vector<SectionState>> beams;
};

/// A model-file controller (`controllers:`) at its last sample, as a row of tables/controllers.csv: its target,
/// the measurement as its sensor gave it (delayed, quantised), the error, the command it holds on its input, and
/// whether that command is at a limit. Before the first sample the time is NaN.
struct ControllerState {
  std::string name;
  std::string input;        // the input it writes: "joint.hinge.force", ...
  double sampled_at = 0.0;  // [s] time of the last sample
  double target = 0.0, measurement = 0.0, error = 0.0, command = 0.0;
  bool saturated = false;
};

struct Options {
  bool allow_large = false;  // past the run size limits (docs/limits.md), as `--allow-large`
};

class Simulation;
/// Called after every accepted step (and once at t = 0 by run()); may call set_input. An exception from it stops
/// the run and propagates.
using StepCallback = std::function<void(Simulation&)>;

/// A model or project file built as `rodforge run FILE --set NAME=VALUE` builds it, at t = 0 (its initial state:
/// at rest, or the static equilibrium of `initial_state: static`). Stepping needs `analysis: {type: dynamic}`; the
/// steps are those `rodforge solve` takes (the same step control, landing on every output time), so with no input
/// set the trajectory is the CLI's, bit for bit.
///
/// Inputs (names from input_names()): each replaces the model's profile value from the next step on, held (zero
/// rate), until clear_input gives the profile back. Inputs set before the first step act from t = 0: the initial
/// accelerations are made with them.
///   joint.NAME.force   generalized force on a revolute or prismatic joint's coordinate [N m] or [N]: replaces a
///                      force drive's profile, or acts on a free or flexible joint alongside its spring
///   joint.NAME.target  prescribed coordinate [rad] or [m] of a joint with a motion drive (rigid, or a series elastic
///                      actuator); on a rigid drive it should follow a smooth trajectory (a jump moves the joint in
///                      one step)
///   load.N             multiplier of the model file's loads[N] (force, moment, gravity, distributed, active stress),
///                      replacing its profile's value (1 for a constant load)
///   actuation.BEAM     the same for the active-stress load on beam BEAM (the pressure of a pneumatic chamber)
class Simulation {
 public:
  /// Throws Error with the CLI's file:line:col messages when the file, a value or the model is bad.
  explicit Simulation(const std::string& file, const std::map<std::string, double>& set = {},
                      const Options& options = {});
  explicit Simulation(const char* file, const std::map<std::string, double>& set = {}, const Options& options = {});
  /// A model or project file built in code, read as a file of that content is: the same checks and messages, each
  /// naming its key path. Its relative file references (profile tables, meshes, gain matrices) start from
  /// `base_dir` ("": the current directory). `set` changes its values by path as for a file.
  explicit Simulation(const Document& model, const std::map<std::string, double>& set = {}, const Options& options = {},
                      const std::string& base_dir = "");
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const std::string& file() const;            // "" when built from a Document
  std::string analysis() const;               // "static", "dynamic", "modal" or "linearize"
  double time() const;                        // [s]
  double duration() const;                    // [s] the model's analysis.dynamics.duration
  int steps() const;                          // accepted steps so far
  std::vector<std::string> warnings() const;  // the model's warnings, as the CLI prints them

  /// One accepted time step; false (and nothing done) at the duration. Throws Error when the step fails (the
  /// state is then unchanged) or the analysis is not dynamic.
  bool step();
  /// Steps until time() >= t (or the duration), calling `callback` after each step. Returns the steps taken.
  int run_until(double t, const StepCallback& callback = {});

  /// Sets an input (see the class comment); throws Error naming the nearest input for an unknown name, or saying
  /// why the joint takes no such input, and for a value that is NaN or infinite (naming the input and the time: a
  /// controller's division by zero is an error, not the profile back).
  void set_input(const std::string& name, double value);
  /// The model's profile for the input again, from the next step on.
  void clear_input(const std::string& name);
  double input(const std::string& name) const;  // NaN: not set
  std::vector<std::string> input_names() const;

  std::vector<std::string> point_names() const;
  std::vector<std::string> body_names() const;
  std::vector<std::string> joint_names() const;
  std::vector<std::string> beam_names() const;
  int node_count() const;
  FrameState point(const std::string& name) const;
  FrameState body(const std::string& name) const;  // at the body's centre of gravity, in its principal axes
  JointState joint(const std::string& name) const;
  NodeState node(int index) const;
  std::vector<SectionState> sections(const std::string& beam) const;
  State state() const;

  /// Every node's world position in the Simulation's own stepped state, without a copy: node n's [x, y, z] are
  /// data[n * stride + k]. The memory is the Simulation's for its lifetime and each step() updates it in place (a
  /// run() works on a state of its own and leaves it as it was).
  struct PositionsView {
    const double* data = nullptr;
    int count = 0;   // nodes
    int stride = 0;  // doubles from one node's x to the next's
  };
  PositionsView node_positions_view() const;

  /// The model file's controllers, in its order, at their last sample (inside run(): the run's).
  std::vector<std::string> controller_names() const;
  ControllerState controller(const std::string& name) const;
  std::vector<ControllerState> controllers() const;

  /// Solves the model from t = 0 into `folder` as `rodforge run FILE --set ... -o folder` does (folder/model/
  /// holds the built model, model.yaml, which `rodforge solve` runs as this did, also for a Document; then tables,
  /// VTK files, summary.json ...), with the inputs set so far acting from t = 0
  /// and `callback` called at t = 0 and after every step (dynamics), where it may set inputs. The stepped
  /// state of this Simulation is left as it was. Throws Error with the CLI's messages when the run fails or its
  /// results cannot be written. An exception from the callback (a set_input with NaN) stops the run: summary.json says
  /// "failed" with the time and the exception's message, the frames so far are written, and the exception propagates.
  /// realtime > 0 paces a dynamic run to the wall clock at that many simulated seconds per second, as
  /// `rodforge run --realtime=SPEED`: the callback sees each state no earlier than it is due, and summary.json's
  /// "realtime" says how late the steps were (docs/outputs.md). Throws Error for a realtime that is negative or not
  /// finite, or > 0 on an analysis that is not dynamic.
  void run(const std::string& folder, const StepCallback& callback = {}, double realtime = 0.0);

  struct Impl;

 private:
  void start(const std::map<std::string, double>& set, const Options& options);
  std::unique_ptr<Impl> impl_;
};

}  // namespace rodforge
