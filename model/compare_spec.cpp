// model/compare_spec.cpp — two Specs compared field by field, stopping at the first difference.
#include "model/compare_spec.hpp"

#include <cmath>

#include "common/format_number.hpp"

namespace rf::model {
namespace {

/// Collects the first difference; every check after it is a no-op.
class Diff {
 public:
  const std::string& first() const { return first_; }
  bool found() const { return !first_.empty(); }

  void number(const std::string& path, double a, double b) {
    if (!found() && !(a == b) && !(std::isnan(a) && std::isnan(b)))
      first_ = path + ": " + format_number(a) + " vs " + format_number(b);
  }
  void integer(const std::string& path, long a, long b) {
    if (!found() && a != b) first_ = path + ": " + std::to_string(a) + " vs " + std::to_string(b);
  }
  void flag(const std::string& path, bool a, bool b) {
    if (!found() && a != b) first_ = path + ": " + (a ? "true" : "false") + " vs " + (b ? "true" : "false");
  }
  void text(const std::string& path, const std::string& a, const std::string& b) {
    if (!found() && a != b) first_ = path + ": '" + a + "' vs '" + b + "'";
  }
  template <class M>
  void numbers(const std::string& path, const M& a, const M& b) {
    for (Eigen::Index i = 0; i < a.rows(); ++i)
      for (Eigen::Index j = 0; j < a.cols(); ++j)
        number(path + (a.cols() == 1 ? "[" + std::to_string(i) + "]"
                                     : "(" + std::to_string(i) + "," + std::to_string(j) + ")"),
               a(i, j), b(i, j));
  }
  void numbers(const std::string& path, const std::vector<double>& a, const std::vector<double>& b) {
    if (!same_size(path, a.size(), b.size())) return;
    for (size_t i = 0; i < a.size(); ++i) number(path + "[" + std::to_string(i) + "]", a[i], b[i]);
  }
  void texts(const std::string& path, const std::vector<std::string>& a, const std::vector<std::string>& b) {
    if (!same_size(path, a.size(), b.size())) return;
    for (size_t i = 0; i < a.size(); ++i) text(path + "[" + std::to_string(i) + "]", a[i], b[i]);
  }
  /// Both present (then true: compare the values) or both absent; a difference otherwise.
  template <class T>
  bool both(const std::string& path, const std::optional<T>& a, const std::optional<T>& b) {
    if (!found() && a.has_value() != b.has_value())
      first_ = path + ": " + (a ? "given" : "absent") + " vs " + (b ? "given" : "absent");
    return !found() && a && b;
  }
  bool same_size(const std::string& path, size_t a, size_t b) {
    if (!found() && a != b) first_ = path + ": " + std::to_string(a) + " items vs " + std::to_string(b);
    return !found();
  }

