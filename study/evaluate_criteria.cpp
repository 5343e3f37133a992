// study/evaluate_criteria.cpp — measures read from a run's files, one pass over each table and only the rows
// of the item measured (a long dynamic run's tables are read once, never held whole), then the expressions.
#include "study/evaluate_criteria.hpp"

#include <muParser.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "common/csv_row.hpp"
#include "common/format_number.hpp"

namespace rf::study {

namespace fs = std::filesystem;

namespace {

double cell_number(const std::string& text) {
  if (text.empty()) return std::numeric_limits<double>::quiet_NaN();
  try {
    return std::stod(text);
  } catch (const std::exception&) {
    return std::numeric_limits<double>::quiet_NaN();  // "nan", "inf" and such are read by stod; this is junk
  }
}

/// Running reductions of one measured value over the rows of a table.
struct Reduction {
  bool any = false;
  double max = -std::numeric_limits<double>::infinity(), min = std::numeric_limits<double>::infinity();
  double max_abs_signed = 0.0;  // the value of largest magnitude, with its sign
  long last_step = -1;
  double final_value = 0.0;  // of the last step; over several rows of it, the one of largest magnitude
  bool any_nan = false;

  void add(long step, double v) {
    if (std::isnan(v)) {
      any_nan = true;
      return;
    }
    if (!any || std::abs(v) > std::abs(max_abs_signed)) max_abs_signed = v;
    any = true;
    max = std::max(max, v);
    min = std::min(min, v);
    if (step > last_step) {
      last_step = step;
      final_value = v;
    } else if (step == last_step && std::abs(v) > std::abs(final_value)) {
      final_value = v;
    }
  }
  double get(const std::string& of) const {
    if (of == "final") return final_value;
    if (of == "max") return max;
    if (of == "min") return min;
    return std::abs(max_abs_signed);
  }
};

/// How a quantity is computed from a row: one column, or the norm of several.
struct RowQuantity {
  std::vector<std::string> columns;
  bool norm = false;
  bool rotation_angle = false;  // the angle of q q0^-1 from the columns qw, qx, qy, qz
};

RowQuantity row_quantity(Measure::Item item, const std::string& q) {
  if (q == "displacement") return {{"ux", "uy", "uz"}, true};
  if (q == "speed") return {{"vx", "vy", "vz"}, true};
  if (q == "acceleration") return {{"ax", "ay", "az"}, true};
  if (q == "rotation_angle") return {{"qw", "qx", "qy", "qz"}, false, true};
  if (q == "force")
    return item == Measure::Item::Reaction ? RowQuantity{{"Fx", "Fy", "Fz"}, true}
                                           : RowQuantity{{"fx", "fy", "fz"}, true};
  if (q == "moment")
    return item == Measure::Item::Reaction ? RowQuantity{{"Mx", "My", "Mz"}, true}
                                           : RowQuantity{{"mx", "my", "mz"}, true};
  return {{q}};
}

std::optional<double> measure_table(const Measure& m, const fs::path& table, const std::string& name_column,
                                    const std::string& what, std::string& error) {
  std::ifstream in(table);
  if (!in) {
    error = "the run has no " + table.filename().string() +
            (m.item == Measure::Item::Mode ? " (a modal analysis writes it: analysis: {type: modal})"
                                           : " (it writes one with the csv output)");
    return std::nullopt;
  }
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split_csv_row(line);
  const auto column = [&](const std::string& c) -> int {
    const auto it = std::find(header.begin(), header.end(), c);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const RowQuantity rq = row_quantity(m.item, m.quantity);
  std::vector<int> cols;
  for (const std::string& c : rq.columns) {
    cols.push_back(column(c));
    if (cols.back() < 0) {
      error = table.filename().string() + " has no column '" + c +
              "' (a dynamic analysis writes velocities, "
              "accelerations and drive forces)";
      return std::nullopt;
    }
  }
  const int name_col = column(name_column), step_col = column("step"), element_col = column("element");
  if (name_col < 0 || (step_col < 0 && m.item != Measure::Item::Mode)) {  // modes.csv has one row per mode
    error = table.filename().string() + " has no '" + name_column + "' or 'step' column";
    return std::nullopt;
  }
  Reduction red;
  std::set<std::string> names;
  bool have_q0 = false;
  std::array<double, 4> q0{};
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split_csv_row(line);
    if (cells.size() < header.size()) continue;
    if (cells[static_cast<size_t>(name_col)] != m.name) {
      if (names.size() < 50) names.insert(cells[static_cast<size_t>(name_col)]);
      continue;
    }
    if (m.element && element_col >= 0 && cell_number(cells[static_cast<size_t>(element_col)]) != *m.element) continue;
    const long step = step_col < 0 ? 0 : static_cast<long>(cell_number(cells[static_cast<size_t>(step_col)]));
    double v = 0.0;
    if (rq.rotation_angle) {
      std::array<double, 4> q{};
      for (size_t k = 0; k < 4; ++k) q[k] = cell_number(cells[static_cast<size_t>(cols[k])]);
      if (!have_q0) {
        q0 = q;
        have_q0 = true;
      }
      // q0^-1 q: its scalar part is the dot product; the angle 2 acos|w| taken as 2 atan2(|v|, |w|), accurate
      // near zero where acos is not.
      const double w = q0[0] * q[0] + q0[1] * q[1] + q0[2] * q[2] + q0[3] * q[3];
      const double x = q0[0] * q[1] - q0[1] * q[0] - q0[2] * q[3] + q0[3] * q[2];
      const double y = q0[0] * q[2] + q0[1] * q[3] - q0[2] * q[0] - q0[3] * q[1];
      const double z = q0[0] * q[3] - q0[1] * q[2] + q0[2] * q[1] - q0[3] * q[0];
      v = 2.0 * std::atan2(std::sqrt(x * x + y * y + z * z), std::abs(w));
    } else if (rq.norm) {
      double s = 0.0;
      for (int c : cols) s += std::pow(cell_number(cells[static_cast<size_t>(c)]), 2);
      v = std::sqrt(s);
    } else {
      v = cell_number(cells[static_cast<size_t>(cols[0])]);
    }
    red.add(step, v);
  }
  if (!red.any) {
    if (red.any_nan) {
      error = what + " '" + m.name + "': " + m.quantity + " is not a number in every row of " +
              table.filename().string() +
              (m.quantity.rfind("fibre_", 0) == 0
                   ? " (fibre strains need the section's shape: a material and shape, a beam from CAD, or "
                     "`fibres:`, and fibre stresses its modulus; docs/outputs.md)"
                   : "");
      return std::nullopt;
    }
    if (m.item == Measure::Item::Mode) {
      error = "mode " + m.name + " is not in modes.csv: the analysis found " + std::to_string(names.size()) +
              " modes (analysis: modes: sets how many)";
      return std::nullopt;
    }
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    error = what + " '" + m.name + "'" + (m.element ? " element " + std::to_string(*m.element) : "") + " is not in " +
            table.filename().string() + (list.empty() ? " (it has no rows)" : " (it has: " + list + ")");
    return std::nullopt;
  }
  return red.get(m.of);
}

std::optional<double> measure_summary(const Measure& m, const fs::path& dir, std::string& error) {
  if (m.quantity == "energy_error") {
    std::ifstream in(dir / "tables" / "energy.csv");
    if (!in) {
      error = "the run has no tables/energy.csv (dynamic analyses write it)";
      return std::nullopt;
    }
    std::string line;
    std::getline(in, line);
    const std::vector<std::string> header = split_csv_row(line);
    const auto total_it = std::find(header.begin(), header.end(), "total");
    if (total_it == header.end()) {
      error = "energy.csv has no 'total' column";
      return std::nullopt;
    }
    const size_t total_col = static_cast<size_t>(total_it - header.begin());
    double total0 = 0.0, drift = 0.0, scale = 0.0;
    bool first = true;
    while (std::getline(in, line)) {
      const std::vector<std::string> cells = split_csv_row(line);
      if (cells.size() < header.size()) continue;
      const double total = cell_number(cells[total_col]);
      if (first) total0 = total;
      first = false;
      drift = std::max(drift, std::abs(total - total0));
      for (size_t c = 2; c < total_col; ++c) scale = std::max(scale, std::abs(cell_number(cells[c])));
    }
    return scale > 0.0 ? drift / scale : 0.0;
  }
  std::ifstream in(dir / "summary.json");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception&) {
    error = "the run left no readable summary.json";
    return std::nullopt;
  }
  if (m.quantity == "converged") return j.value("status", "") == "converged" ? 1.0 : 0.0;
  if (!j.contains(m.quantity) || !j[m.quantity].is_number()) {
    error = "summary.json has no number '" + m.quantity + "'";
    return std::nullopt;
  }
  return j[m.quantity].get<double>();
}

std::string requirement_text(const Criterion& c) {
  std::string t;
  if (c.min) t += "min " + format_significant(*c.min, 6);
  if (c.max) t += std::string(t.empty() ? "" : ", ") + "max " + format_significant(*c.max, 6);
  return t;
}

}  // namespace

