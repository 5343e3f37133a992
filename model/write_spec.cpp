// model/write_spec.cpp — a Spec written as the model file's YAML: blocks for the top-level sections and the
// beams, one flow map per small item (material, body, joint, support, load, surface), flow lists for vectors,
// and every number in its shortest exact form (format_number).
#include "model/write_spec.hpp"

#include <cctype>
#include <filesystem>
#include <set>
#include <sstream>

#include "common/format_number.hpp"

namespace rf::model {
namespace {

namespace fs = std::filesystem;
using solver::TimeProfile;

// ---------------------------------------------------------------------------------------------
// Scalars

std::string num(double x) { return format_number(x); }

// A YAML double-quoted scalar: any text, escapes for '"', '\' and control characters.
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      q += '\\';
      q += c;
    } else if (u < 0x20 || u == 0x7f) {
      static const char* const kHex = "0123456789abcdef";
      q += "\\x";
      q += kHex[u >> 4];
      q += kHex[u & 15];
    } else {
      q += c;
    }
  }
  return q + "\"";
}

// Whether `s` reads back as this very string when written plain, in block and in flow context: it starts
// with a letter or '_' and holds only letters, digits, spaces inside and "_-./+()=" (and UTF-8), and is
// none of the words YAML readers take for booleans or null.
bool plain_is_safe(const std::string& s) {
  static const std::set<std::string> kWords = {"true", "True", "TRUE", "false", "False", "FALSE", "null", "Null",
                                               "NULL", "yes",  "Yes",  "YES",  "no",    "No",    "NO",    "on",
                                               "On",   "ON",   "off",  "Off",  "OFF",   "y",     "Y",     "n",
                                               "N"};
  if (s.empty() || kWords.count(s) || s.back() == ' ') return false;
  const auto first = static_cast<unsigned char>(s[0]);
  if (!(std::isalpha(first) || first == '_' || first >= 0x80)) return false;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (!(std::isalnum(u) || u >= 0x80 || std::string("_-./+()= ").find(c) != std::string::npos)) return false;
  }
  return true;
}

// A name or reference: plain when that reads back the same, quoted otherwise.
std::string name(const std::string& s) { return plain_is_safe(s) ? s : quoted(s); }

std::string vec(const Eigen::VectorXd& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

std::string matrix(const Eigen::MatrixXd& m) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < m.rows(); ++i) s += (i ? ", " : "") + vec(m.row(i).transpose());
  return s + "]";
}

bool off_diagonal_zero(const Eigen::MatrixXd& m) {
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (i != j && m(i, j) != 0.0) return false;
  return true;
}

/// A flow map built key by key: {a: 1, b: [0, 0, 1]}.
class Flow {
 public:
  Flow& add(const std::string& key, const std::string& value) {
    text_ += (text_.empty() ? "" : ", ") + key + ": " + value;
    return *this;
  }
  std::string str() const { return "{" + text_ + "}"; }
  bool empty() const { return text_.empty(); }

 private:
  std::string text_;
};

// ---------------------------------------------------------------------------------------------
/// What every item writer needs: the options and where relative references start from.
struct Writer {
  Writer(const Spec& s, const WriteSpecOptions& o) : spec(s), options(o) {}
  const Spec& spec;
  const WriteSpecOptions& options;
  std::ostringstream out;

  void comment(const std::string& text) {
    if (text.empty()) out << "#\n";
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  }

  // A file reference relative to the model file's folder, made relative to base_dir (when given).
  std::string file_ref(const std::string& ref) const {
    if (options.base_dir.empty() || ref.empty() || fs::path(ref).is_absolute()) return ref;
    const fs::path target = fs::absolute(fs::path(spec.file).parent_path() / ref);
    std::error_code ec;
    const fs::path rel = fs::relative(target, fs::absolute(options.base_dir), ec);
    return ec || rel.empty() ? target.lexically_normal().string() : rel.string();
  }

  void section_head(const std::string& key) {
    const auto it = options.section_comments.find(key);
    if (it != options.section_comments.end()) comment(it->second);
    out << key << ":\n";
  }
};

