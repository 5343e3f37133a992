// model/read_controllers.cpp — the feedback controllers of the dynamics (`controllers:`): a PID law from a
// measurement (a joint's coordinate or a component of a named point's position) through a sensor to one input, or
// a state feedback with its gain from a Matrix Market file. Names (joints, points, inputs) and the gain's size are
// checked against the compiled model in compile_model.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/regular_file.hpp"
#include "model/model_keys.hpp"
#include "model/read_items.hpp"

namespace rf::model::detail {
namespace {

void read_limits(Reader& r, MapReader& m, ControllerSpec& c) {
  c.limits_src = m.value_loc("limits");
  if (const auto lim = read_numbers(r, m.value("limits"), c.limits_src, m.label("limits") + " [min, max]", 2)) {
    if (!((*lim)[0] < (*lim)[1]))
      r.error(c.limits_src, m.label("limits") + ": min " + fmt((*lim)[0]) + " must be below max " + fmt((*lim)[1]));
    else
      c.limits = Vec2((*lim)[0], (*lim)[1]);
  }
}

void read_limits_and_period(Reader& r, MapReader& m, ControllerSpec& c) {
  if (m.has("limits")) read_limits(r, m, c);
  c.sample_period = m.number_or_default("sample_period");
}

// A dense matrix from a Matrix Market file (coordinate or array, real or integer, general). A small reader rather
// than Eigen's loadMarket: that one returns only success or failure, and a user needs the line that is wrong.
bool read_market_matrix(Reader& r, const std::filesystem::path& file, const SourceLoc& at, const std::string& label,
                        Eigen::MatrixXd& out) {
  const std::string name = "'" + file.string() + "'";
  if (const std::string problem = regular_file_problem(file); !problem.empty()) {
    r.error(at, label + ": cannot read the Matrix Market file " + name + ": " + problem +
                    " (relative paths are taken from the model file's folder)");
    return false;
  }
  std::ifstream in(file);
  std::string line;
  int line_no = 0;
  const auto fail = [&](const std::string& why) {
    r.error(at, label + ": " + name + " line " + std::to_string(line_no) + ": " + why);
    return false;
  };
  if (!std::getline(in, line)) return ++line_no, fail("empty file (a Matrix Market file starts with %%MatrixMarket)");
  ++line_no;
  std::istringstream header(line);
  std::string banner, object, format, field, symmetry;
  header >> banner >> object >> format >> field >> symmetry;
  for (std::string* w : {&object, &format, &field, &symmetry})
    std::transform(w->begin(), w->end(), w->begin(), [](unsigned char ch) { return std::tolower(ch); });
  if (banner != "%%MatrixMarket" || object != "matrix")
    return fail("not a Matrix Market matrix (the first line must be '%%MatrixMarket matrix coordinate real general')");
  if ((format != "coordinate" && format != "array") || (field != "real" && field != "integer") || symmetry != "general")
    return fail("'" + format + " " + field + " " + symmetry +
                "' is not supported (coordinate or array, real or integer, general)");
  const bool coordinate = format == "coordinate";
  long rows = -1, cols = -1, entries = -1, read = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '%') continue;
    std::istringstream ls(line);
    if (rows < 0) {
      ls >> rows >> cols;
      if (coordinate) ls >> entries;
      std::string rest;
      if (ls.fail() || rows < 1 || cols < 1 || (coordinate && entries < 0) || (ls >> rest))
        return fail(std::string("expected the size line '") + (coordinate ? "rows columns entries" : "rows columns") +
                    "' with positive sizes, found '" + line + "'");
      if (rows * cols > 1000000)
        return fail("a gain of " + std::to_string(rows) + " x " + std::to_string(cols) +
                    " is too large for a controller");
      out = Eigen::MatrixXd::Zero(rows, cols);
      if (!coordinate) entries = rows * cols;
      continue;
    }
    if (read == entries) return fail("more entries than the " + std::to_string(entries) + " the size line gives");
    long i = 0, j = 0;
    double v = 0.0;
    if (coordinate) ls >> i >> j;
    ls >> v;
    std::string rest;
    if (ls.fail() || (ls >> rest))
      return fail(std::string("expected ") + (coordinate ? "'row column value'" : "one value") + ", found '" + line +
                  "'");
    if (!std::isfinite(v)) return fail("the value is not finite");
    if (coordinate) {
      if (i < 1 || i > rows || j < 1 || j > cols)
        return fail("entry (" + std::to_string(i) + ", " + std::to_string(j) + ") is outside the " +
                    std::to_string(rows) + " x " + std::to_string(cols) + " matrix (indices start at 1)");
      out(i - 1, j - 1) += v;
    } else {
      out(read % rows, read / rows) = v;  // column by column
    }
    ++read;
  }
  if (rows < 0) return fail("no size line");
  if (read < entries)
    return fail("the file ends after " + std::to_string(read) + " of the " + std::to_string(entries) + " entries");
  return true;
}