 private:
  std::string first_;
};

void compare(Diff& d, const std::string& p, const solver::TimeProfile& a, const solver::TimeProfile& b) {
  d.integer(p + ".kind", static_cast<long>(a.kind), static_cast<long>(b.kind));
  d.number(p + ".start", a.start, b.start);
  d.number(p + ".end", a.end, b.end);
  d.number(p + ".from", a.from, b.from);
  d.number(p + ".to", a.to, b.to);
  d.number(p + ".frequency", a.frequency, b.frequency);
  d.number(p + ".phase", a.phase, b.phase);
  d.number(p + ".amplitude", a.amplitude, b.amplitude);
  d.number(p + ".offset", a.offset, b.offset);
  d.number(p + ".accel_fraction", a.accel_fraction, b.accel_fraction);
  d.integer(p + ".order", a.order, b.order);
  d.numbers(p + ".knot_t", a.knot_t, b.knot_t);
  d.numbers(p + ".knot_value", a.knot_value, b.knot_value);
  d.numbers(p + ".knot_accel", a.knot_accel, b.knot_accel);
}

void compare(Diff& d, const std::string& p, const SectionSpec& a, const SectionSpec& b) {
  if (d.both(p + ".stiffness", a.stiffness, b.stiffness)) d.numbers(p + ".stiffness", *a.stiffness, *b.stiffness);
  if (d.both(p + ".mass_per_length", a.mass_per_length, b.mass_per_length))
    d.number(p + ".mass_per_length", *a.mass_per_length, *b.mass_per_length);
  if (d.both(p + ".rotary_inertia", a.rotary_inertia, b.rotary_inertia))
    d.numbers(p + ".rotary_inertia", *a.rotary_inertia, *b.rotary_inertia);
  if (d.same_size(p + ".fibres", a.fibres.size(), b.fibres.size()))
    for (size_t i = 0; i < a.fibres.size(); ++i)
      d.numbers(p + ".fibres[" + std::to_string(i) + "]", a.fibres[i], b.fibres[i]);
  if (d.both(p + ".modulus", a.modulus, b.modulus)) d.number(p + ".modulus", *a.modulus, *b.modulus);
  d.text(p + ".material", a.material, b.material);
  d.integer(p + ".shape.kind", static_cast<long>(a.shape.kind), static_cast<long>(b.shape.kind));
  d.number(p + ".shape.radius", a.shape.radius, b.shape.radius);
  d.number(p + ".shape.outer_radius", a.shape.outer_radius, b.shape.outer_radius);
  d.number(p + ".shape.inner_radius", a.shape.inner_radius, b.shape.inner_radius);
  d.number(p + ".shape.width", a.shape.width, b.shape.width);
  d.number(p + ".shape.height", a.shape.height, b.shape.height);
}

void compare(Diff& d, const std::string& p, const PointOrRef& a, const PointOrRef& b) {
  if (d.both(p, a.coords, b.coords)) d.numbers(p, *a.coords, *b.coords);
  d.text(p + ".ref", a.ref, b.ref);
}

void compare(Diff& d, const std::string& p, const BeamSpec& a, const BeamSpec& b) {
  d.text(p + ".name", a.name, b.name);
  compare(d, p + ".start", a.start, b.start);
  if (d.both(p + ".end", a.end, b.end)) compare(d, p + ".end", *a.end, *b.end);
  if (d.same_size(p + ".points", a.points.size(), b.points.size()))
    for (size_t i = 0; i < a.points.size(); ++i) d.numbers(p + ".points[" + std::to_string(i) + "]", a.points[i], b.points[i]);
  if (d.both(p + ".arc", a.arc, b.arc)) {
    d.numbers(p + ".arc.center", a.arc->center, b.arc->center);
    d.numbers(p + ".arc.axis", a.arc->axis, b.arc->axis);
    d.number(p + ".arc.angle", a.arc->angle, b.arc->angle);
  }
  d.integer(p + ".elements", a.elements, b.elements);
  if (d.both(p + ".z_axis", a.z_axis, b.z_axis)) d.numbers(p + ".z_axis", *a.z_axis, *b.z_axis);
  compare(d, p + ".section", a.section, b.section);
  if (!d.same_size(p + ".stations", a.stations.size(), b.stations.size())) return;
  for (size_t i = 0; i < a.stations.size(); ++i) {
    const std::string s = p + ".stations[" + std::to_string(i) + "]";
    const BeamStationSpec &x = a.stations[i], &y = b.stations[i];
    d.numbers(s + ".position", x.position, y.position);
    if (d.both(s + ".z_axis", x.z_axis, y.z_axis)) d.numbers(s + ".z_axis", *x.z_axis, *y.z_axis);
    compare(d, s + ".section", x.section, y.section);
  }
}

void compare(Diff& d, const std::string& p, const RigidBodySpec& a, const RigidBodySpec& b) {
  d.text(p + ".name", a.name, b.name);
  d.number(p + ".mass", a.mass, b.mass);
  d.numbers(p + ".inertia", a.inertia, b.inertia);
  d.numbers(p + ".position", a.position, b.position);
  const Eigen::Vector4d qa(a.orientation.w(), a.orientation.x(), a.orientation.y(), a.orientation.z());
  const Eigen::Vector4d qb(b.orientation.w(), b.orientation.x(), b.orientation.y(), b.orientation.z());
  d.numbers(p + ".orientation", qa, qb);
  d.text(p + ".attached_to", a.attached_to, b.attached_to);
  if (d.both(p + ".reference_point", a.reference_point, b.reference_point))
    d.numbers(p + ".reference_point", *a.reference_point, *b.reference_point);
  if (d.both(p + ".velocity", a.velocity, b.velocity)) d.numbers(p + ".velocity", *a.velocity, *b.velocity);
  if (d.both(p + ".angular_velocity", a.angular_velocity, b.angular_velocity))
    d.numbers(p + ".angular_velocity", *a.angular_velocity, *b.angular_velocity);
}

void compare(Diff& d, const std::string& p, const JointSpec& a, const JointSpec& b) {
  d.text(p + ".name", a.name, b.name);
  d.text(p + ".type", a.type, b.type);
  d.text(p + ".a", a.a, b.a);
  d.text(p + ".b", a.b, b.b);
  if (d.both(p + ".position", a.position, b.position)) d.numbers(p + ".position", *a.position, *b.position);
  d.numbers(p + ".axis", a.axis, b.axis);
  if (d.both(p + ".x_axis", a.x_axis, b.x_axis)) d.numbers(p + ".x_axis", *a.x_axis, *b.x_axis);
  d.number(p + ".stiffness", a.stiffness, b.stiffness);
  d.number(p + ".damping", a.damping, b.damping);
  d.number(p + ".rest", a.rest, b.rest);
  if (d.both(p + ".motion", a.motion, b.motion)) compare(d, p + ".motion", *a.motion, *b.motion);
  d.text(p + ".motion_file", a.motion_file, b.motion_file);
  if (d.both(p + ".force", a.force, b.force)) compare(d, p + ".force", *a.force, *b.force);
  d.text(p + ".force_file", a.force_file, b.force_file);
}

void compare(Diff& d, const std::string& p, const LoadSpec& a, const LoadSpec& b) {
  d.integer(p + ".kind", static_cast<long>(a.kind), static_cast<long>(b.kind));
  d.text(p + ".point", a.point, b.point);
  d.text(p + ".beam", a.beam, b.beam);
  d.numbers(p + ".value", a.value, b.value);
  d.flag(p + ".follower", a.follower, b.follower);
  compare(d, p + ".profile", a.profile, b.profile);
  d.text(p + ".profile_file", a.profile_file, b.profile_file);
  d.numbers(p + ".stress", a.stress, b.stress);
  d.integer(p + ".first_station", a.first_station, b.first_station);
  d.integer(p + ".last_station", a.last_station, b.last_station);
}

void compare(Diff& d, const AnalysisSpec& a, const AnalysisSpec& b) {
  d.text("analysis.type", a.type, b.type);
  const StaticAnalysisSpec &s = a.statics, &t = b.statics;
  d.integer("analysis.statics.load_steps", s.load_steps, t.load_steps);
  d.integer("analysis.statics.max_load_steps", s.max_load_steps, t.max_load_steps);
  d.number("analysis.statics.min_step", s.min_step, t.min_step);
  d.integer("analysis.statics.max_iterations", s.max_iterations, t.max_iterations);
  d.number("analysis.statics.residual_tolerance", s.residual_tolerance, t.residual_tolerance);
  d.number("analysis.statics.increment_tolerance", s.increment_tolerance, t.increment_tolerance);
  const DynamicAnalysisSpec &x = a.dynamics, &y = b.dynamics;
  d.number("analysis.dynamics.duration", x.duration, y.duration);
  d.number("analysis.dynamics.step", x.step, y.step);
  d.number("analysis.dynamics.output_interval", x.output_interval, y.output_interval);
  d.number("analysis.dynamics.rho_inf", x.rho_inf, y.rho_inf);
  d.integer("analysis.dynamics.max_iterations", x.max_iterations, y.max_iterations);
  d.number("analysis.dynamics.tolerance", x.tolerance, y.tolerance);
  d.flag("analysis.dynamics.adaptive", x.adaptive, y.adaptive);
  d.number("analysis.dynamics.min_step", x.min_step, y.min_step);
  d.number("analysis.dynamics.error_tolerance", x.error_tolerance, y.error_tolerance);
  d.text("analysis.dynamics.initial_state", x.initial_state, y.initial_state);
  d.integer("analysis.modal.modes", a.modal.modes, b.modal.modes);
  d.text("analysis.modal.about", a.modal.about, b.modal.about);
  const LinearizeAnalysisSpec &la = a.linearize, &lb = b.linearize;
  d.text("analysis.linearize.about", la.about, lb.about);
  if (d.same_size("analysis.linearize.inputs", la.inputs.size(), lb.inputs.size()))
    for (size_t i = 0; i < la.inputs.size(); ++i) {
      const std::string p = "analysis.linearize.inputs[" + std::to_string(i) + "]";
      d.text(p + ".joint", la.inputs[i].joint, lb.inputs[i].joint);
      d.integer(p + ".load", la.inputs[i].load, lb.inputs[i].load);
      d.text(p + ".actuation", la.inputs[i].actuation, lb.inputs[i].actuation);
    }
  if (d.same_size("analysis.linearize.outputs", la.outputs.size(), lb.outputs.size()))
    for (size_t i = 0; i < la.outputs.size(); ++i) {
      const std::string p = "analysis.linearize.outputs[" + std::to_string(i) + "]";
      const LinearOutputSpec &oa = la.outputs[i], &ob = lb.outputs[i];
      d.text(p + ".point", oa.point, ob.point);
      d.text(p + ".joint", oa.joint, ob.joint);
      d.text(p + ".beam", oa.beam, ob.beam);
      d.integer(p + ".element", oa.element, ob.element);
      d.text(p + ".quantity", oa.quantity, ob.quantity);
    }
}

void compare(Diff& d, const std::string& p, const SurfaceSpec& a, const SurfaceSpec& b) {
  d.text(p + ".name", a.name, b.name);
  d.text(p + ".mesh", a.mesh, b.mesh);
  d.text(p + ".beam", a.beam, b.beam);
  d.texts(p + ".beams", a.beams, b.beams);
  d.text(p + ".body", a.body, b.body);
}

void compare(Diff& d, const std::string& p, const ControllerSpec& a, const ControllerSpec& b) {
  d.text(p + ".name", a.name, b.name);
  d.text(p + ".type", a.type, b.type);
  d.text(p + ".measure.joint", a.joint, b.joint);
  d.text(p + ".measure.point", a.point, b.point);
  d.integer(p + ".measure.component", a.component, b.component);
  d.flag(p + ".measure.quantity rotation", a.rotation, b.rotation);
  d.flag(p + ".target given", a.target_given, b.target_given);
  compare(d, p + ".target", a.target, b.target);
  d.text(p + ".target_file", a.target_file, b.target_file);
  d.text(p + ".command", a.command, b.command);
  d.number(p + ".kp", a.kp, b.kp);
  d.number(p + ".ki", a.ki, b.ki);
  d.number(p + ".kd", a.kd, b.kd);
  d.number(p + ".derivative_filter", a.derivative_filter, b.derivative_filter);
  d.text(p + ".derivative_on", a.derivative_on, b.derivative_on);
  d.number(p + ".offset", a.offset, b.offset);
  if (d.both(p + ".limits", a.limits, b.limits)) {
    d.number(p + ".limits[0]", (*a.limits)[0], (*b.limits)[0]);
    d.number(p + ".limits[1]", (*a.limits)[1], (*b.limits)[1]);
  }
  d.text(p + ".anti_windup", a.anti_windup, b.anti_windup);
  d.number(p + ".tracking_time", a.tracking_time, b.tracking_time);
  d.number(p + ".sample_period", a.sample_period, b.sample_period);
  d.number(p + ".sensor.delay", a.delay, b.delay);
  d.number(p + ".sensor.quantization", a.quantization, b.quantization);
  d.text(p + ".about", a.about, b.about);
  d.text(p + ".gain", a.gain_file, b.gain_file);
  if (d.same_size(p + ".gain rows", static_cast<size_t>(a.gain.rows()), static_cast<size_t>(b.gain.rows())) &&
      d.same_size(p + ".gain columns", static_cast<size_t>(a.gain.cols()), static_cast<size_t>(b.gain.cols())))
    for (Eigen::Index k = 0; k < a.gain.size() && !d.found(); ++k)
      d.number(p + ".gain entry " + std::to_string(k), a.gain.data()[k], b.gain.data()[k]);
  d.texts(p + ".commands", a.commands, b.commands);
  if (d.same_size(p + ".offset", a.offsets.size(), b.offsets.size()))
    for (size_t k = 0; k < a.offsets.size(); ++k)
      d.number(p + ".offset[" + std::to_string(k) + "]", a.offsets[k], b.offsets[k]);
}

// Each pair of a list's items, as "key[i]".
template <class T>
void compare_list(Diff& d, const std::string& key, const std::vector<T>& a, const std::vector<T>& b) {
  if (!d.same_size(key, a.size(), b.size())) return;
  for (size_t i = 0; i < a.size() && !d.found(); ++i) compare(d, key + "[" + std::to_string(i) + "]", a[i], b[i]);
}

}  // namespace

std::string first_difference(const Spec& a, const Spec& b) {
  Diff d;
  d.text("title", a.title, b.title);
  std::vector<std::string> names_a, names_b;
  for (const auto& m : a.materials) names_a.push_back(m.first);
  for (const auto& m : b.materials) names_b.push_back(m.first);
  d.texts("materials", names_a, names_b);
  for (const auto& [name, m] : a.materials) {
    if (d.found()) break;
    const MaterialSpec& n = b.materials.at(name);
    const std::string p = "materials['" + name + "']";
    d.text(p + ".name", m.name, n.name);
    d.number(p + ".E", m.E, n.E);
    if (d.both(p + ".nu", m.nu, n.nu)) d.number(p + ".nu", *m.nu, *n.nu);
    if (d.both(p + ".G", m.G, n.G)) d.number(p + ".G", *m.G, *n.G);
    d.number(p + ".density", m.density, n.density);
  }
  compare_list(d, "beams", a.beams, b.beams);
  compare_list(d, "rigid_bodies", a.bodies, b.bodies);
  compare_list(d, "joints", a.joints, b.joints);
  if (d.same_size("supports", a.supports.size(), b.supports.size()))
    for (size_t i = 0; i < a.supports.size(); ++i) {
      const std::string p = "supports[" + std::to_string(i) + "]";
      d.text(p + ".point", a.supports[i].point, b.supports[i].point);
      d.integer(p + ".kind", static_cast<long>(a.supports[i].kind), static_cast<long>(b.supports[i].kind));
    }
  compare_list(d, "loads", a.loads, b.loads);
  compare(d, a.analysis, b.analysis);
  d.texts("outputs.points", a.outputs.points, b.outputs.points);
  d.flag("outputs.all_steps", a.outputs.all_steps, b.outputs.all_steps);
  d.flag("outputs.png_plots", a.outputs.png_plots, b.outputs.png_plots);
  d.texts("outputs.formats", a.outputs.formats, b.outputs.formats);
  compare_list(d, "surfaces", a.surfaces, b.surfaces);
  compare_list(d, "controllers", a.controllers, b.controllers);
  return d.first();
}

}  // namespace rf::model