// ---------------------------------------------------------------------------------------------
// Time profiles

const char* profile_type(TimeProfile::Kind k) {
  using K = TimeProfile::Kind;
  switch (k) {
    case K::Constant: return "constant";
    case K::Ramp: return "ramp";
    case K::Smooth: return "smooth";
    case K::Sine: return "sine";
    case K::BangBang: return "bang_bang";
    case K::Trapezoid: return "trapezoid";
    case K::Polynomial: return "polynomial";
    case K::Spline: return "spline";
    case K::Table: return "table";
  }
  return "constant";
}

// A spline's ends as the reader rebuilds its knot accelerations: `rest` when make_spline with rest ends gives
// exactly the stored ones, else `natural`.
const char* spline_ends(const TimeProfile& p) {
  if (p.knot_t.size() < 2 || p.knot_t.size() != p.knot_value.size()) return "natural";
  TimeProfile rest = p;
  solver::make_spline(rest, true);
  return rest.knot_accel == p.knot_accel ? "rest" : "natural";
}

// `{type: ..., ...}`: each kind with its own parameters; from/to, phase/amplitude/offset and accel_fraction
// only when they differ from the reader's defaults. Knots as `file:` when `table_file` names their CSV.
std::string profile(const Writer& w, const TimeProfile& p, const std::string& table_file) {
  using K = TimeProfile::Kind;
  Flow f;
  f.add("type", profile_type(p.kind));
  switch (p.kind) {
    case K::Constant: f.add("value", num(p.to)); break;
    case K::Ramp:
    case K::Smooth:
    case K::BangBang:
    case K::Trapezoid:
    case K::Polynomial:
      f.add("start", num(p.start)).add("end", num(p.end));
      if (p.from != 0.0) f.add("from", num(p.from));
      if (p.to != 1.0) f.add("to", num(p.to));
      if (p.kind == K::Trapezoid && p.accel_fraction != 1.0 / 3.0) f.add("accel_fraction", num(p.accel_fraction));
      if (p.kind == K::Polynomial) f.add("order", std::to_string(p.order));
      break;
    case K::Sine:
      f.add("frequency", num(p.frequency));
      if (p.phase != 0.0) f.add("phase", num(p.phase));
      if (p.amplitude != 1.0) f.add("amplitude", num(p.amplitude));
      if (p.offset != 0.0) f.add("offset", num(p.offset));
      break;
    case K::Spline:
    case K::Table:
      if (!table_file.empty()) {
        f.add("file", quoted(w.file_ref(table_file)));
      } else {
        std::string pts = "[";
        for (size_t i = 0; i < p.knot_t.size() && i < p.knot_value.size(); ++i)
          pts += (i ? ", [" : "[") + num(p.knot_t[i]) + ", " + num(p.knot_value[i]) + "]";
        f.add("points", pts + "]");
      }
      if (p.kind == K::Spline) f.add("ends", spline_ends(p));
      break;
  }
  return f.str();
}

// ---------------------------------------------------------------------------------------------
// Sections and beams

const char* const kDiagonalKeys[6] = {"EA", "GA2", "GA3", "GJ", "EI2", "EI3"};

std::string shape(const ShapeSpec& s) {
  Flow f;
  switch (s.kind) {
    case ShapeSpec::Kind::None: break;
    case ShapeSpec::Kind::Circle: f.add("type", "circle").add("radius", num(s.radius)); break;
    case ShapeSpec::Kind::Tube:
      f.add("type", "tube").add("outer_radius", num(s.outer_radius)).add("inner_radius", num(s.inner_radius));
      break;
    case ShapeSpec::Kind::Rectangle:
      f.add("type", "rectangle").add("width", num(s.width)).add("height", num(s.height));
      break;
  }
  return f.str();
}

std::string fibres(const std::vector<Vec2>& points) {
  std::string s = "[";
  for (size_t i = 0; i < points.size(); ++i) s += (i ? ", " : "") + vec(points[i]);
  return s + "]";
}

