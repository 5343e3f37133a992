// model/read_analysis.cpp — the analysis (static: incremental loading; dynamic: time integration; modal: modes
// about the reference state or a static equilibrium; linearize: a linear state-space model about one) and what to
// write.
#include <algorithm>

#include "model/model_keys.hpp"
#include "model/read_items.hpp"

namespace rf::model::detail {

namespace {

void read_dynamics(Reader& r, MapReader& m, DynamicAnalysisSpec& d) {
  m.prefer(kDynamicAnalysisKeys);
  d.duration = m.number("duration").value_or(0.0);
  d.step = m.number("step").value_or(0.0);
  d.output_interval = m.number_or_default("output_interval");
  d.rho_inf = m.number_or_default("rho_inf");
  d.max_iterations = m.integer_or_default("max_iterations");
  d.tolerance = m.number_or_default("tolerance");
  d.adaptive = m.boolean_or_default("adaptive");
  d.min_step = m.number_or_default("min_step");
  d.error_tolerance = m.number_or_default("error_tolerance");
  if (const auto init = m.choice("initial_state")) d.initial_state = *init;
  if (d.error_tolerance > 0.0 && !d.adaptive)
    r.error(m.value_loc("error_tolerance"), m.label("error_tolerance") + " needs 'adaptive: true' (it sizes the step)");
  if (d.step > 0.0 && d.duration > 0.0 && d.step > d.duration)
    r.error(m.value_loc("step"), m.label("step") + " must not exceed the duration");
}

void read_statics(MapReader& m, StaticAnalysisSpec& st) {
  m.prefer(kStaticAnalysisKeys);
  st.load_steps = m.integer_or_default("load_steps");
  st.max_load_steps = m.integer_or_default("max_load_steps");
  st.min_step = m.number_or_default("min_step");
  st.max_iterations = m.integer_or_default("max_iterations");
  st.residual_tolerance = m.number_or_default("residual_tolerance");
  st.increment_tolerance = m.number_or_default("increment_tolerance");
}

// analysis.inputs / analysis.outputs of a linearize analysis: non-empty lists of maps.
bool read_list(Reader& r, MapReader& m, const std::string& key, const std::string& example, SourceLoc& src,
               YAML::Node& list) {
  if (!m.require(key)) return false;
  src = m.value_loc(key);
  list = m.value(key);
  if (!list.IsSequence() || list.size() == 0) {
    r.error(src, m.label(key) + ": expected a non-empty list of " + key + " such as " + example + ", got " +
                     (list.IsSequence() ? std::string("an empty list") : describe(list)));
    return false;
  }
  return true;
}

void read_linearize(Reader& r, MapReader& m, LinearizeAnalysisSpec& lin) {
  YAML::Node list;
  if (read_list(r, m, "inputs", "{joint: shoulder}, {load: 0} or {actuation: rod}", lin.inputs_src, list)) {
    for (size_t i = 0; i < list.size(); ++i) {
      const SourceLoc at = r.value_loc(list[i], lin.inputs_src);
      MapReader item(r, list[i], at, m.label("inputs") + "[" + std::to_string(i) + "]", kLinearInputKeys);
      if (!item.valid()) continue;
      LinearInputSpec in;
      in.src = at;
      int given = 0;
      for (const char* key : {"joint", "load", "actuation"}) {
        if (!item.has(key)) continue;
        ++given;
        in.target_src = item.value_loc(key);
        if (std::string(key) == "load")
          in.load = item.integer(key).value_or(-1);
        else
          (std::string(key) == "joint" ? in.joint : in.actuation) = item.string(key).value_or("");
      }
      if (given != 1)
        r.error(at, item.prefix() +
                        "give exactly one of joint (a joint's force), load (the multiplier of loads[k]) "
                        "or actuation (the active stress level of a beam)");
      else
        lin.inputs.push_back(in);
    }
  }
  if (read_list(r, m, "outputs",
                "{point: arm.end, quantity: position}, {joint: shoulder, quantity: q} or "
                "{beam: rod, element: 0, quantity: strain}",
                lin.outputs_src, list)) {
    for (size_t i = 0; i < list.size(); ++i) {
      const SourceLoc at = r.value_loc(list[i], lin.outputs_src);
      MapReader item(r, list[i], at, m.label("outputs") + "[" + std::to_string(i) + "]", kLinearOutputKeys);
      if (!item.valid()) continue;
      LinearOutputSpec out;
      out.src = at;
      int given = 0;
      for (const char* key : {"point", "joint", "beam"}) {
        if (!item.has(key)) continue;
        ++given;
        out.target_src = item.value_loc(key);
        const std::string k = key;
        (k == "point" ? out.point : k == "joint" ? out.joint : out.beam) = item.string(key).value_or("");
      }
      const auto quantity = item.choice("quantity");
      if (item.has("element")) {
        out.element_src = item.value_loc("element");
        out.element = item.integer("element").value_or(-1);
      }
      if (given != 1) {
        r.error(at, item.prefix() + "give exactly one of point, joint or beam");
        continue;
      }
      if (!quantity) continue;
      out.quantity = *quantity;
      const char* wanted = !out.point.empty() ? "position or rotation" : !out.joint.empty() ? "q or q_dot" : "strain";
      const bool fits = !out.point.empty()   ? (out.quantity == "position" || out.quantity == "rotation")
                        : !out.joint.empty() ? (out.quantity == "q" || out.quantity == "q_dot")
                                             : out.quantity == "strain";
      if (!fits) {
        r.error(item.value_loc("quantity"), item.label("quantity") + ": '" + out.quantity +
                                                "' is not a quantity of a " +
                                                (!out.point.empty()   ? "point"
                                                 : !out.joint.empty() ? "joint"
                                                                      : "beam") +
                                                " (give " + wanted + ")");
        continue;
      }
      if (out.beam.empty() && item.has("element")) {
        item.not_allowed("element", "without beam (it numbers a beam's elements)");
        continue;
      }
      if (!out.beam.empty() && !item.has("element")) {
        item.missing("element", "the element of the beam whose strain is output, 0 at the beam's start");
        continue;
      }
      lin.outputs.push_back(out);
    }
  }
}

}  // namespace

void read_analysis(Reader& r, const YAML::Node& n, const SourceLoc& at, AnalysisSpec& an) {
  an.src = at;
  an.statics.src = at;
  an.modal.modes_src = at;
  const std::vector<const KeyTable*> tables = {&kStaticAnalysisKeys, &kDynamicAnalysisKeys, &kModalAnalysisKeys,
                                               &kLinearizeAnalysisKeys};
  MapReader m(r, n, at, "analysis", tables);
  if (!m.valid()) return;
  std::vector<std::string> types;
  for (const KeyTable* table : tables)
    for (const std::string& t : table->find("type")->choices) types.push_back(t);
  if (const auto type = m.choice_among("type", types, false)) an.type = *type;
  const bool dynamic = an.type == "dynamic", modal = an.type == "modal", linear = an.type == "linearize";
  if (linear) {
    m.prefer(kLinearizeAnalysisKeys);
    if (const auto about = m.choice("about")) an.linearize.about = *about;
  }
  if (modal) {
    m.prefer(kModalAnalysisKeys);
    an.modal.modes = m.integer_or_default("modes");
    if (m.has("modes")) an.modal.modes_src = m.value_loc("modes");
    if (const auto about = m.choice("about")) an.modal.about = *about;
  }
  // Keys of the other analysis types are errors, so a setting is never silently ignored: the static keys of a
  // modal or linearize analysis set the equilibrium it is about, so they need about: static.
  const KeyTable& mine = dynamic  ? kDynamicAnalysisKeys
                         : modal  ? kModalAnalysisKeys
                         : linear ? kLinearizeAnalysisKeys
                                  : kStaticAnalysisKeys;
  const bool about_kind = modal || linear;
  const bool about_static = (modal && an.modal.about == "static") || (linear && an.linearize.about == "static");
  for (const auto& k : m.keys()) {
    if (k == "type") continue;
    if (!mine.find(k))
      m.not_allowed(k, std::string("for a ") + an.type + " analysis");
    else if (about_kind && !about_static && kStaticAnalysisKeys.find(k))
      m.not_allowed(k, std::string("for a ") + an.type +
                           " analysis about the reference state (it sets the static equilibrium of 'about: static')");
  }
  if (dynamic)
    read_dynamics(r, m, an.dynamics);
  else if (!about_kind || about_static)
    read_statics(m, an.statics);
  if (linear) read_linearize(r, m, an.linearize);
}

namespace {
std::string comma_list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}
}  // namespace

