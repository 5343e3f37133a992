// simulation/simulation.cpp — library API: the CLI's resolution of a file (cli/run_project.hpp), the solver's step
// function on a State of its own, inputs by name, and `run` through the CLI's run.
#include "rodforge/simulation.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli/run_project.hpp"
#include "cli/run_solve.hpp"
#include "common/diagnostics.hpp"
#include "common/format_number.hpp"
#include "model/analysis_options.hpp"
#include "model/spec.hpp"
#include "simulation/resolve_file.hpp"
#include "solver/assembly.hpp"
#include "solver/dynamic_solver.hpp"
#include "solver/initial_state.hpp"
#include "solver/input_names.hpp"
#include "solver/static_solver.hpp"
#include "tagging/resolve_project.hpp"

namespace rodforge {

namespace rs = rf::solver;

namespace {

Vec3 to_array(const rf::Vec3& v) { return {v[0], v[1], v[2]}; }

FrameState frame_state(const rf::SE3& X_WF, const rf::Vec3& v_world, const rf::Vec3& w_world) {
  FrameState f;
  f.position = to_array(X_WF.p);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) f.rotation[3 * i + j] = X_WF.R(i, j);
  const Eigen::Quaterniond q(X_WF.R);
  f.quaternion = {q.w(), q.x(), q.y(), q.z()};
  f.velocity = to_array(v_world);
  f.angular_velocity = to_array(w_world);
  return f;
}

// The frame X_NF fixed in node n, moving with the node's body twist [v; w].
FrameState frame_on_node(const rs::State& s, int n, const rf::SE3& X_NF) {
  const rf::SE3& X_WN = s.X_WN[n];
  const rf::Vec6& tw = s.v[n];
  const rf::Vec3 v = X_WN.R * (tw.head<3>() + tw.tail<3>().cross(X_NF.p));
  return frame_state(X_WN * X_NF, v, X_WN.R * tw.tail<3>());
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

// The index of `name` among `names`, or throws Error naming the nearest one.
int find_name(const std::vector<std::string>& names, const std::string& name, const char* what) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) return static_cast<int>(it - names.begin());
  const std::string guess = rf::closest_match(name, names);
  throw Error(std::string("unknown ") + what + " '" + name + "'" +
              (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
              (names.empty() ? std::string("; the model has none") : "; known: " + quoted_list(names)));
}

}  // namespace

struct Simulation::Impl {
  std::string file;    // as given; "" for a Document
  std::string source;  // what run() reads: the file, or the Document's text under a name in its base_dir
  std::string label;   // in messages: the file, or "model (built in code)"
  std::optional<detail::DocumentYaml> document;
  std::map<std::string, double> set;
  Options options;
  rf::model::Spec spec;
  rs::Model model;
  rs::DynamicOptions dynamic;
  rs::Workspace ws;
  rs::State state;
  double next_output = INFINITY;
  int steps = 0;
  std::vector<rf::SE3> start_pose;  // initial_state: static's equilibrium, or empty: the reference
  bool restart = false;             // inputs set before the first step: the initial state is made again with them
  std::vector<std::string> warnings;
  // While run() is solving, its callback sees the run's state and workspace.
  rs::State* live_state = nullptr;
  const rs::Workspace* live_ws = nullptr;

  bool dynamic_analysis() const { return spec.analysis.type == "dynamic"; }
  const rs::State& S() const { return live_state ? *live_state : state; }
  rs::State& S() { return live_state ? *live_state : state; }
  const rs::Workspace& W() const { return live_ws ? *live_ws : ws; }

  std::vector<std::string> input_names() const { return rs::input_names(model); }

  rs::InputSlot slot(const std::string& name) const {
    try {
      return rs::find_input(model, name);
    } catch (const std::invalid_argument& e) {
      throw Error(e.what());
    }
  }

  rs::DriveTime when() const {
    const rs::State& s = S();
    return dynamic_analysis() ? rs::DriveTime{s.time, 1.0, &s.inputs} : rs::DriveTime{NAN, s.load_factor, &s.inputs};
  }