// `section:` at `indent` (the key's own indentation): a flow map for the diagonal and material forms, a block
// with the matrix on one line for a full stiffness matrix.
void write_section(Writer& w, const SectionSpec& s, const std::string& indent) {
  const bool full = s.stiffness && !off_diagonal_zero(*s.stiffness);
  if (full) {
    w.out << indent << "section:\n" << indent << "  stiffness: " << matrix(*s.stiffness) << "\n";
    if (s.mass_per_length) w.out << indent << "  mass_per_length: " << num(*s.mass_per_length) << "\n";
    if (s.rotary_inertia) w.out << indent << "  rotary_inertia: " << vec(*s.rotary_inertia) << "\n";
    if (!s.fibres.empty()) w.out << indent << "  fibres: " << fibres(s.fibres) << "\n";
    if (s.modulus) w.out << indent << "  modulus: " << num(*s.modulus) << "\n";
    if (!s.material.empty()) w.out << indent << "  material: " << name(s.material) << "\n";
    if (s.shape.kind != ShapeSpec::Kind::None) w.out << indent << "  shape: " << shape(s.shape) << "\n";
    return;
  }
  Flow f;
  if (s.stiffness)
    for (int i = 0; i < 6; ++i) f.add(kDiagonalKeys[i], num((*s.stiffness)(i, i)));
  if (s.mass_per_length) f.add("mass_per_length", num(*s.mass_per_length));
  if (s.rotary_inertia) f.add("rotary_inertia", vec(*s.rotary_inertia));
  if (!s.fibres.empty()) f.add("fibres", fibres(s.fibres));
  if (s.modulus) f.add("modulus", num(*s.modulus));
  if (!s.material.empty()) f.add("material", name(s.material));
  if (s.shape.kind != ShapeSpec::Kind::None) f.add("shape", shape(s.shape));
  w.out << indent << "section: " << f.str() << "\n";
}

std::string point(const PointOrRef& p) {
  if (p.coords) return vec(*p.coords);
  return name(p.ref);
}

// One beam as a block: its name, then one geometry form (stations; points; start + arc; start + end).
void write_beam(Writer& w, const BeamSpec& b) {
  w.out << "  - name: " << name(b.name) << "\n";
  if (!b.stations.empty()) {
    w.out << "    stations:\n";
    for (const auto& st : b.stations) {
      w.out << "      - position: " << vec(st.position) << "\n";
      if (st.z_axis) w.out << "        z_axis: " << vec(*st.z_axis) << "\n";
      write_section(w, st.section, "        ");
    }
    return;
  }
  if (!b.points.empty()) {
    std::string pts = "[";
    for (size_t i = 0; i < b.points.size(); ++i) pts += (i ? ", " : "") + vec(b.points[i]);
    w.out << "    points: " << pts << "]\n";
  } else {
    w.out << "    start: " << point(b.start) << "\n";
    if (b.arc)
      w.out << "    arc: "
            << Flow().add("center", vec(b.arc->center)).add("axis", vec(b.arc->axis)).add("angle", num(b.arc->angle)).str()
            << "\n";
    else if (b.end)
      w.out << "    end: " << point(*b.end) << "\n";
  }
  w.out << "    elements: " << b.elements << "\n";
  if (b.z_axis) w.out << "    z_axis: " << vec(*b.z_axis) << "\n";
  write_section(w, b.section, "    ");
}

// ---------------------------------------------------------------------------------------------
// The small items, one flow map each

std::string material(const MaterialSpec& m) {
  Flow f;
  f.add("E", num(m.E));
  if (m.nu) f.add("nu", num(*m.nu));
  if (m.G) f.add("G", num(*m.G));
  return f.add("density", num(m.density)).str();
}