void read_outputs(Reader& r, const YAML::Node& n, const SourceLoc& at, OutputSpec& out) {
  out.src = at;
  MapReader m(r, n, at, "outputs", kOutputKeys);
  if (!m.valid()) return;
  if (m.has("points")) {
    out.points_src = m.value_loc("points");
    const YAML::Node pts = m.value("points");
    if (!pts.IsSequence()) {
      r.error(out.points_src, m.label("points") + ": expected a list of point names, got " + describe(pts));
    } else {
      for (size_t i = 0; i < pts.size(); ++i) {
        const YAML::Node p = pts[i];
        if (const auto s = read_ref(r, p, r.value_loc(p, out.points_src),
                                    m.label("points") + "[" + std::to_string(i) + "]", kPointName))
          out.points.push_back(*s);
      }
    }
  }
  out.all_steps = m.boolean_or_default("all_steps");
  out.png_plots = m.boolean_or_default("png_plots");
  if (m.has("formats")) {
    out.formats_src = m.value_loc("formats");
    const YAML::Node f = m.value("formats");
    if (!f.IsSequence() || f.size() == 0) {
      r.error(out.formats_src, m.label("formats") + ": expected a list of output formats (" +
                                   comma_list(output_formats()) + "), got " + describe(f));
      return;
    }
    for (size_t i = 0; i < f.size(); ++i) {
      const SourceLoc item_at = r.value_loc(f[i], out.formats_src);
      const std::string name = f[i].IsScalar() ? f[i].Scalar() : "";
      const auto& known = output_formats();
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        const std::string guess = closest_match(name, known);
        r.error(item_at, m.label("formats") + "[" + std::to_string(i) + "]: unknown output format '" + name + "'" +
                             (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                             "; formats: " + comma_list(known));
      } else if (std::find(out.formats.begin(), out.formats.end(), name) != out.formats.end()) {
        r.error(item_at, m.label("formats") + "[" + std::to_string(i) + "]: '" + name + "' is listed twice");
      } else {
        out.formats.push_back(name);
      }
    }
  }
}

}  // namespace rf::model::detail

namespace rf::model {

const std::vector<std::string>& output_formats() {
  static const std::vector<std::string> f = {"csv", "vtk", "animation", "report", "png", "stl",
                                             "obj", "ply", "3mf",       "gltf",   "glb"};
  return f;
}

}  // namespace rf::model
