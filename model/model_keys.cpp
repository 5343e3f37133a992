// model/model_keys.cpp — the key tables of the model file, one per kind of map, in the order messages list
// the valid keys. What a table cannot say (which keys go together, which one of several forms is given)
// the item's reader checks, and the schema says with oneOf / if-then.
#include "model/model_keys.hpp"

namespace rf::model {

namespace {
constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
}  // namespace

// One key per line, as the schema lists them.
// clang-format off
const KeyTable kModelKeys{"#", {
    string_key("title"),
    map_key("materials"),
    list_key("beams"),
    list_key("rigid_bodies"),
    list_key("supports"),
    list_key("loads"),
    list_key("joints"),
    map_key("analysis"),
    map_key("outputs"),
    list_key("surfaces"),
    list_key("controllers"),
}};

const KeyTable kMaterialKeys{"#/$defs/material", {
    number_key("E", kPositive).required(),
    number_key("nu", Range{-1.0, 0.5, true, true}),
    number_key("G", kPositive),
    number_key("density", kNonNegative).or_default(0.0),
}};

const KeyTable kShapeKeys{"#/$defs/shape", {
    choice_key("type", {"circle", "tube", "rectangle"}).required(),
    number_key("radius", kPositive),
    number_key("outer_radius", kPositive),
    number_key("inner_radius", kNonNegative),
    number_key("width", kPositive),
    number_key("height", kPositive),
}};

const KeyTable kSectionKeys{"#/$defs/section", {
    number_key("EA", kPositive),
    number_key("GA2", kPositive),
    number_key("GA3", kPositive),
    number_key("GJ", kPositive),
    number_key("EI2", kPositive),
    number_key("EI3", kPositive),
    list_key("stiffness"),
    number_key("mass_per_length", kNonNegative),
    list_key("rotary_inertia", kNonNegative),
    list_key("fibres"),
    number_key("modulus", kPositive),
    string_key("material"),
    map_key("shape"),
}};

const KeyTable kArcKeys{"#/$defs/arc", {
    list_key("center").required(),
    list_key("axis").or_default(std::vector<double>{0, 0, 1}),
    number_key("angle", Range{-kTwoPi, kTwoPi}),  // and nonzero
    number_key("angle_deg", Range{-360.0, 360.0}),  // and nonzero
}};

const KeyTable kBeamKeys{"#/$defs/beam", {
    string_key("name").required(),
    point_key("start"),
    point_key("end"),
    list_key("points"),
    map_key("arc"),
    integer_key("elements", kAtLeastOne),
    list_key("z_axis"),
    map_key("section"),
    list_key("stations"),
}};

const KeyTable kBeamStationKeys{"#/$defs/beam/properties/stations/items", {
    list_key("position").required(),
    list_key("z_axis"),
    map_key("section").required(),
}};

const KeyTable kRigidBodyKeys{"#/$defs/rigid_body", {
    string_key("name").required(),
    number_key("mass", kPositive).required(),
    list_key("inertia", kPositive).required(),  // the range of the principal moments
    list_key("position").or_default(std::vector<double>{0, 0, 0}),
    list_key("orientation").or_default(std::vector<double>{1, 0, 0, 0}),
    string_key("attached_to"),
    list_key("reference_point"),
    list_key("velocity"),
    list_key("angular_velocity"),
}};

const KeyTable kJointKeys{"#/$defs/joint", {
    string_key("name").required(),
    choice_key("type", {"fixed", "revolute", "prismatic", "cylindrical", "spherical", "universal", "planar"})
        .required(),
    string_key("a").required(),
    string_key("b").required(),
    list_key("position"),
    list_key("axis").or_default(std::vector<double>{0, 0, 1}),
    list_key("x_axis"),
    number_key("stiffness", kNonNegative).or_default(0.0),
    number_key("damping", kNonNegative).or_default(0.0),
    number_key("rest").or_default(0.0),
    map_key("motion"),
    map_key("force"),
}};

const KeyTable kTimeProfileKeys{"#/$defs/profile", {
    choice_key("type", {"constant", "ramp", "smooth", "sine", "bang_bang", "trapezoid", "polynomial", "spline",
                        "table"}).required(),
    number_key("value").or_default(1.0),
    number_key("start", kNonNegative).or_default(0.0),
    number_key("end", kPositive),
    number_key("from").or_default(0.0),
    number_key("to").or_default(1.0),
    number_key("frequency", kPositive),
    number_key("phase").or_default(0.0),
    number_key("amplitude").or_default(1.0),
    number_key("offset").or_default(0.0),
    number_key("accel_fraction", Range{0.0, 0.5, true, false}).or_default(1.0 / 3.0),
    integer_key("order").one_of({"3", "5", "7"}).or_default(5),
    list_key("points"),
    string_key("file"),
    choice_key("ends", {"rest", "natural"}).or_default(std::string("rest")),
    choice_key("interpolation", {"linear", "cubic"}).or_default(std::string("linear")),
}};

const KeyTable kSupportKeys{"#/$defs/support", {
    string_key("point").required(),
    choice_key("type", {"clamp", "pin"}).or_default(std::string("clamp")),
}};

const KeyTable kLoadKeys{"#/$defs/load", {
    choice_key("type", {"force", "moment", "gravity", "distributed_force", "distributed_moment", "active_stress"})
        .required(),
    string_key("point"),
    string_key("beam"),
    list_key("value"),
    boolean_key("follower").or_default(false),
    map_key("profile"),
    list_key("stress"),
    list_key("stations", kNonNegative),  // [first, last], whole numbers
}};

// The static solver's settings: a static analysis's, and those of the equilibrium a modal or linearize analysis
// with about: static is taken at (one list, so that the three tables cannot drift apart).
namespace {
std::vector<Key> static_solver_keys(std::vector<Key> first) {
  for (Key k : {
      integer_key("load_steps", kAtLeastOne).or_default(1),
      integer_key("max_load_steps", kAtLeastOne).or_default(1000),
      number_key("min_step", Range{0.0, 1.0, true, false}).or_default(1e-6),
      integer_key("max_iterations", kAtLeastOne).or_default(25),
      number_key("residual_tolerance", kPositive).or_default(1e-10),
      number_key("increment_tolerance", kPositive).or_default(1e-10),
  }) first.push_back(std::move(k));
  return first;
}
}  // namespace

const KeyTable kStaticAnalysisKeys{"#/$defs/analysis/oneOf/0", static_solver_keys({
    choice_key("type", {"static"}).or_default(std::string("static")),
})};

const KeyTable kDynamicAnalysisKeys{"#/$defs/analysis/oneOf/1", {
    choice_key("type", {"dynamic"}).required(),
    number_key("duration", kPositive).required(),
    number_key("step", kPositive).required(),
    number_key("output_interval", kNonNegative).or_default(0.0),
    number_key("rho_inf", Range{0.0, 1.0, false, false}).or_default(0.9),
    integer_key("max_iterations", kAtLeastOne).or_default(20),
    number_key("tolerance", kPositive).or_default(1e-8),
    boolean_key("adaptive").or_default(true),
    number_key("min_step", kPositive).or_default(1e-9),
    number_key("error_tolerance", kNonNegative).or_default(0.0),
    choice_key("initial_state", {"rest", "static"}).or_default(std::string("rest")),
}};

// The static keys apply with about: static (the equilibrium solved first), as for a static analysis.
const KeyTable kModalAnalysisKeys{"#/$defs/analysis/oneOf/2", static_solver_keys({
    choice_key("type", {"modal"}).required(),
    integer_key("modes", kAtLeastOne).or_default(10),
    choice_key("about", {"reference", "static"}).or_default(std::string("reference")),
})};

const KeyTable kLinearizeAnalysisKeys{"#/$defs/analysis/oneOf/3", static_solver_keys({
    choice_key("type", {"linearize"}).required(),
    choice_key("about", {"reference", "static"}).or_default(std::string("reference")),
    list_key("inputs").required(),
    list_key("outputs").required(),
})};

// One input: exactly one of the three.
const KeyTable kLinearInputKeys{"#/$defs/linear_input", {
    string_key("joint"),
    integer_key("load", kNonNegative),
    string_key("actuation"),
}};

// One output: point with position | rotation, joint with q | q_dot, or beam and element with strain.
const KeyTable kLinearOutputKeys{"#/$defs/linear_output", {
    string_key("point"),
    string_key("joint"),
    string_key("beam"),
    integer_key("element", kNonNegative),
    choice_key("quantity", {"position", "rotation", "q", "q_dot", "strain"}).required(),
}};

const KeyTable kOutputKeys{"#/$defs/outputs", {
    list_key("points"),
    boolean_key("all_steps").or_default(true),
    boolean_key("png_plots").or_default(false),
    list_key("formats"),
}};

const KeyTable kSurfaceKeys{"#/$defs/surface", {
    string_key("name").required(),
    string_key("mesh").required(),
    string_key("beam"),
    list_key("beams"),
    string_key("body"),
}};

// A PID controller: what it measures, its target, the input it writes, and its sensor.
const KeyTable kControllerKeys{"#/$defs/controller/oneOf/0", {
    string_key("name").required(),
    choice_key("type", {"pid"}).or_default(std::string("pid")),
    map_key("measure").required(),
    typed_key("target", ValueType::NumberOrMap),
    string_key("command").required(),
    number_key("kp").or_default(0.0),
    number_key("ki").or_default(0.0),
    number_key("kd").or_default(0.0),
    number_key("derivative_filter", kNonNegative).or_default(0.0),
    choice_key("derivative_on", {"error", "measurement"}).or_default(std::string("error")),
    number_key("offset").or_default(0.0),
    list_key("limits"),
    choice_key("anti_windup", {"clamp", "back_calculation", "none"}).or_default(std::string("clamp")),
    number_key("tracking_time", kPositive),
    number_key("sample_period", kNonNegative).or_default(0.0),
    map_key("sensor"),
}};

// A state feedback u = offset - K x on the linear model's state about an equilibrium, one command per row of K.
const KeyTable kStateFeedbackKeys{"#/$defs/controller/oneOf/1", {
    string_key("name").required(),
    choice_key("type", {"state_feedback"}).required(),
    choice_key("about", {"reference", "static"}).or_default(std::string("reference")),
    string_key("gain").required(),
    list_key("commands").required(),
    list_key("offset"),
    list_key("limits"),
    number_key("sample_period", kNonNegative).or_default(0.0),
    map_key("sensor"),
}};

// What a controller measures: a joint's coordinate, or a component of a named point's position in world or of its
// rotation vector from the reference state.
const KeyTable kControllerMeasureKeys{"#/$defs/controller_measure", {
    string_key("joint"),
    string_key("point"),
    choice_key("component", {"x", "y", "z"}),
    choice_key("quantity", {"position", "rotation"}).or_default(std::string("position")),
}};

const KeyTable kSensorKeys{"#/$defs/sensor", {
    number_key("delay", kNonNegative).or_default(0.0),
    number_key("quantization", kNonNegative).or_default(0.0),
}};

// A state feedback's sensor: one delay for all of x, one resolution for every component or one per component.
const KeyTable kStateSensorKeys{"#/$defs/state_sensor", {
    number_key("delay", kNonNegative).or_default(0.0),
    typed_key("quantization", ValueType::NumberOrList, kNonNegative).or_default(0.0),
}};
// clang-format on

const std::vector<const KeyTable*>& model_key_tables() {
  static const std::vector<const KeyTable*> all = {&kModelKeys,
                                                   &kMaterialKeys,
                                                   &kShapeKeys,
                                                   &kSectionKeys,
                                                   &kArcKeys,
                                                   &kBeamKeys,
                                                   &kBeamStationKeys,
                                                   &kRigidBodyKeys,
                                                   &kJointKeys,
                                                   &kTimeProfileKeys,
                                                   &kSupportKeys,
                                                   &kLoadKeys,
                                                   &kStaticAnalysisKeys,
                                                   &kDynamicAnalysisKeys,
                                                   &kModalAnalysisKeys,
                                                   &kLinearizeAnalysisKeys,
                                                   &kLinearInputKeys,
                                                   &kLinearOutputKeys,
                                                   &kOutputKeys,
                                                   &kSurfaceKeys,
                                                   &kControllerKeys,
                                                   &kStateFeedbackKeys,
                                                   &kControllerMeasureKeys,
                                                   &kSensorKeys,
                                                   &kStateSensorKeys};
  return all;
}

}  // namespace rf::model