std::string body(const RigidBodySpec& b) {
  Flow f;
  f.add("name", name(b.name)).add("mass", num(b.mass));
  f.add("inertia", off_diagonal_zero(b.inertia) ? vec(b.inertia.diagonal()) : matrix(b.inertia));
  f.add("position", vec(b.position));
  if (!(b.orientation.coeffs() == Quat::Identity().coeffs()))
    f.add("orientation", vec(Eigen::Vector4d(b.orientation.w(), b.orientation.x(), b.orientation.y(),
                                             b.orientation.z())));
  if (!b.attached_to.empty()) f.add("attached_to", name(b.attached_to));
  if (b.reference_point) f.add("reference_point", vec(*b.reference_point));
  if (b.velocity) f.add("velocity", vec(*b.velocity));
  if (b.angular_velocity) f.add("angular_velocity", vec(*b.angular_velocity));
  return f.str();
}

std::string joint(const Writer& w, const JointSpec& j) {
  Flow f;
  f.add("name", name(j.name)).add("type", name(j.type)).add("a", name(j.a)).add("b", name(j.b));
  if (j.position) f.add("position", vec(*j.position));
  if (j.axis != Vec3::UnitZ()) f.add("axis", vec(j.axis));
  if (j.x_axis) f.add("x_axis", vec(*j.x_axis));
  if (j.stiffness != 0.0) f.add("stiffness", num(j.stiffness));
  if (j.damping != 0.0) f.add("damping", num(j.damping));
  if (j.rest != 0.0) f.add("rest", num(j.rest));
  if (j.motion) f.add("motion", profile(w, *j.motion, j.motion_file));
  if (j.force) f.add("force", profile(w, *j.force, j.force_file));
  return f.str();
}

std::string support(const SupportSpec& s) {
  return Flow().add("point", name(s.point)).add("type", s.kind == SupportSpec::Kind::Pin ? "pin" : "clamp").str();
}

bool is_default_profile(const TimeProfile& p, const std::string& table_file) {
  return p.kind == TimeProfile::Kind::Constant && p.to == 1.0 && table_file.empty();
}

std::string load(const Writer& w, const LoadSpec& l) {
  using K = LoadSpec::Kind;
  Flow f;
  switch (l.kind) {
    case K::PointForce: f.add("type", "force").add("point", name(l.point)); break;
    case K::PointMoment: f.add("type", "moment").add("point", name(l.point)); break;
    case K::Gravity: f.add("type", "gravity"); break;
    case K::DistributedForce: f.add("type", "distributed_force").add("beam", name(l.beam)); break;
    case K::DistributedMoment: f.add("type", "distributed_moment").add("beam", name(l.beam)); break;
    case K::ActiveStress: f.add("type", "active_stress").add("beam", name(l.beam)); break;
  }
  if (l.kind == K::ActiveStress) {
    f.add("stress", vec(l.stress));
    if (l.first_station != 0 || l.last_station != -1)
      f.add("stations", "[" + std::to_string(l.first_station) + ", " + std::to_string(l.last_station) + "]");
  } else {
    f.add("value", vec(l.value));
    if (l.follower) f.add("follower", "true");
  }
  if (!is_default_profile(l.profile, l.profile_file)) f.add("profile", profile(w, l.profile, l.profile_file));
  return f.str();
}