void read_state_feedback(Reader& r, MapReader& m, ControllerSpec& c) {
  if (const auto about = m.choice("about")) c.about = *about;
  if (const auto gain = m.string("gain")) {
    c.gain_file = *gain;
    c.gain_src = m.value_loc("gain");
    std::filesystem::path file(*gain);
    if (file.is_relative() && !r.file.empty()) file = std::filesystem::path(r.file).parent_path() / file;
    read_market_matrix(r, file, c.gain_src, m.label("gain"), c.gain);
  }
  if (m.require("commands")) {
    const YAML::Node list = m.value("commands");
    if (!list.IsSequence() || list.size() == 0) {
      r.error(m.value_loc("commands"),
              m.label("commands") + ": expected a non-empty list of input names, found " + describe(list));
    } else {
      for (size_t k = 0; k < list.size(); ++k) {
        const SourceLoc loc = r.value_loc(list[k], m.value_loc("commands"));
        if (const auto name = read_string(r, list[k], loc, m.label("commands") + "[" + std::to_string(k) + "]")) {
          c.commands.push_back(*name);
          c.commands_src.push_back(loc);
        }
      }
    }
  }
  if (m.has("offset")) {
    c.offsets_src = m.value_loc("offset");
    const YAML::Node commands = m.has("commands") ? m.value("commands") : YAML::Node();
    const int n = commands.IsSequence() && commands.size() > 0 ? static_cast<int>(commands.size())
                                                               : static_cast<int>(m.value("offset").size());
    if (const auto off = read_numbers(r, m.value("offset"), c.offsets_src, m.label("offset") + " (one per command)", n))
      c.offsets.assign(off->data(), off->data() + off->size());
  }
}

// A state feedback's sensor: quantization is one resolution for every component of x or a list of one per
// component (their units differ: m, rad, m/s, rad/s); the list's length is checked against x when compiled.
void read_state_sensor(Reader& r, MapReader& m, ControllerSpec& c) {
  MapReader s(r, m.value("sensor"), m.value_loc("sensor"), m.label("sensor"), kStateSensorKeys);
  if (!s.valid()) return;
  c.delay = s.number_or_default("delay");
  if (!s.has("quantization")) return;
  c.quantization_src = s.value_loc("quantization");
  const YAML::Node q = s.value("quantization");
  const std::string label = s.label("quantization");
  if (q.IsSequence() && q.size() > 0) {
    if (const auto list = read_numbers(r, q, c.quantization_src, label + " (one per component of x)",
                                       static_cast<int>(q.size()), kNonNegative))
      c.quantizations.assign(list->data(), list->data() + list->size());
  } else if (!q.IsSequence()) {
    c.quantization =
        read_number(r, q, c.quantization_src, label + " (a number, or a list of one per component of x)", kNonNegative)
            .value_or(0.0);
  } else {
    r.error(c.quantization_src, label + ": expected a number or a non-empty list of numbers, got an empty list");
  }
}

}  // namespace

ControllerSpec read_controller(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx,
                               std::vector<std::string>& names) {
  ControllerSpec c;
  c.src = at;
  MapReader m(r, n, at, ctx, {&kControllerKeys, &kStateFeedbackKeys});
  if (!m.valid()) return c;
  if (const auto name = m.ref("name", "a controller name")) {
    c.name = *name;
    if (std::find(names.begin(), names.end(), *name) != names.end())
      r.error(m.value_loc("name"), m.label("name") + ": '" + *name + "' names another controller already");
    names.push_back(*name);
  }
  if (const auto type = m.choice_among("type", {"pid", "state_feedback"}, false)) c.type = *type;
  const KeyTable& mine = c.type == "state_feedback" ? kStateFeedbackKeys : kControllerKeys;
  m.prefer(mine);
  // A key of the other law is an error, so that no setting is silently ignored.
  for (const auto& k : m.keys())
    if (!mine.find(k)) m.not_allowed(k, "for a " + c.type + " controller");
  if (c.type == "state_feedback") {
    read_state_feedback(r, m, c);
    read_limits_and_period(r, m, c);
    if (m.has("sensor")) read_state_sensor(r, m, c);
    return c;
  }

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
  if (m.has("limits")) read_limits(r, m, c);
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
