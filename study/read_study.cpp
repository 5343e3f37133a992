// study/read_study.cpp — the study file (docs/studies.md): its keys checked as the model file's are
// (model/yaml_reader.hpp), the designs generated, the parameters checked against the base project's.
#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "common/csv_row.hpp"
#include "common/regular_file.hpp"
#include "model/number_at_path.hpp"
#include "model/read_spec_yaml.hpp"
#include "model/yaml_reader.hpp"
#include "study/make_designs.hpp"
#include "study/study_keys.hpp"
#include "study/study_spec.hpp"
#include "tagging/parameters.hpp"

namespace rf::study {

namespace fs = std::filesystem;
using model::KeyTable;
using model::kPositive;
using model::Range;
using model::detail::join;
using model::detail::MapReader;
using model::detail::Reader;

namespace {

/// More designs than this is a mistake in the file (a grid of too many values), not a study.
constexpr size_t kMaxDesigns = 100000;

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

/// What the designs may vary: a project's `parameters:` by name, or any number of a model file by its path.
struct BaseValues {
  std::vector<std::string> names;   // a project's parameters
  std::optional<YAML::Node> model;  // a model file, as parsed
};

/// Reads the base: a project (its `parameters:` kept in `node`) or a model file (a map with `beams` or
/// `rigid_bodies` and none of a project's sections). nullopt (reported) when it is neither.
std::optional<BaseValues> base_values(Reader& r, const std::string& base, const SourceLoc& at, YAML::Node& node) {
  if (const std::string problem = regular_file_problem(base); !problem.empty()) {
    r.error(at, "base: cannot read '" + base + "': " + problem);
    return std::nullopt;
  }
  std::ifstream in(base, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  DiagnosticSink base_sink;
  const std::optional<YAML::Node> root = model::parse_yaml_document(text.str(), base, base_sink, "base file");
  if (!root || !root->IsMap()) {
    r.error(at, "base: '" + base + "' is not a readable project or model file" +
                    (base_sink.has_errors() ? ": " + base_sink.errors().front().message : std::string()));
    return std::nullopt;
  }
  const bool project = (*root)["parameters"] || (*root)["geometry"] || (*root)["parts"];
  if (!project && ((*root)["beams"] || (*root)["rigid_bodies"])) return BaseValues{{}, *root};
  const YAML::Node params = (*root)["parameters"];
  if (!params || !params.IsMap() || params.size() == 0) {
    r.error(at, "base: '" + base +
                    "' has no parameters section, so no design can differ from another; a study "
                    "varies a project's `parameters:`, or a model file's values by path (docs/studies.md)");
    return std::nullopt;
  }
  BaseValues values;
  for (const auto& kv : params) values.names.push_back(kv.first.as<std::string>());
  node = YAML::Clone(params);
  return values;
}

/// Reports `name` when the base does not have it: a project's parameter (the closest name suggested), or a
/// number of a model file by path (model/number_at_path.hpp).
bool check_parameter(Reader& r, const SourceLoc& at, const std::string& ctx, const std::string& name,
                     const BaseValues& base) {
  if (base.model) {
    const std::string problem = model::number_path_problem(*base.model, name);
    if (!problem.empty()) r.error(at, ctx + ": '" + name + "' is not a number of the base model: " + problem);
    return problem.empty();
  }
  const std::vector<std::string>& known = base.names;
  if (std::find(known.begin(), known.end(), name) != known.end()) return true;
  const std::string guess = closest_match(name, known);
  r.error(at, ctx + ": '" + name + "' is not a parameter of the base project" +
                  (guess.empty() ? "" : " (did you mean '" + guess + "'?)") + "; its parameters: " + join(known));
  return false;
}

/// One grid axis: a list of numbers or {from, to, count, log}.
std::optional<std::vector<double>> read_axis(Reader& r, const YAML::Node& n, const SourceLoc& at,
                                             const std::string& label) {
  if (n.IsSequence()) {
    if (n.size() == 0) {
      r.error(at, label + ": an empty list of values");
      return std::nullopt;
    }
    std::vector<double> values;
    bool ok = true;
    for (size_t i = 0; i < n.size(); ++i) {
      const auto v = model::detail::read_number(r, n[i], r.value_loc(n[i], at), label + "[" + std::to_string(i) + "]");
      if (v)
        values.push_back(*v);
      else
        ok = false;
    }
    if (!ok) return std::nullopt;
    for (size_t i = 1; i < values.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        if (values[i] == values[j]) {
          r.error(r.value_loc(n[i], at), label + ": the value " + model::detail::fmt(values[i]) + " is listed twice");
          return std::nullopt;
        }
    return values;
  }
  MapReader m(r, n, at, label, kRangeKeys);
  if (!m.valid()) return std::nullopt;
  const auto from = m.number("from"), to = m.number("to");
  const auto count = m.integer("count");
  const bool log = m.boolean_or_default("log");
  if (!from || !to || !count) return std::nullopt;
  if (*from > *to) {
    r.error(m.value_loc("from"),
            label + ": from (" + model::detail::fmt(*from) + ") is greater than to (" + model::detail::fmt(*to) + ")");
    return std::nullopt;
  }
  if (log && *from <= 0.0) {
    r.error(m.value_loc("from"), label + ": a log range needs from > 0");
    return std::nullopt;
  }
  if (*count > 1 && *from == *to) {
    r.error(m.value_loc("count"), label + ": " + std::to_string(*count) + " values from " + model::detail::fmt(*from) +
                                      " to the same value are one design");
    return std::nullopt;
  }
  return evenly_spaced(*from, *to, *count, log);
}

void read_grid(Reader& r, const YAML::Node& n, const SourceLoc& at, const BaseValues& known, StudySpec& s) {
  MapReader m(r, n, at, "designs: grid", std::vector<const KeyTable*>{});
  if (!m.valid()) return;
  std::vector<std::vector<double>> axes;
  bool ok = true;
  for (const std::string& name : m.keys()) {
    const std::string label = "designs: grid: " + name;
    if (!check_parameter(r, m.key_loc(name), "designs: grid", name, known)) ok = false;
    const auto axis = read_axis(r, m.value(name), m.value_loc(name), label);
    if (!axis) {
      ok = false;
      continue;
    }
    s.parameters.push_back(name);
    axes.push_back(*axis);
  }
  if (!ok) return;
  if (axes.empty()) {
    r.error(at, "designs: grid: no parameters; give each varied parameter its values");
    return;
  }
  double total = 1.0;
  for (const auto& a : axes) total *= static_cast<double>(a.size());
  if (total > static_cast<double>(kMaxDesigns)) {
    r.error(at, "designs: grid: " + model::detail::fmt(total) + " designs, more than " + std::to_string(kMaxDesigns) +
                    "; use a sample for a space this large");
    return;
  }
  for (const auto& values : grid_product(axes)) s.designs.push_back({"", values, at});
}

/// `table:` given inline: a list of maps naming the same parameters.
void read_inline_table(Reader& r, const YAML::Node& n, const SourceLoc& at, const BaseValues& known, StudySpec& s) {
  if (n.size() == 0) {
    r.error(at, "designs: table: an empty list: no designs");
    return;
  }
  bool ok = true;
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string ctx = "designs: table[" + std::to_string(i) + "]";
    const SourceLoc row_at = r.value_loc(n[i], at);
    MapReader m(r, n[i], row_at, ctx, std::vector<const KeyTable*>{});
    if (!m.valid()) {
      ok = false;
      continue;
    }
    if (i == 0) {
      for (const std::string& name : m.keys()) {
        if (!check_parameter(r, m.key_loc(name), ctx, name, known)) ok = false;
        s.parameters.push_back(name);
      }
    } else {
      std::vector<std::string> names = m.keys(), first = s.parameters;
      std::sort(names.begin(), names.end());
      std::sort(first.begin(), first.end());
      if (names != first) {
        r.error(row_at, ctx + ": names " + join(m.keys()) + "; every row names the first row's parameters (" +
                            join(s.parameters) + ")");
        ok = false;
        continue;
      }
    }
    Design d{"", {}, row_at};
    for (const std::string& name : s.parameters) {
      const auto v = model::detail::read_number(r, m.value(name), m.value_loc(name), ctx + ": " + name);
      if (!v) ok = false;
      d.values.push_back(v.value_or(0.0));
    }
    s.designs.push_back(d);
  }
  if (!ok) s.designs.clear();
}

/// `table: FILE.csv`: a header of parameter names (and optionally `design`), one design per row.
void read_csv_table(Reader& r, const std::string& path, const SourceLoc& at, const BaseValues& known, StudySpec& s) {
  if (const std::string problem = regular_file_problem(path); !problem.empty()) {
    r.error(at, "designs: table: cannot read '" + path + "': " + problem);
    return;
  }
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  int id_column = -1;
  int line_no = 0;
  bool ok = true;
  const auto split = [](const std::string& text) {  // a hand-written table: spaces around a cell are not in it
    std::vector<std::string> cells = split_csv_row(text);
    for (std::string& cell : cells) {
      cell.erase(0, cell.find_first_not_of(" \t"));
      cell.erase(cell.find_last_not_of(" \t") + 1);
    }
    return cells;
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> cells = split(line);
    const SourceLoc here{path, line_no, 1};
    if (header.empty()) {
      header = cells;
      for (size_t c = 0; c < header.size(); ++c) {
        if (header[c] == "design") {
          id_column = static_cast<int>(c);
          continue;
        }
        if (!check_parameter(r, SourceLoc{path, line_no, 1}, "header", header[c], known)) ok = false;
        s.parameters.push_back(header[c]);
      }
      if (!ok) return;
      continue;
    }
    if (cells.size() != header.size()) {
      r.error(here, std::to_string(cells.size()) + " cells; the header has " + std::to_string(header.size()));
      ok = false;
      continue;
    }
    Design d{"", {}, here};
    for (size_t c = 0; c < cells.size(); ++c) {
      if (static_cast<int>(c) == id_column) {
        d.id = cells[c];
        continue;
      }
      double v = 0.0;
      if (model::detail::parse_number(cells[c], v) != model::detail::NumberKind::Finite) {
        r.error(here, header[c] + ": expected a finite number, got '" + cells[c] + "'");
        ok = false;
      }
      d.values.push_back(v);
    }
    s.designs.push_back(d);
  }
  if (header.empty())
    r.error(SourceLoc{path}, "designs: table: the file is empty; expected a header of parameter names");
  else if (s.designs.empty() && ok)
    r.error(SourceLoc{path}, "designs: table: a header and no rows: no designs");
  if (!ok) s.designs.clear();
}

void read_sample(Reader& r, const YAML::Node& n, const SourceLoc& at, const BaseValues& known, StudySpec& s) {
  MapReader m(r, n, at, "designs: sample", kSampleKeys);
  if (!m.valid()) return;
  const auto method = m.choice("method");
  const auto count = m.integer("count");
  const int seed = m.integer_or_default("seed");
  if (!m.require("parameters")) return;
  MapReader pm(r, m.value("parameters"), m.value_loc("parameters"), "designs: sample: parameters",
               std::vector<const KeyTable*>{});
  if (!pm.valid() || !method || !count) return;
  std::vector<SampleBounds> bounds;
  bool ok = true;
  for (const std::string& name : pm.keys()) {
    const std::string label = "designs: sample: parameters: " + name;
    if (!check_parameter(r, pm.key_loc(name), "designs: sample: parameters", name, known)) ok = false;
    MapReader b(r, pm.value(name), pm.value_loc(name), label, kBoundsKeys);
    if (!b.valid()) {
      ok = false;
      continue;
    }
    const auto lo = b.number("min"), hi = b.number("max");
    const bool log = b.boolean_or_default("log");
    if (!lo || !hi) {
      ok = false;
      continue;
    }
    if (*lo >= *hi) {
      r.error(b.value_loc("min"), label + ": min (" + model::detail::fmt(*lo) + ") must be less than max (" +
                                      model::detail::fmt(*hi) + ")");
      ok = false;
    } else if (log && *lo <= 0.0) {
      r.error(b.value_loc("min"), label + ": a log range needs min > 0");
      ok = false;
    }
    s.parameters.push_back(name);
    bounds.push_back({*lo, *hi, log});
  }
  if (!ok) return;
  if (bounds.empty()) {
    r.error(pm.loc(), "designs: sample: parameters: none; give each varied parameter its min and max");
    return;
  }
  if (static_cast<size_t>(*count) > kMaxDesigns) {
    r.error(m.value_loc("count"),
            "designs: sample: count " + std::to_string(*count) + " is more than " + std::to_string(kMaxDesigns));
    return;
  }
  const auto values = *method == "latin_hypercube" ? latin_hypercube(bounds, *count, static_cast<uint64_t>(seed))
                                                   : random_sample(bounds, *count, static_cast<uint64_t>(seed));
  for (const auto& v : values) s.designs.push_back({"", v, at});
}

void read_designs(Reader& r, const YAML::Node& n, const SourceLoc& at, const BaseValues& known, const fs::path& folder,
                  StudySpec& s) {
  MapReader m(r, n, at, "designs", kDesignsKeys);
  if (!m.valid()) return;
  const std::vector<std::string> forms = m.keys();
  if (forms.size() != 1) {
    r.error(at, forms.empty() ? "designs: give one of grid, table or sample"
                              : "designs: " + join(forms) + " together; give one of grid, table or sample");
    return;
  }
  s.designs_kind = forms.front();
  const YAML::Node v = m.value(s.designs_kind);
  const SourceLoc vat = m.value_loc(s.designs_kind);
  if (s.designs_kind == "grid") read_grid(r, v, vat, known, s);
  if (s.designs_kind == "sample") read_sample(r, v, vat, known, s);
  if (s.designs_kind == "table") {
    if (v.IsSequence())
      read_inline_table(r, v, vat, known, s);
    else if (model::detail::is_string_scalar(v))
      read_csv_table(r, (folder / v.Scalar()).lexically_normal().string(), vat, known, s);
    else
      r.error(vat,
              "designs: table: expected a list of designs or a CSV file's name, got " + model::detail::describe(v));
  }
}

/// Ids, then no two designs alike (same id, or same values).
void name_designs(Reader& r, StudySpec& s) {
  const size_t width = std::max<size_t>(3, std::to_string(s.designs.size()).size());
  std::map<std::string, size_t> ids;
  std::map<std::vector<double>, size_t> seen;
  for (size_t i = 0; i < s.designs.size(); ++i) {
    Design& d = s.designs[i];
    if (d.id.empty()) {
      const std::string number = std::to_string(i + 1);
      d.id = "d" + std::string(width - number.size(), '0') + number;
    }
    if (!model::detail::is_name_text(d.id) || d.id.find('/') != std::string::npos || d.id == "." || d.id == "..") {
      r.error(d.src, "design id '" + d.id + "' is not usable as a folder name (one word, no '/')");
      continue;
    }
    if (const auto [it, fresh] = ids.emplace(d.id, i); !fresh)
      r.error(d.src, "design id '" + d.id + "' is given twice (rows " + std::to_string(it->second + 1) + " and " +
                         std::to_string(i + 1) + ")");
    if (const auto [it, fresh] = seen.emplace(d.values, i); !fresh)
      r.error(d.src, "design " + d.id + " has the same values as design " + s.designs[it->second].id +
                         "; a design is run once");
  }
}

const std::map<std::string, std::vector<std::string>>& quantities_by_item() {
  static const std::map<std::string, std::vector<std::string>> q{
      {"point",
       {"x", "y", "z", "ux", "uy", "uz", "displacement", "rotation_angle", "vx", "vy", "vz", "speed", "ax", "ay", "az",
        "acceleration"}},
      {"beam",
       {"axial_strain", "shear_strain_y", "shear_strain_z", "twist", "curvature_y", "curvature_z", "N", "V_y", "V_z",
        "T", "M_y", "M_z", "fibre_strain_max", "fibre_strain_min", "fibre_stress_max", "fibre_stress_min"}},
      {"reaction", {"Fx", "Fy", "Fz", "Mx", "My", "Mz", "force", "moment"}},
      {"joint", {"q", "q_dot", "q_ddot", "drive_force", "fx", "fy", "fz", "mx", "my", "mz", "force", "moment"}},
      {"mode",
       {"frequency",
        "angular_frequency",
        "growth_rate",
        "eigenvalue",
        "damping_ratio",
        "damped_frequency",
        "damped_angular_frequency",
        "natural_angular_frequency",
        "modal_mass",
        "modal_inertia",
        "participation_x",
        "participation_y",
        "participation_z",
        "participation_rx",
        "participation_ry",
        "participation_rz",
        "effective_mass_x",
        "effective_mass_y",
        "effective_mass_z",
        "effective_mass_rx",
        "effective_mass_ry",
        "effective_mass_rz"}},
      {"", {"converged", "load_factor", "steps", "newton_iterations", "rejected_steps", "energy_error"}},
  };
  return q;
}

/// An expression checked against the names it may use; every name is set to 1 (the check is of syntax and names).
bool check_expression(Reader& r, const SourceLoc& at, const std::string& label, const std::string& expression,
                      const std::vector<std::string>& names) {
  mu::Parser p;
  std::vector<double> values(names.size(), 1.0);
  try {
    p.DefineNameChars(kExpressionNameChars);
    for (size_t i = 0; i < names.size(); ++i)
      if (is_expression_name(names[i])) p.DefineVar(names[i], &values[i]);
    p.SetExpr(expression);
    p.Eval();
  } catch (const mu::Parser::exception_type& e) {
    std::string message = e.GetMsg();
    const std::string token = e.GetToken();
    if (e.GetCode() == mu::ecUNASSIGNABLE_TOKEN && !token.empty()) {
      const std::string guess = closest_match(token, names);
      message = "unknown name '" + token + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                "; it may use the criteria above it and the parameters: " + join(names);
    }
    r.error(at, label + ": " + message);
    return false;
  }
  return true;
}

void read_criteria(Reader& r, const YAML::Node& n, const SourceLoc& at, StudySpec& s) {
  if (!n.IsSequence()) {
    r.error(at, "criteria: expected a list of criteria, got " + model::detail::describe(n));
    return;
  }
  std::vector<std::string> names;  // earlier criteria, then the parameters
  for (size_t i = 0; i < n.size(); ++i) {
    const SourceLoc cat = r.value_loc(n[i], at);
    MapReader m(r, n[i], cat, "criteria[" + std::to_string(i) + "]", kCriterionKeys);
    if (!m.valid()) continue;
    Criterion c;
    c.src = cat;
    c.name = m.string("name").value_or("");
    const std::string ctx = "criteria[" + std::to_string(i) + "]" + (c.name.empty() ? "" : " '" + c.name + "'");
    if (!c.name.empty() && !is_identifier(c.name)) {
      r.error(m.value_loc("name"), ctx +
                                       ": name: letters, digits and '_', not starting with a digit (it becomes a "
                                       "column and a variable of later expressions)");
      c.name.clear();
    }
    const bool reserved =
        std::find(s.base_parameters.begin(), s.base_parameters.end(), c.name) != s.base_parameters.end() ||
        c.name == "design" || c.name == "status" || c.name == "passed" || c.name == "message" ||
        c.name == "wall_seconds" || c.name == "model_hash";
    if (!c.name.empty() && reserved)
      r.error(m.value_loc("name"), ctx + ": name: '" + c.name + "' is a parameter or a column of results.csv");
    for (const Criterion& other : s.criteria)
      if (!c.name.empty() && other.name == c.name)
        r.error(m.value_loc("name"), ctx + ": a second criterion '" + c.name + "'");
    c.min = m.number("min");
    c.max = m.number("max");
    if (c.min && c.max && *c.min > *c.max)
      r.error(m.value_loc("min"), ctx + ": min (" + model::detail::fmt(*c.min) + ") is greater than max (" +
                                      model::detail::fmt(*c.max) + "): no value passes");
    std::vector<std::string> items;
    for (const char* k : {"point", "beam", "reaction", "joint", "mode"})
      if (m.has(k)) items.push_back(k);
    const bool has_expression = m.has("expression");
    if (has_expression) {
      for (const char* k : {"point", "beam", "reaction", "joint", "mode", "element", "quantity", "of"})
        if (m.has(k)) m.not_allowed(k, "with an expression (an expression combines the criteria above it)");
      c.expression = m.string("expression").value_or("");
      std::vector<std::string> known = names;
      known.insert(known.end(), s.base_parameters.begin(), s.base_parameters.end());
      if (!c.expression.empty())
        check_expression(r, m.value_loc("expression"), ctx + ": expression", c.expression, known);
    } else if (!m.has("quantity")) {
      r.error(cat, ctx + ": give a quantity (with point, beam, reaction, joint or mode) or an expression");
    } else if (items.size() > 1) {
      r.error(m.key_loc(items[1]), ctx + ": " + join(items) + " together; a measure reads one item");
    } else {
      Measure me;
      const std::string item = items.empty() ? "" : items.front();
      if (item == "point") me.item = Measure::Item::Point;
      if (item == "beam") me.item = Measure::Item::Beam;
      if (item == "reaction") me.item = Measure::Item::Reaction;
      if (item == "joint") me.item = Measure::Item::Joint;
      if (item == "mode") {
        me.item = Measure::Item::Mode;
        if (const auto k = m.integer("mode")) me.name = std::to_string(*k);
      } else if (!item.empty()) {
        me.name = m.string(item).value_or("");
      }
      if (m.has("element")) {
        if (item != "beam") m.not_allowed("element", "without a beam");
        me.element = m.integer("element");
      }
      me.quantity = m.string("quantity").value_or("");
      const auto& valid = quantities_by_item().at(item);
      if (!me.quantity.empty() && std::find(valid.begin(), valid.end(), me.quantity) == valid.end()) {
        std::string guess = closest_match(me.quantity, valid);
        for (const std::string& q : valid)  // "rotation" for "rotation_angle": too far for an edit distance
          if (guess.empty() && q.rfind(me.quantity, 0) == 0) guess = q;
        r.error(m.value_loc("quantity"),
                ctx + ": quantity: unknown " + (item.empty() ? "quantity" : "quantity of a " + item) + " '" +
                    me.quantity + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") + "; known: " +
                    join(valid) + (item.empty() ? " (a point, beam, reaction, joint or mode has more)" : ""));
      }
      if (const auto of = m.choice("of", true)) me.of = *of;
      c.measure = me;
    }
    if (!c.name.empty()) names.push_back(c.name);
    s.criteria.push_back(c);
  }
}

StudySpec read_root(Reader& r, const YAML::Node& root, const std::string& name) {
  StudySpec s;
  s.file = name;
  MapReader m(r, root, SourceLoc{name, 1, 1}, "", kStudyKeys);
  if (!m.valid()) return s;
  s.title = m.string("title").value_or("");
  if (const auto t = m.number("timeout")) s.timeout_seconds = *t;
  const fs::path folder = fs::absolute(fs::path(name)).parent_path();
  std::optional<BaseValues> known;
  if (const auto base = m.string("base")) {
    s.base = (folder / *base).lexically_normal().string();
    known = base_values(r, s.base, m.value_loc("base"), s.base_parameters_node);
  }
  if (!known) return s;  // nothing else can be checked against the base
  s.base_is_model = known->model.has_value();
  s.base_parameters = known->names;
  if (m.has("set")) {
    MapReader set(r, m.value("set"), m.value_loc("set"), "set", std::vector<const KeyTable*>{});
    if (set.valid())
      for (const std::string& p : set.keys()) {
        const auto v = model::detail::read_number(r, set.value(p), set.value_loc(p), "set: " + p);
        if (check_parameter(r, set.key_loc(p), "set", p, *known) && v) s.fixed.emplace_back(p, *v);
      }
  }
  if (m.require("designs")) read_designs(r, m.value("designs"), m.value_loc("designs"), *known, folder, s);
  for (const auto& f : s.fixed)
    if (std::find(s.parameters.begin(), s.parameters.end(), f.first) != s.parameters.end())
      r.error(m.value_loc("set"), "set: '" + f.first + "' is also varied by the designs; give it in one place");
  name_designs(r, s);
  if (s.base_is_model) {  // what a model file's designs give: the values set and varied by path
    for (const auto& f : s.fixed) s.base_parameters.push_back(f.first);
    s.base_parameters.insert(s.base_parameters.end(), s.parameters.begin(), s.parameters.end());
  }
  if (m.has("criteria")) read_criteria(r, m.value("criteria"), m.value_loc("criteria"), s);
  return s;
}

}  // namespace

StudySpec read_study_text(const std::string& yaml, const std::string& name, DiagnosticSink& sink) {
  Reader r{name, sink};
  const std::optional<YAML::Node> root = model::parse_yaml_document(yaml, name, sink, "study file");
  if (!root) return StudySpec{};
  try {
    return read_root(r, *root, name);
  } catch (const std::exception& e) {  // a yaml-cpp surprise must not escape as a crash
    r.error(SourceLoc{name}, std::string("internal error while reading the study: ") + e.what());
    return StudySpec{};
  }
}

StudySpec read_study(const std::string& path, DiagnosticSink& sink) {
  if (const std::string problem = regular_file_problem(path); !problem.empty()) {
    sink.error(SourceLoc{path}, "cannot read the study file: " + problem);
    return StudySpec{};
  }
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return read_study_text(text.str(), path, sink);
}

std::map<std::string, double> design_parameters(const StudySpec& s, const Design& design, std::string& error) {
  std::map<std::string, double> overrides(s.fixed.begin(), s.fixed.end());
  for (size_t k = 0; k < s.parameters.size(); ++k) overrides[s.parameters[k]] = design.values.at(k);
  if (s.base_is_model) return overrides;  // values by path: nothing follows from them
  YAML::Node root;
  root["parameters"] = YAML::Clone(s.base_parameters_node);
  DiagnosticSink sink;
  std::map<std::string, double> values = tagging::substitute_parameters(root, s.base, overrides, sink);
  if (sink.has_errors()) {
    error = sink.errors().front().format();
    return {};
  }
  return values;
}

bool is_expression_name(const std::string& name) {
  return !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') &&
         name.find_first_not_of(kExpressionNameChars) == std::string::npos;
}

bool is_study_file(const std::string& path) {
  if (!regular_file_problem(path).empty()) return false;  // a FIFO would block here; the reader names it
  try {
    const YAML::Node root = YAML::LoadFile(path);
    return root.IsMap() && root["designs"] && root["base"];
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace rf::study