std::string controller(const Writer& w, const ControllerSpec& c) {
  Flow f;
  f.add("name", name(c.name)).add("type", c.type);
  if (c.type == "state_feedback") {
    if (c.about != "reference") f.add("about", c.about);
    f.add("gain", quoted(w.file_ref(c.gain_file)));
    std::string commands = "[";
    for (size_t k = 0; k < c.commands.size(); ++k) commands += (k ? ", " : "") + name(c.commands[k]);
    f.add("commands", commands + "]");
    if (!c.offsets.empty()) {
      std::string offsets = "[";
      for (size_t k = 0; k < c.offsets.size(); ++k) offsets += (k ? ", " : "") + num(c.offsets[k]);
      f.add("offset", offsets + "]");
    }
    if (c.limits) f.add("limits", "[" + num((*c.limits)[0]) + ", " + num((*c.limits)[1]) + "]");
    if (c.sample_period != 0.0) f.add("sample_period", num(c.sample_period));
    return f.str();
  }
  Flow measure;
  if (!c.joint.empty())
    measure.add("joint", name(c.joint));
  else
    measure.add("point", name(c.point)).add("component", std::string(1, static_cast<char>('x' + c.component)));
  if (c.rotation) measure.add("quantity", "rotation");
  f.add("measure", measure.str());
  if (c.target_given) {
    if (c.target.kind == TimeProfile::Kind::Constant && c.target_file.empty())
      f.add("target", num(c.target.to));
    else
      f.add("target", profile(w, c.target, c.target_file));
  }
  f.add("command", name(c.command));
  if (c.kp != 0.0) f.add("kp", num(c.kp));
  if (c.ki != 0.0) f.add("ki", num(c.ki));
  if (c.kd != 0.0) f.add("kd", num(c.kd));
  if (c.derivative_filter != 0.0) f.add("derivative_filter", num(c.derivative_filter));
  if (c.derivative_on != "error") f.add("derivative_on", c.derivative_on);
  if (c.offset != 0.0) f.add("offset", num(c.offset));
  if (c.limits) f.add("limits", "[" + num((*c.limits)[0]) + ", " + num((*c.limits)[1]) + "]");
  if (c.anti_windup != "clamp") f.add("anti_windup", c.anti_windup);
  if (c.tracking_time != 0.0) f.add("tracking_time", num(c.tracking_time));
  if (c.sample_period != 0.0) f.add("sample_period", num(c.sample_period));
  if (c.delay != 0.0 || c.quantization != 0.0) {
    Flow sensor;
    if (c.delay != 0.0) sensor.add("delay", num(c.delay));
    if (c.quantization != 0.0) sensor.add("quantization", num(c.quantization));
    f.add("sensor", sensor.str());
  }
  return f.str();
}

std::string surface(const Writer& w, const SurfaceSpec& s) {
  Flow f;
  f.add("name", quoted(s.name)).add("mesh", quoted(w.file_ref(s.mesh)));
  if (!s.beams.empty()) {
    std::string list = "[";
    for (size_t i = 0; i < s.beams.size(); ++i) list += (i ? ", " : "") + name(s.beams[i]);
    f.add("beams", list + "]");
  } else if (!s.beam.empty()) {
    f.add("beam", name(s.beam));
  } else {
    f.add("body", name(s.body));
  }
  return f.str();
}

// ---------------------------------------------------------------------------------------------
// Analysis and outputs: the type's own settings, each only when it differs from the reader's default
// (a dynamic analysis always states its duration, step and output interval).

void write_analysis(Writer& w, const AnalysisSpec& a) {
  w.section_head("analysis");
  w.out << "  type: " << name(a.type) << "\n";
  auto line = [&](const char* key, const std::string& value) { w.out << "  " << key << ": " << value << "\n"; };
  if (a.type == "dynamic") {
    const DynamicAnalysisSpec& d = a.dynamics;
    const DynamicAnalysisSpec def;
    line("duration", num(d.duration));
    line("step", num(d.step));
    line("output_interval", num(d.output_interval));
    if (d.rho_inf != def.rho_inf) line("rho_inf", num(d.rho_inf));
    if (d.max_iterations != def.max_iterations) line("max_iterations", std::to_string(d.max_iterations));
    if (d.tolerance != def.tolerance) line("tolerance", num(d.tolerance));
    if (d.adaptive != def.adaptive) line("adaptive", d.adaptive ? "true" : "false");
    if (d.min_step != def.min_step) line("min_step", num(d.min_step));
    if (d.error_tolerance != def.error_tolerance) line("error_tolerance", num(d.error_tolerance));
    if (d.initial_state != def.initial_state) line("initial_state", name(d.initial_state));
    return;
  }
  if (a.type == "modal") {
    const ModalAnalysisSpec def;
    if (a.modal.modes != def.modes) line("modes", std::to_string(a.modal.modes));
    if (a.modal.about != def.about) line("about", name(a.modal.about));
    if (a.modal.about != "static") return;  // the static settings belong to about: static alone
  }
  if (a.type == "linearize") {
    const LinearizeAnalysisSpec& lin = a.linearize;
    if (lin.about != LinearizeAnalysisSpec().about) line("about", name(lin.about));
    w.out << "  inputs:\n";
    for (const LinearInputSpec& in : lin.inputs)
      w.out << "    - {"
            << (!in.joint.empty() ? "joint: " + name(in.joint)
                : in.load >= 0    ? "load: " + std::to_string(in.load)
                                  : "actuation: " + name(in.actuation))
            << "}\n";
    w.out << "  outputs:\n";
    for (const LinearOutputSpec& o : lin.outputs) {
      w.out << "    - {";
      if (!o.point.empty()) w.out << "point: " << name(o.point);
      if (!o.joint.empty()) w.out << "joint: " << name(o.joint);
      if (!o.beam.empty()) w.out << "beam: " << name(o.beam) << ", element: " << o.element;
      w.out << ", quantity: " << name(o.quantity) << "}\n";
    }
    if (lin.about != "static") return;
  }
  const StaticAnalysisSpec& s = a.statics;
  const StaticAnalysisSpec def;
  if (s.load_steps != def.load_steps) line("load_steps", std::to_string(s.load_steps));
  if (s.max_load_steps != def.max_load_steps) line("max_load_steps", std::to_string(s.max_load_steps));
  if (s.min_step != def.min_step) line("min_step", num(s.min_step));
  if (s.max_iterations != def.max_iterations) line("max_iterations", std::to_string(s.max_iterations));
  if (s.residual_tolerance != def.residual_tolerance) line("residual_tolerance", num(s.residual_tolerance));
  if (s.increment_tolerance != def.increment_tolerance) line("increment_tolerance", num(s.increment_tolerance));
}

