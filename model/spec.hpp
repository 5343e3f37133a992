// model/spec.hpp — the model file as plain structs: human names, optional fields and the
// YAML location of every element, before anything is resolved or indexed. Produced by read_spec(),
// consumed by compile_model(). Units are SI throughout (m, kg, s, N, rad).
#pragma once
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostics.hpp"
#include "common/types.hpp"
#include "solver/time_profile.hpp"

namespace rf::model {

/// Isotropic linear-elastic material.
struct MaterialSpec {
  SourceLoc src;
  std::string name;
  double E = 0.0;                 // Young's modulus [Pa]
  std::optional<double> nu;       // Poisson's ratio [-]
  std::optional<double> G;        // shear modulus [Pa]; G = E / (2 (1 + nu)) when only nu is given
  double density = 0.0;           // [kg/m^3]
};

/// A cross-section shape with closed-form properties.
struct ShapeSpec {
  SourceLoc src;
  enum class Kind { None, Circle, Tube, Rectangle } kind = Kind::None;
  double radius = 0.0;        // circle
  double outer_radius = 0.0;  // tube
  double inner_radius = 0.0;  // tube
  double width = 0.0;         // rectangle, along the section's local y axis
  double height = 0.0;        // rectangle, along the section's local z axis
};

/// Section of a beam: either explicit stiffness and inertia, or material + shape.
/// Order of the 6 strain/stress components: [axial, shear_y, shear_z, torsion, bending_y, bending_z].
struct SectionSpec {
  SourceLoc src;
  // explicit form
  std::optional<Mat6> stiffness;              // full 6x6 (from `stiffness:` 6x6 list) or diagonal
                                              // (from EA, GA2, GA3, GJ, EI2, EI3 keys)
  std::optional<double> mass_per_length;      // rho A [kg/m]
  std::optional<Vec3> rotary_inertia;         // [rho J, rho I2, rho I3] per unit length [kg m]
  std::vector<Vec2> fibres;                   // the outermost points (y, z) of the section from the beam's axis [m],
                                              // for the outputs' fibre strains; empty: not known
  std::optional<double> modulus;              // Young's modulus [Pa], for the outputs' fibre stresses
  // material form
  std::string material;                       // name in `materials`, or "" when explicit
  SourceLoc material_src;
  ShapeSpec shape;
};

/// A point given either by coordinates or by reference to a named point ("arm.end", "hub").
struct PointOrRef {
  SourceLoc src;
  std::optional<Vec3> coords;
  std::string ref;  // non-empty when the point is another item's named point
};

struct ArcSpec {
  SourceLoc src;
  Vec3 center = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();  // rotation axis (right hand) from start towards the end
  double angle = 0.0;         // [rad], from `angle` or `angle_deg`
};

/// One station of a beam given station by station (`stations:`), e.g. as extracted from a part's surface:
/// where the centerline passes, how its section is turned, and its own section. Elements join consecutive
/// stations and take the average of their two sections.
struct BeamStationSpec {
  SourceLoc src;
  Vec3 position = Vec3::Zero();      // `position:` centerline point, world [m]
  std::optional<Vec3> z_axis;        // `z_axis:` the section's local z axis here (leaned on as the beam's hint)
  SectionSpec section;               // `section:` explicit form (stiffness, mass_per_length, rotary_inertia)
};

struct BeamSpec {
  SourceLoc src;
  std::string name;
  // Geometry: start/end (straight), or points (polyline), or start + arc (circular arc).
  PointOrRef start;                  // `start:` coordinates or a named point to connect to
  std::optional<PointOrRef> end;     // `end:` coordinates or a named point to connect to
  std::vector<Vec3> points;          // `points:` polyline (>= 2 points)
  SourceLoc points_src;
  std::optional<ArcSpec> arc;
  int elements = 0;                  // `elements:` count (>= 1)
  SourceLoc elements_src;
  std::optional<Vec3> z_axis;        // hint for the section's local z axis; default world z (x for vertical beams)
  SectionSpec section;
  // Geometry and sections station by station (`stations:`, at least 2), instead of the forms above, of
  // `elements` (one element per pair of stations) and of `section`.
  std::vector<BeamStationSpec> stations;
  SourceLoc stations_src;
};

struct RigidBodySpec {
  SourceLoc src;
  std::string name;
  double mass = 0.0;                 // [kg]
  Mat3 inertia = Mat3::Zero();       // about the centre of gravity, in body axes [kg m^2]
  Vec3 position = Vec3::Zero();      // centre of gravity in world [m]
  Quat orientation = Quat::Identity(); // body axes in world, from `orientation: [w, x, y, z]`
  std::string attached_to;           // named point it is rigidly fixed to, or ""
  SourceLoc attached_to_src;
  std::optional<Vec3> reference_point;  // where the body's node and named point are (world, reference
                                        // state); default the centre of gravity. Pins act there.
  std::optional<Vec3> velocity;         // initial velocity of the centre of gravity, world [m/s]
  std::optional<Vec3> angular_velocity; // initial angular velocity, world [rad/s]
};

/// A joint between two named points' nodes (or a point and the ground), placed by a joint frame.
struct JointSpec {
  SourceLoc src;
  std::string name;
  std::string type;                  // fixed | revolute | prismatic | cylindrical | spherical | universal | planar
  std::string a, b;                  // named points; a may be "ground"
  SourceLoc a_src, b_src;
  std::optional<Vec3> position;      // joint origin, world, reference state (default: point b's position)
  Vec3 axis = Vec3::UnitZ();         // joint z axis, world: revolute/cylindrical/prismatic axis, planar normal
  std::optional<Vec3> x_axis;        // hint for the joint x axis (the universal joint's first axis)
  double stiffness = 0.0;            // flexible revolute/prismatic joint [N m/rad | N/m]; 0 = free
  double damping = 0.0;              // [N m s/rad | N s/m]
  double rest = 0.0;                 // spring rest value of the coordinate [rad | m]
  SourceLoc stiffness_src;
  // Drives (revolute and prismatic): a prescribed coordinate history (rigid joint: imposed exactly;
  // flexible joint: a series elastic actuator) or a prescribed generalized force [N m | N].
  std::optional<solver::TimeProfile> motion, force;
  std::string motion_file, force_file;  // CSV table (`file:`, relative to the model file) of the knots, or ""
  SourceLoc motion_src, force_src;
};

struct SupportSpec {
  SourceLoc src;
  std::string point;                 // named point
  SourceLoc point_src;
  enum class Kind { Clamp, Pin } kind = Kind::Clamp;  // clamp: all 6 dof; pin: translations only
};

struct LoadSpec {
  SourceLoc src;
  enum class Kind { PointForce, PointMoment, Gravity, DistributedForce, DistributedMoment, ActiveStress } kind = Kind::PointForce;
  std::string point;                 // PointForce / PointMoment
  std::string beam;                  // Distributed*: the beam's name
  SourceLoc target_src;
  Vec3 value = Vec3::Zero();         // force [N], moment [N m], gravity acceleration [m/s^2], or per length
  bool follower = false;             // true: components in the point's (section's) frame, turning with it
  solver::TimeProfile profile;       // time history in dynamics (`profile:`); constant by default
  std::string profile_file;          // CSV table (`file:`, relative to the model file) of its knots, or ""
  SourceLoc profile_src;
  // ActiveStress: `stress:` [N, V2, V3, T, M2, M3] in the section frame, carried by the elements between
  // `stations: [first, last]` of `beam` (default the whole beam).
  Vec6 stress = Vec6::Zero();
  int first_station = 0, last_station = -1;
  SourceLoc stations_src;
};

struct StaticAnalysisSpec {
  SourceLoc src;
  int load_steps = 1;                // initial number of equal load increments (adapted automatically)
  int max_load_steps = 1000;         // give up after this many increments (accepted + rejected)
  double min_step = 1e-6;            // smallest load-factor increment before failing
  int max_iterations = 25;           // Newton iterations per increment
  double residual_tolerance = 1e-10; // relative to the load (scaled residual norm)
  double increment_tolerance = 1e-10;// on the scaled Newton increment (lengths / model size, angles)
};

struct DynamicAnalysisSpec {
  double duration = 0.0;             // [s] required for type: dynamic
  double step = 0.0;                 // [s] required for type: dynamic
  double output_interval = 0.0;      // [s] 0: every step
  double rho_inf = 0.9;              // spectral radius at infinite frequency [0, 1]
  int max_iterations = 20;           // Newton iterations per step
  double tolerance = 1e-8;           // Newton correction relative to the motion of a step
  bool adaptive = true;              // halve the step when Newton fails
  double min_step = 1e-9;            // [s]
  double error_tolerance = 0.0;      // local error control (adaptive): 0 off
  std::string initial_state = "rest";// rest: the reference state; static: the equilibrium under the loads at t = 0
};

/// Natural frequencies and mode shapes of the model linearised about a state at rest (solver/modal_analysis.hpp).
struct ModalAnalysisSpec {
  int modes = 10;                   // the lowest modes wanted (>= 1, at most the constrained model's dofs)
  SourceLoc modes_src;              // `modes:` (the file's analysis map when not given)
  std::string about = "reference";  // reference: the reference state; static: the static equilibrium under the
                                    // model's loads, drives and actuations (solved with `statics`'s settings)
};

/// An input of a linear model (solver/state_space.hpp): exactly one of a revolute or prismatic joint's generalized
/// force (`joint:`), the multiplier of a load of `loads:` (`load:` its index; an active_stress load's is its level)
/// or the level of the active stress on a beam (`actuation:` the beam's name).
struct LinearInputSpec {
  SourceLoc src;
  std::string joint;
  int load = -1;
  std::string actuation;
  SourceLoc target_src;  // the value of the key given
};

/// An output of a linear model: a named point's position or rotation, a joint's q or q_dot, or the section strain of
/// element `element` (0-based along the beam) of `beam`.
struct LinearOutputSpec {
  SourceLoc src;
  std::string point, joint, beam;
  int element = -1;
  std::string quantity;  // position | rotation | q | q_dot | strain
  SourceLoc target_src, element_src;
};

/// A linear state-space model about a state at rest (solver/state_space.hpp).
struct LinearizeAnalysisSpec {
  std::string about = "reference";  // as ModalAnalysisSpec::about
  std::vector<LinearInputSpec> inputs;
  std::vector<LinearOutputSpec> outputs;
  SourceLoc inputs_src, outputs_src;
};

struct AnalysisSpec {
  SourceLoc src;
  std::string type = "static";  // static | dynamic | modal | linearize
  StaticAnalysisSpec statics;   // static, and modal or linearize about: static
  DynamicAnalysisSpec dynamics;
  ModalAnalysisSpec modal;
  LinearizeAnalysisSpec linearize;
};

struct OutputSpec {
  SourceLoc src;
  std::vector<std::string> points;   // named points for summary.json; empty = every named point
  SourceLoc points_src;
  bool all_steps = true;             // write every converged increment to nodes.csv (else only the last)
  bool png_plots = false;            // plots/*.png next to every plots/*.svg
  std::vector<std::string> formats;  // what a run writes (output_formats()); empty: kDefaultOutputFormats
  SourceLoc formats_src;
};

/// The names `outputs.formats` and `rodforge solve --outputs` take: csv (tables/), vtk (ParaView series),
/// animation (animation.glb), report (plots/*.svg and report.html), png (the report and PNG copies of its
/// plots), and stl, obj, ply, 3mf, gltf, glb (deformed meshes per stored frame in meshes/FORMAT/; glb also
/// animation.glb, as for `rodforge export`). summary.json is always written.
const std::vector<std::string>& output_formats();
inline const std::vector<std::string> kDefaultOutputFormats = {"csv", "vtk", "animation", "report"};

/// A CAD surface carried by the model (`surfaces:`), to be deformed with it in the outputs: a triangle mesh
/// in world coordinates at the reference state, bound to a beam (a soft part), to the beams a branched soft
/// part became, to a rigid body or to the ground.
struct SurfaceSpec {
  SourceLoc src;
  std::string name;                  // the part's name, kept in the deformed meshes
  std::string mesh;                  // mesh file, relative to the model file's folder
  SourceLoc mesh_src;
  std::string beam;                  // bound to this beam, or
  std::vector<std::string> beams;    // to these beams (a branched soft part: its branches, welded), or
  std::string body;                  // to this rigid body, or "ground": a static part (exactly one of the three)
  SourceLoc target_src;
  std::vector<SourceLoc> beams_src;  // each name of `beams`
  bool on_ground() const { return beam.empty() && beams.empty() && body == "ground"; }
};

/// A feedback controller of the dynamics (`controllers:`, solver/controllers.hpp): a PID law from a measurement
/// (a joint's coordinate, or a component of a named point's world position) through a sensor to one input.
struct ControllerSpec {
  SourceLoc src;
  std::string name;
  std::string type = "pid";
  std::string joint, point;  // measure: exactly one
  int component = -1;        // measure.component with point: 0, 1, 2 for x, y, z
  bool rotation = false;     // measure.quantity: rotation (the point's rotation vector from the reference), or position
  SourceLoc measure_src, measure_target_src;
  solver::TimeProfile target;  // `target:` a number (constant) or a profile; 0 when absent
  std::string target_file;     // a table or spline target's `file:`, or ""
  bool target_given = false;
  std::string command;  // the input written: joint.NAME.force | joint.NAME.target | load.N | actuation.B
  SourceLoc command_src;
  double kp = 0.0, ki = 0.0, kd = 0.0;
  double derivative_filter = 0.0;       // [s]
  std::string derivative_on = "error";  // error | measurement
  double offset = 0.0;
  std::optional<Vec2> limits;  // [min, max] of the command
  SourceLoc limits_src;
  std::string anti_windup = "clamp";  // clamp | back_calculation | none
  double tracking_time = 0.0;         // [s] back_calculation; 0: sqrt(Ti Td), or Ti without a derivative term
  SourceLoc anti_windup_src;
  double sample_period = 0.0;              // [s] 0: every step
  double delay = 0.0, quantization = 0.0;  // sensor
  std::vector<double> quantizations;       // a state feedback's sensor: one resolution per component of x, or empty
  SourceLoc quantization_src;
  // ---- type: state_feedback (u = offset - K x, x = [z; z'] of the linear model about `about`)
  std::string about = "reference";  // reference | static (solved with the analysis's static settings)
  std::string gain_file;            // `gain:` a Matrix Market file, as written (relative to the model file)
  Eigen::MatrixXd gain;             // K as read (n_commands x 2 n_dof, checked when compiled)
  SourceLoc gain_src;
  std::vector<std::string> commands;  // one input per row of K
  std::vector<SourceLoc> commands_src;
  std::vector<double> offsets;  // u_ref per command; empty: zeros
  SourceLoc offsets_src;
};

/// A whole model file.
struct Spec {
  std::string file;                  // path it was read from (for messages)
  std::string title;
  std::map<std::string, MaterialSpec> materials;
  std::vector<BeamSpec> beams;
  std::vector<RigidBodySpec> bodies;
  std::vector<JointSpec> joints;
  std::vector<SupportSpec> supports;
  std::vector<LoadSpec> loads;
  AnalysisSpec analysis;
  OutputSpec outputs;
  std::vector<SurfaceSpec> surfaces;
  std::vector<ControllerSpec> controllers;
};

/// Reads a model file strictly: unknown keys, wrong types, missing required fields and non-physical
/// values (zero or negative stiffness, mass, length) are reported to `sink` with file:line:col and,
/// for a misspelt key, the closest valid one. Returns what could be read (complete only if no errors).
Spec read_spec(const std::string& path, DiagnosticSink& sink);
/// Same, from text (tests); `name` is used as the file name in messages.
Spec read_spec_from_string(const std::string& yaml, const std::string& name, DiagnosticSink& sink);

}  // namespace rf::model
