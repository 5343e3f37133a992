// model/read_analysis.cpp — the analysis (static: incremental loading; dynamic: time integration; modal: modes
// about the reference state or a static equilibrium) and what to write.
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

}  // namespace

void read_analysis(Reader& r, const YAML::Node& n, const SourceLoc& at, AnalysisSpec& an) {
  an.src = at;
  an.statics.src = at;
  an.modal.modes_src = at;
  const std::vector<const KeyTable*> tables = {&kStaticAnalysisKeys, &kDynamicAnalysisKeys, &kModalAnalysisKeys};
  MapReader m(r, n, at, "analysis", tables);
  if (!m.valid()) return;
  std::vector<std::string> types;
  for (const KeyTable* table : tables)
    for (const std::string& t : table->find("type")->choices) types.push_back(t);
  if (const auto type = m.choice_among("type", types, false)) an.type = *type;
  const bool dynamic = an.type == "dynamic", modal = an.type == "modal";
  if (modal) {
    m.prefer(kModalAnalysisKeys);
    an.modal.modes = m.integer_or_default("modes");
    if (m.has("modes")) an.modal.modes_src = m.value_loc("modes");
    if (const auto about = m.choice("about")) an.modal.about = *about;
  }
  // Keys of the other analysis types are errors, so a setting is never silently ignored: the static keys of a
  // modal analysis set the equilibrium it is about, so they need about: static.
  const KeyTable& mine = dynamic ? kDynamicAnalysisKeys : modal ? kModalAnalysisKeys : kStaticAnalysisKeys;
  const bool about_static = modal && an.modal.about == "static";
  for (const auto& k : m.keys()) {
    if (k == "type") continue;
    if (!mine.find(k))
      m.not_allowed(k, std::string("for a ") + an.type + " analysis");
    else if (modal && !about_static && kStaticAnalysisKeys.find(k))
      m.not_allowed(k,
                    "for a modal analysis about the reference state (it sets the static equilibrium of "
                    "'about: static')");
  }
  if (dynamic)
    read_dynamics(r, m, an.dynamics);
  else if (!modal || about_static)
    read_statics(m, an.statics);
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
