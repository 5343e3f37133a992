// model/read_time_profile.cpp — a time history: `profile:` of a load, `motion:` or `force:` of a joint
// (dynamics; statics uses its final value times the load factor).
//   {type: constant, value}                                   (value 1 for a load profile)
//   {type: ramp | smooth | bang_bang | trapezoid | polynomial, start, end, from, to,
//    accel_fraction (trapezoid), order: 3 | 5 | 7 (polynomial)}
//   {type: sine, frequency, phase, amplitude, offset}
//   {type: spline | table, points: [[t, value], ...] or file: CSV, ends: rest | natural (spline),
//    interpolation: linear | cubic (table)}
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/regular_file.hpp"
#include "model/model_keys.hpp"
#include "model/read_items.hpp"

namespace rf::model::detail {

namespace {

using K = solver::TimeProfile::Kind;

// Knots (t, value) of a `table` or `spline` profile from a CSV file: two columns, an optional header
// line, '#' comments; every problem names the file and line.
bool read_profile_csv(Reader& r, const std::string& path, const SourceLoc& at, const std::string& label,
                      solver::TimeProfile& p) {
  std::filesystem::path file(path);
  if (file.is_relative() && !r.file.empty()) file = std::filesystem::path(r.file).parent_path() / file;
  if (const std::string problem = regular_file_problem(file); !problem.empty()) {
    r.error(at, label + ": cannot read the table '" + file.string() + "': " + problem);
    return false;
  }
  std::ifstream in(file);
  if (!in) {
    r.error(at, label + ": cannot open the table '" + file.string() + "'");
    return false;
  }
  std::string line;
  int line_no = 0;
  bool ok = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::replace(line.begin(), line.end(), ';', ',');
    if (line.find_first_not_of(" \t\r,") == std::string::npos) continue;
    std::vector<std::string> cells;
    std::stringstream cs(line);
    for (std::string cell; std::getline(cs, cell, ',');) {
      const size_t b = cell.find_first_not_of(" \t\r"), e = cell.find_last_not_of(" \t\r");
      cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    const SourceLoc here{file.string(), line_no, 1};
    double t = 0.0, v = 0.0;
    const bool numeric = cells.size() >= 2 && parse_number(cells[0], t) == NumberKind::Finite &&
                         parse_number(cells[1], v) == NumberKind::Finite;
    if (!numeric) {
      if (p.knot_t.empty() && line_no == 1) continue;  // a header line
      r.error(here, "expected two finite numbers 'time, value' (used by " + label + ")");
      ok = false;
      continue;
    }
    if (cells.size() > 2) {
      r.error(here, "expected two columns 'time, value', got " + std::to_string(cells.size()) + " (used by " + label + ")");
      ok = false;
      continue;
    }
    if (!p.knot_t.empty() && t <= p.knot_t.back()) {
      r.error(here, "time " + fmt(t) + " s is not after the previous row's " + fmt(p.knot_t.back()) +
                        " s: a profile table must be strictly increasing in time (used by " + label + ")");
      ok = false;
      continue;
    }
    p.knot_t.push_back(t);
    p.knot_value.push_back(v);
  }
  if (ok && p.knot_t.size() < 2) {
    r.error(at, label + ": the table '" + file.string() + "' has " + std::to_string(p.knot_t.size()) +
                    " rows; a profile needs at least 2");
    ok = false;
  }
  return ok;
}

// `points: [[t, value], ...]`, strictly increasing in time. Returns false when the list itself is unusable
// (not a list of at least 2); `ok` turns false on a bad point.
bool read_profile_points(Reader& r, MapReader& m, solver::TimeProfile& p, bool& ok) {
  const YAML::Node pts = m.value("points");
  if (!pts.IsSequence() || pts.size() < 2) {
    r.error(m.value_loc("points"), m.label("points") + ": expected a list of at least 2 [time, value] pairs, got " +
                                       describe(pts));
    return false;
  }
  for (size_t i = 0; i < pts.size(); ++i) {
    const YAML::Node pt = pts[i];
    const std::string lab = m.label("points") + "[" + std::to_string(i) + "]";
    const auto tv = read_numbers(r, pt, r.value_loc(pt, m.value_loc("points")), lab, 2, kAnyNumber);
    if (!tv) {
      ok = false;
      continue;
    }
    if (!p.knot_t.empty() && (*tv)[0] <= p.knot_t.back()) {
      r.error(r.value_loc(pt, m.value_loc("points")),
              lab + ": time " + fmt((*tv)[0]) + " s is not after the previous point's " + fmt(p.knot_t.back()) +
                  " s: profile points must be strictly increasing in time");
      ok = false;
      continue;
    }
    p.knot_t.push_back((*tv)[0]);
    p.knot_value.push_back((*tv)[1]);
  }
  return true;
}

// The knots of a spline or table (`points` or `file`), then its end conditions. Returns false when the
// profile is unusable at once; `ok` turns false on any other problem.
bool read_knots(Reader& r, MapReader& m, const SourceLoc& at, solver::TimeProfile& p, bool& ok,
                std::string& table_file) {
  if (m.has("points") == m.has("file")) {
    r.error(at, m.prefix() + "give the knots either as 'points: [[t, value], ...]' or as 'file: table.csv'");
    return false;
  }
  if (m.has("file")) {
    if (const auto path = m.string("file", true)) {
      table_file = *path;
      ok = read_profile_csv(r, *path, m.value_loc("file"), m.label("file"), p) && ok;
    }
  } else if (!read_profile_points(r, m, p, ok)) {
    return false;
  }
  if (ok && !p.knot_t.empty() && p.knot_t.front() < 0.0) {
    r.error(at, m.prefix() + "the first knot is at " + fmt(p.knot_t.front()) + " s; times start at 0");
    ok = false;
  }
  const auto ends = p.kind == K::Spline ? m.choice("ends") : std::nullopt;
  const auto interp = p.kind == K::Table ? m.choice("interpolation") : std::nullopt;
  if (interp && *interp == "cubic") p.kind = K::Spline;
  if (ok && p.kind == K::Spline) solver::make_spline(p, ends ? *ends == "rest" : !interp);
  return true;
}

// A window kind's start, end, from and to.
void read_window(Reader& r, MapReader& m, solver::TimeProfile& p, bool& ok) {
  p.start = m.number_or_default("start");
  p.end = m.number("end", true).value_or(p.start + 1.0);
  if (m.has("end") && p.end <= p.start) {
    r.error(m.value_loc("end"), m.label("end") + " must be after start (" + fmt(p.start) + " s)");
    ok = false;
  }
  p.from = m.number_or_default("from");
  p.to = m.number_or_default("to");
}

}  // namespace

std::optional<solver::TimeProfile> read_time_profile(Reader& r, const YAML::Node& n, const SourceLoc& at,
                                                     const std::string& ctx, std::string& table_file) {
  MapReader m(r, n, at, ctx, kTimeProfileKeys);
  if (!m.valid()) return std::nullopt;
  static const std::vector<std::pair<std::string, K>> kKinds = {
      {"constant", K::Constant},   {"ramp", K::Ramp},         {"smooth", K::Smooth},
      {"sine", K::Sine},           {"bang_bang", K::BangBang}, {"trapezoid", K::Trapezoid},
      {"polynomial", K::Polynomial}, {"spline", K::Spline},   {"table", K::Table}};
  const auto type = m.choice("type");
  if (!type) return std::nullopt;
  solver::TimeProfile p;
  for (const auto& k : kKinds)
    if (k.first == *type) p.kind = k.second;
  const bool window = p.kind == K::Ramp || p.kind == K::Smooth || p.kind == K::BangBang || p.kind == K::Trapezoid ||
                      p.kind == K::Polynomial;
  const bool knots = p.kind == K::Spline || p.kind == K::Table;
  const std::string for_type = "for a " + *type + " profile";
  auto only_for = [&](const std::vector<std::string>& keys, bool allowed) {
    for (const auto& key : keys)
      if (!allowed && m.has(key)) m.not_allowed(key, for_type);
  };
  only_for({"value"}, p.kind == K::Constant);
  only_for({"start", "end", "from", "to"}, window);
  only_for({"frequency", "phase", "amplitude", "offset"}, p.kind == K::Sine);
  only_for({"accel_fraction"}, p.kind == K::Trapezoid);
  only_for({"order"}, p.kind == K::Polynomial);
  only_for({"points", "file"}, knots);
  only_for({"ends"}, p.kind == K::Spline);
  only_for({"interpolation"}, p.kind == K::Table);
  bool ok = true;
  if (p.kind == K::Constant) p.to = m.number_or_default("value");
  if (window) read_window(r, m, p, ok);
  if (p.kind == K::Trapezoid) {
    Range above_zero = m.range("accel_fraction");  // the upper end has its own message
    above_zero.hi = kInf;
    p.accel_fraction = m.number_within("accel_fraction", above_zero)
                           .value_or(std::get<double>(m.key("accel_fraction").fallback));
    if (!m.range("accel_fraction").contains(p.accel_fraction)) {
      r.error(m.value_loc("accel_fraction"), m.label("accel_fraction") +
                                                 " must be at most 0.5 (acceleration and deceleration fill the window)");
      ok = false;
    }
  }
  if (p.kind == K::Polynomial) {
    const Key& order = m.key("order");  // >= 1 first, then one of its choices, each with its own message
    p.order = m.integer_within("order", kAtLeastOne).value_or(std::get<int>(order.fallback));
    if (std::find(order.choices.begin(), order.choices.end(), std::to_string(p.order)) == order.choices.end()) {
      r.error(m.value_loc("order"), m.label("order") + " must be 3, 5 or 7 (smoothsteps continuous in the "
                                                       "first, second or third derivative)");
      ok = false;
    }
  }
  if (p.kind == K::Sine) {
    p.frequency = m.number("frequency", true).value_or(1.0);
    p.phase = m.number_or_default("phase");
    p.amplitude = m.number_or_default("amplitude");
    p.offset = m.number_or_default("offset");
  }
  if (knots && !read_knots(r, m, at, p, ok, table_file)) return std::nullopt;
  if (!ok) return std::nullopt;
  return p;
}

}  // namespace rf::model::detail