void write_outputs(Writer& w, const OutputSpec& o) {
  const OutputSpec def;
  if (o.points.empty() && o.all_steps == def.all_steps && o.png_plots == def.png_plots && o.formats.empty()) return;
  w.section_head("outputs");
  if (!o.points.empty()) {
    std::string list = "[";
    for (size_t i = 0; i < o.points.size(); ++i) list += (i ? ", " : "") + name(o.points[i]);
    w.out << "  points: " << list << "]\n";
  }
  if (o.all_steps != def.all_steps) w.out << "  all_steps: " << (o.all_steps ? "true" : "false") << "\n";
  if (o.png_plots != def.png_plots) w.out << "  png_plots: " << (o.png_plots ? "true" : "false") << "\n";
  if (!o.formats.empty()) {
    std::string list = "[";
    for (size_t i = 0; i < o.formats.size(); ++i) list += (i ? ", " : "") + o.formats[i];
    w.out << "  formats: " << list << "]\n";
  }
}

// A top-level list of flow maps, one per line.
template <class Items, class F>
void write_list(Writer& w, const std::string& key, const Items& items, F item) {
  if (items.empty()) return;
  w.section_head(key);
  for (const auto& i : items) w.out << "  - " << item(i) << "\n";
}

}  // namespace

std::string write_spec(const Spec& spec, const WriteSpecOptions& options) {
  Writer w(spec, options);
  for (const auto& line : options.header) w.comment(line);
  if (!spec.title.empty()) w.out << "title: " << quoted(spec.title) << "\n";
  if (!spec.materials.empty()) {
    w.section_head("materials");
    for (const auto& [key, m] : spec.materials) w.out << "  " << name(key) << ": " << material(m) << "\n";
  }
  if (!spec.beams.empty()) {
    w.section_head("beams");
    for (const auto& b : spec.beams) write_beam(w, b);
  }
  write_list(w, "rigid_bodies", spec.bodies, body);
  write_list(w, "joints", spec.joints, [&](const JointSpec& j) { return joint(w, j); });
  write_list(w, "supports", spec.supports, support);
  write_list(w, "loads", spec.loads, [&](const LoadSpec& l) { return load(w, l); });
  write_analysis(w, spec.analysis);
  write_outputs(w, spec.outputs);
  write_list(w, "surfaces", spec.surfaces, [&](const SurfaceSpec& s) { return surface(w, s); });
  write_list(w, "controllers", spec.controllers, [&](const ControllerSpec& c) { return controller(w, c); });
  return w.out.str();
}

}  // namespace rf::model
