// model/read_controllers.cpp — the feedback controllers of the dynamics (`controllers:`): a PID law from a
// measurement (a joint's coordinate or a component of a named point's position) through a sensor to one input.
// Names (joints, points, inputs) are checked against the compiled model in compile_model.
#include <algorithm>
#include <cmath>

#include "model/model_keys.hpp"
#include "model/read_items.hpp"

namespace rf::model::detail {

ControllerSpec read_controller(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx,
                               std::vector<std::string>& names) {
  ControllerSpec c;
  c.src = at;
  MapReader m(r, n, at, ctx, kControllerKeys);
  if (!m.valid()) return c;
  if (const auto name = m.ref("name", "a controller name")) {
    c.name = *name;
    if (std::find(names.begin(), names.end(), *name) != names.end())
      r.error(m.value_loc("name"), m.label("name") + ": '" + *name + "' names another controller already");
    names.push_back(*name);
  }
  if (const auto type = m.choice("type")) c.type = *type;

  if (m.require("measure")) {
    c.measure_src = m.value_loc("measure");
    MapReader meas(r, m.value("measure"), c.measure_src, m.label("measure"), kControllerMeasureKeys);
    if (meas.valid()) {
      if (meas.has("joint") == meas.has("point")) {
        r.error(c.measure_src, meas.prefix() +
                                   "give exactly one of joint (its coordinate q) or point with component (a "
                                   "component of its position in world)");
      } else if (meas.has("joint")) {
        c.measure_target_src = meas.value_loc("joint");
        c.joint = meas.ref("joint", "a joint name").value_or("");
        if (meas.has("component")) meas.not_allowed("component", "with joint (a joint has one coordinate)");
        if (meas.has("quantity")) meas.not_allowed("quantity", "with joint (it measures the joint's coordinate)");
      } else {
        c.measure_target_src = meas.value_loc("point");
        c.point = meas.ref("point", kPointName).value_or("");
        if (const auto comp = meas.choice("component", true)) c.component = (*comp)[0] - 'x';
        if (const auto q = meas.choice("quantity")) c.rotation = *q == "rotation";
      }
    }
  }

  if (m.has("target")) {
    const YAML::Node t = m.value("target");
    const SourceLoc t_at = m.value_loc("target");
    c.target_given = true;
    if (t.IsMap()) {
      if (auto p = read_time_profile(r, t, t_at, m.label("target"), c.target_file)) c.target = *p;
    } else if (const auto v = read_number(r, t, t_at, m.label("target") + " (a number, or a profile map)")) {
      c.target.kind = solver::TimeProfile::Kind::Constant;
      c.target.to = *v;
    }
  } else {
    c.target.kind = solver::TimeProfile::Kind::Constant;
    c.target.to = 0.0;
  }

  if (const auto cmd = m.string("command")) {
    c.command = *cmd;
    c.command_src = m.value_loc("command");
  }
  c.kp = m.number_or_default("kp");
  c.ki = m.number_or_default("ki");
  c.kd = m.number_or_default("kd");
  c.derivative_filter = m.number_or_default("derivative_filter");
  if (const auto on = m.choice("derivative_on")) c.derivative_on = *on;
  c.offset = m.number_or_default("offset");
  if (m.has("limits")) {
    c.limits_src = m.value_loc("limits");
    if (const auto lim = read_numbers(r, m.value("limits"), c.limits_src, m.label("limits") + " [min, max]", 2)) {
      if (!((*lim)[0] < (*lim)[1]))
        r.error(c.limits_src, m.label("limits") + ": min " + fmt((*lim)[0]) + " must be below max " + fmt((*lim)[1]));
      else
        c.limits = Vec2((*lim)[0], (*lim)[1]);
    }
  }
  if (m.has("anti_windup")) c.anti_windup_src = m.value_loc("anti_windup");
  if (const auto aw = m.choice("anti_windup")) c.anti_windup = *aw;
  if (const auto tt = m.number("tracking_time")) {
    c.tracking_time = *tt;
    if (c.anti_windup != "back_calculation")
      m.not_allowed("tracking_time",
                    "unless anti_windup is back_calculation (it sets how fast the integral tracks "
                    "the saturated command)");
  }
  if ((m.has("anti_windup") || m.has("tracking_time")) && !m.has("limits"))
    r.error(m.has("anti_windup") ? c.anti_windup_src : m.value_loc("tracking_time"),
            m.prefix() + "anti-windup needs limits: [min, max] (without saturation the integral cannot wind up)");
  c.sample_period = m.number_or_default("sample_period");
  if (m.has("sensor")) {
    MapReader s(r, m.value("sensor"), m.value_loc("sensor"), m.label("sensor"), kSensorKeys);
    if (s.valid()) {
      c.delay = s.number_or_default("delay");
      c.quantization = s.number_or_default("quantization");
    }
  }
  return c;
}

}  // namespace rf::model::detail