  std::vector<rs::JointState> joint_states() const {
    const rs::State& s = S();
    const bool dyn = dynamic_analysis();
    return rs::compute_joint_states(model, s.X_WN, s.lambda, dyn ? &s.v : nullptr, dyn ? &s.vdot : nullptr, when(),
                                    &s.joint_q);
  }

  JointState joint(int jj, const rs::JointState& js) const {
    JointState out;
    out.name = model.joints[jj].name;
    out.type = rs::joint_type_name(model.joints[jj].type);
    out.q = js.q;
    out.q_dot = js.q_dot;
    out.q_ddot = js.q_ddot;
    out.drive_force = js.drive_force;
    for (int k = 0; k < 6; ++k) out.wrench[k] = js.wrench_on_b[k];
    return out;
  }

  ControllerState controller(int i) const {
    const rs::Controller& c = model.controllers[i];
    ControllerState out;
    out.name = c.name;
    out.input = c.command_name;
    const std::vector<rs::ControllerMemory>& memory = S().controllers;
    if (static_cast<size_t>(i) >= memory.size()) {  // not a dynamic analysis: nothing sampled
      out.sampled_at = out.target = out.measurement = out.error = out.command = NAN;
      return out;
    }
    const rs::ControllerMemory& m = memory[i];
    out.sampled_at = m.last_sample;
    out.target = m.target;
    out.measurement = m.measurement;
    out.error = m.error;
    out.command = m.command;
    out.saturated = m.saturated;
    return out;
  }

  std::vector<SectionState> sections(int b) const {
    std::vector<SectionState> out;
    const rs::Workspace& w = W();
    double arc = 0.0;
    for (int k = 0; k < model.beam_elem_num[b]; ++k) {
      const int e = model.beam_elem_adr[b] + k;
      SectionState sec;
      sec.s = arc + 0.5 * model.elem_length[e];
      arc += model.elem_length[e];
      for (int i = 0; i < 6; ++i) {
        sec.strain[i] = w.elem_strain[e][i];
        sec.stress[i] = w.elem_stress[e][i];
      }
      out.push_back(sec);
    }
    return out;
  }
};

namespace detail {

ResolvedFile resolve_file(const std::string& file, const std::map<std::string, double>& set, const Options& options,
                          rf::solver::Model& model, const DocumentYaml* document) {
  for (const auto& [name, value] : set)
    if (!std::isfinite(value)) throw Error("set '" + name + "': the value is not a finite number");
  ResolvedFile out;
  rf::DiagnosticSink sink;
  rf::tagging::ResolvedProject project =
      rf::cli::resolve_input(file, set, options.allow_large, "", sink, &model, document ? &document->text : nullptr);
  std::string errors;
  for (const rf::Diagnostic& diag : sink.diagnostics()) {
    const std::string text = document ? describe_diagnostic(diag, file, *document) : diag.format();
    if (diag.severity == rf::Severity::Error)
      errors += text + "\n";
    else
      out.warnings.push_back(text);
  }
  if (sink.has_errors()) {
    errors += std::to_string(sink.error_count()) + (sink.error_count() == 1 ? " error" : " errors") + " in " +
              (document ? std::string("the model built in code") : "'" + file + "'");
    throw Error(errors);
  }
  out.spec = std::move(project.spec);
  return out;
}

}  // namespace detail

Simulation::Simulation(const std::string& file, const std::map<std::string, double>& set, const Options& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->file = impl_->source = impl_->label = file;
  start(set, options);
}

Simulation::Simulation(const char* file, const std::map<std::string, double>& set, const Options& options)
    : Simulation(std::string(file), set, options) {}

Simulation::Simulation(const Document& model, const std::map<std::string, double>& set, const Options& options,
                       const std::string& base_dir)
    : impl_(std::make_unique<Impl>()) {
  impl_->source = (std::filesystem::path(base_dir) / detail::kDocumentLabel).string();
  impl_->label = detail::kDocumentLabel;
  impl_->document = detail::document_yaml(model);
  start(set, options);
}