std::optional<double> measure_run(const Measure& m, const fs::path& dir, std::string& error) {
  switch (m.item) {
    case Measure::Item::Point:
      return measure_table(m, dir / "tables" / "points.csv", "point", "point", error);
    case Measure::Item::Beam:
      return measure_table(m, dir / "tables" / "elements.csv", "beam", "beam", error);
    case Measure::Item::Reaction:
      return measure_table(m, dir / "tables" / "reactions.csv", "point", "reaction at", error);
    case Measure::Item::Joint:
      return measure_table(m, dir / "tables" / "joints.csv", "joint", "joint", error);
    case Measure::Item::Mode:
      return measure_table(m, dir / "tables" / "modes.csv", "mode", "mode", error);
    case Measure::Item::Summary:
      return measure_summary(m, dir, error);
  }
  return std::nullopt;
}

DesignEvaluation evaluate_criteria(const StudySpec& s, const Design& design, const fs::path& run_dir) {
  DesignEvaluation e;
  // Variables of the expressions: the parameters, then each criterion's value once taken. Stable addresses:
  // muParser keeps pointers to them.
  std::string parameter_error;
  const std::map<std::string, double> parameters = design_parameters(s, design, parameter_error);
  std::vector<std::pair<std::string, double>> vars(parameters.begin(), parameters.end());
  vars.reserve(parameters.size() + s.criteria.size());
  std::vector<std::string> untaken;
  for (const Criterion& c : s.criteria) {
    CriterionResult r;
    if (c.measure) {
      r.value = measure_run(*c.measure, run_dir, r.error);
    } else {
      mu::Parser p;
      try {
        if (!parameter_error.empty()) throw std::runtime_error("the parameters: " + parameter_error);
        p.DefineNameChars(kExpressionNameChars);
        for (auto& v : vars)
          if (is_expression_name(v.first) && std::find(untaken.begin(), untaken.end(), v.first) == untaken.end())
            p.DefineVar(v.first, &v.second);
        p.SetExpr(c.expression);
        const double v = p.Eval();
        if (std::isfinite(v))
          r.value = v;
        else
          r.error = "the expression is " + format_significant(v, 3) + " for this design";
      } catch (const std::runtime_error& ex) {
        r.error = ex.what();
      } catch (const mu::Parser::exception_type& ex) {
        // The reader checked the names: what is unknown now is a criterion that could not be taken.
        r.error = ex.GetCode() == mu::ecUNASSIGNABLE_TOKEN ? "needs '" + ex.GetToken() + "', which could not be taken"
                                                           : ex.GetMsg();
      }
    }
    if (r.value) {
      const double v = *r.value;
      if (c.min) r.margin = v - *c.min;
      if (c.max) r.margin = std::min(r.margin.value_or(std::numeric_limits<double>::infinity()), *c.max - v);
      r.passed = !r.margin || *r.margin >= 0.0;
      vars.emplace_back(c.name, v);
      if (!r.passed) {
        e.all_passed = false;
        e.message += std::string(e.message.empty() ? "" : "; ") + c.name + " = " + format_significant(v, 6) +
                     " misses " + requirement_text(c);
      }
    } else {
      e.all_taken = false;
      e.all_passed = false;
      untaken.push_back(c.name);
      vars.emplace_back(c.name, 0.0);
      e.message += std::string(e.message.empty() ? "" : "; ") + c.name + ": " + r.error;
    }
    e.criteria.push_back(r);
  }
  return e;
}

}  // namespace rf::study