void Simulation::start(const std::map<std::string, double>& set, const Options& options) {
  Impl& d = *impl_;
  d.set = set;
  d.options = options;
  detail::ResolvedFile resolved =
      detail::resolve_file(d.source, set, options, d.model, d.document ? &*d.document : nullptr);
  d.spec = std::move(resolved.spec);
  d.warnings = std::move(resolved.warnings);
  d.ws = rs::make_workspace(d.model);
  if (!d.dynamic_analysis()) {
    d.state = rs::make_state(d.model);
    return;
  }
  d.dynamic = rf::model::dynamic_options(d.spec.analysis.dynamics);
  // As `rodforge solve` starts: at rest, or from the static equilibrium under the loads and drives at t = 0.
  std::vector<rf::SE3>& start_pose = d.start_pose;
  if (d.spec.analysis.dynamics.initial_state == "static") {
    const rs::StaticResult eq =
        rs::solve_equilibrium_at(d.model, 0.0, rf::model::static_options(d.spec.analysis.statics));
    if (!eq.converged)
      throw Error(d.label + ": the initial static equilibrium (initial_state: static) did not converge: " + eq.message);
    start_pose = eq.X_WN;
  }
  d.state = rs::initial_dynamic_state(d.model, d.ws, nullptr, start_pose.empty() ? nullptr : &start_pose);
  d.next_output = d.dynamic.output_interval > 0.0 ? d.dynamic.output_interval : INFINITY;
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

const std::string& Simulation::file() const { return impl_->file; }
std::string Simulation::analysis() const { return impl_->spec.analysis.type; }
double Simulation::time() const { return impl_->S().time; }
double Simulation::duration() const { return impl_->dynamic_analysis() ? impl_->dynamic.duration : 0.0; }
int Simulation::steps() const { return impl_->steps; }
std::vector<std::string> Simulation::warnings() const { return impl_->warnings; }

bool Simulation::step() {
  Impl& d = *impl_;
  if (d.live_state) throw Error("step() inside run(): the run steps itself; its callback may only set inputs");
  if (!d.dynamic_analysis())
    throw Error(d.label + ": stepping needs 'analysis: {type: dynamic}' (this is a " + d.spec.analysis.type +
                " analysis; run() solves it)");
  const double t_end = d.dynamic.duration;
  if (!(d.state.time < t_end - 1e-12 * t_end)) return false;
  if (d.restart && d.steps == 0) {  // as solve_dynamic starts with DynamicOptions::inputs
    const rs::Inputs inputs = d.state.inputs;
    d.ws = rs::make_workspace(d.model);
    rs::State fresh =
        rs::initial_dynamic_state(d.model, d.ws, nullptr, d.start_pose.empty() ? nullptr : &d.start_pose, &inputs);
    // The poses stay in their memory: node_positions_view() points there.
    std::vector<rf::SE3> poses = std::move(d.state.X_WN);
    std::copy(fresh.X_WN.begin(), fresh.X_WN.end(), poses.begin());
    fresh.X_WN.swap(poses);
    d.state = std::move(fresh);
  }
  d.restart = false;
  // The step control of solve_dynamic, landing on every output time, so that the steps are the CLI's.
  const rs::StepReport r = rs::step_dynamic(d.model, d.state, d.ws, d.dynamic, d.next_output);
  if (!r.accepted)
    throw Error(d.label + ": dynamic step from t = " + rf::format_significant(d.state.time, 6) +
                " s failed: " + r.failure + (d.dynamic.adaptive ? " (even at the minimum step)" : ""));
  ++d.steps;
  if (!r.controller_failure.empty())
    throw Error(d.label + ": dynamic step to t = " + rf::format_significant(d.state.time, 6) +
                " s: " + r.controller_failure);
  const double out_dt = d.dynamic.output_interval;
  if (r.on_output && out_dt > 0.0)
    d.next_output = std::min(t_end, (std::floor(d.state.time / out_dt + 0.5) + 1.0) * out_dt);
  return true;
}

int Simulation::run_until(double t, const StepCallback& callback) {
  if (!std::isfinite(t)) throw Error("run_until: the time is not finite");
  int n = 0;
  while (impl_->state.time < t - 1e-12 * std::max(1.0, std::abs(t)) && step()) {
    ++n;
    if (callback) callback(*this);
  }
  return n;
}

void Simulation::set_input(const std::string& name, double value) {
  Impl& d = *impl_;
  const rs::InputSlot slot = d.slot(name);
  if (!std::isfinite(value))
    throw Error("input '" + name + "': the value is " + (std::isnan(value) ? "NaN" : "infinite") +
                " at t = " + rf::format_significant(d.S().time, 6) + " s; clear_input('" + name +
                "') gives the model's profile back");
  rs::set_input_value(d.model, d.S().inputs, slot, value);
  if (!d.live_state && d.steps == 0 && d.dynamic_analysis()) d.restart = true;
}

void Simulation::clear_input(const std::string& name) {
  Impl& d = *impl_;
  rs::set_input_value(d.model, d.S().inputs, d.slot(name), NAN);  // NaN in Inputs: the model's own
  if (!d.live_state && d.steps == 0 && d.dynamic_analysis()) d.restart = true;
}

double Simulation::input(const std::string& name) const {
  const rs::InputSlot s = impl_->slot(name);
  return rs::input_at(rs::input_values(impl_->S().inputs, s.kind), s.index);
}

std::vector<std::string> Simulation::input_names() const { return impl_->input_names(); }

std::vector<std::string> Simulation::point_names() const {
  std::vector<std::string> out;
  for (const rs::NamedPoint& p : impl_->model.points) out.push_back(p.name);
  return out;
}
std::vector<std::string> Simulation::body_names() const { return impl_->model.body_name; }
std::vector<std::string> Simulation::joint_names() const {
  std::vector<std::string> out;
  for (const rs::Joint& j : impl_->model.joints) out.push_back(j.name);
  return out;
}
std::vector<std::string> Simulation::beam_names() const { return impl_->model.beam_name; }
int Simulation::node_count() const { return impl_->model.n_nodes; }

FrameState Simulation::point(const std::string& name) const {
  const rs::NamedPoint& p = impl_->model.points[find_name(point_names(), name, "point")];
  return frame_on_node(impl_->S(), p.node, p.X_NP);
}

FrameState Simulation::body(const std::string& name) const {
  const int b = find_name(impl_->model.body_name, name, "rigid body");
  return frame_on_node(impl_->S(), impl_->model.body_node[b], impl_->model.body_X_NB[b]);
}

JointState Simulation::joint(const std::string& name) const {
  const int jj = find_name(joint_names(), name, "joint");
  return impl_->joint(jj, impl_->joint_states()[jj]);
}

NodeState Simulation::node(int index) const {
  if (index < 0 || index >= impl_->model.n_nodes)
    throw Error("node " + std::to_string(index) + ": the model has nodes 0 to " +
                std::to_string(impl_->model.n_nodes - 1));
  NodeState n;
  n.name = impl_->model.node_name[index];
  n.frame = frame_on_node(impl_->S(), index, rf::SE3());
  for (int k = 0; k < 6; ++k) n.twist[k] = impl_->S().v[index][k];
  return n;
}

std::vector<SectionState> Simulation::sections(const std::string& beam) const {
  return impl_->sections(find_name(impl_->model.beam_name, beam, "beam"));
}

State Simulation::state() const {
  const Impl& d = *impl_;
  State out;
  out.time = d.S().time;
  for (int n = 0; n < d.model.n_nodes; ++n) out.nodes.push_back(node(n));
  for (const rs::NamedPoint& p : d.model.points) out.points[p.name] = frame_on_node(d.S(), p.node, p.X_NP);
  for (size_t b = 0; b < d.model.body_name.size(); ++b)
    out.bodies[d.model.body_name[b]] = frame_on_node(d.S(), d.model.body_node[b], d.model.body_X_NB[b]);
  const std::vector<rs::JointState> js = d.joint_states();
  for (size_t j = 0; j < d.model.joints.size(); ++j)
    out.joints[d.model.joints[j].name] = d.joint(static_cast<int>(j), js[j]);
  for (size_t b = 0; b < d.model.beam_name.size(); ++b)
    out.beams[d.model.beam_name[b]] = d.sections(static_cast<int>(b));
  return out;
}

Simulation::PositionsView Simulation::node_positions_view() const {
  static_assert(sizeof(rf::SE3) % sizeof(double) == 0, "SE3 is a block of doubles");
  const std::vector<rf::SE3>& X = impl_->state.X_WN;
  PositionsView v;
  if (X.empty()) return v;
  v.data = X[0].p.data();
  v.count = static_cast<int>(X.size());
  v.stride = static_cast<int>(sizeof(rf::SE3) / sizeof(double));
  return v;
}

std::vector<std::string> Simulation::controller_names() const {
  std::vector<std::string> out;
  for (const rs::Controller& c : impl_->model.controllers) out.push_back(c.name);
  return out;
}

ControllerState Simulation::controller(const std::string& name) const {
  return impl_->controller(find_name(controller_names(), name, "controller"));
}

std::vector<ControllerState> Simulation::controllers() const {
  std::vector<ControllerState> out;
  for (size_t i = 0; i < impl_->model.controllers.size(); ++i) out.push_back(impl_->controller(static_cast<int>(i)));
  return out;
}

void Simulation::run(const std::string& folder, const StepCallback& callback, double realtime) {
  Impl& d = *impl_;
  if (d.live_state) throw Error("run() inside run()");
  if (!(std::isfinite(realtime) && realtime >= 0.0))
    throw Error("run(realtime = " + rf::format_number(realtime) +
                "): the speed is simulated seconds per wall second, a positive number (0: as fast as it goes)");
  if (realtime > 0.0 && !d.dynamic_analysis())
    throw Error("run(realtime = " + rf::format_number(realtime) + "): the " + d.spec.analysis.type +
                " analysis has no time to pace");
  rf::cli::ProjectOptions o;
  o.project_path = d.source;
  if (d.document) {
    o.text = d.document->text;
    o.describe = [&d](const rf::Diagnostic& diag) { return detail::describe_diagnostic(diag, d.source, *d.document); };
    o.header =
        "Written by rodforge::Simulation::run from a model built in code, with its set values (rodforge solve "
        "runs it; edit freely)";
  }
  o.out_dir = folder;
  o.quiet = true;
  o.allow_large = d.options.allow_large;
  o.realtime = realtime;
  for (const auto& [name, value] : d.set) o.set.push_back(name + "=" + rf::format_number(value));
  const rs::Inputs initial = d.state.inputs;  // the inputs set so far act from t = 0
  o.inputs = &initial;
  if (callback)
    o.control = [&](rs::State& s, const rs::Workspace& w) {
      d.live_state = &s;
      d.live_ws = &w;
      struct Reset {
        Impl& impl;
        ~Reset() { impl.live_state = nullptr, impl.live_ws = nullptr; }
      } reset{d};
      callback(*this);
    };
  // The CLI's messages are the error's text; its own lines to stdout are not the library's to print.
  std::ostringstream err, out;
  struct Restore {
    std::streambuf* cerr_buf;
    std::streambuf* cout_buf;
    ~Restore() {
      std::cerr.rdbuf(cerr_buf);
      std::cout.rdbuf(cout_buf);
    }
  } restore{std::cerr.rdbuf(err.rdbuf()), std::cout.rdbuf(out.rdbuf())};
  const int rc = rf::cli::run_project(o);
  if (rc != rf::cli::kOk) {
    std::string text = err.str();
    while (!text.empty() && text.back() == '\n') text.pop_back();
    throw Error(text.empty() ? "run into '" + folder + "' failed (exit code " + std::to_string(rc) + ")" : text);
  }
}

}  // namespace rodforge
