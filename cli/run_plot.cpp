// cli/run_plot.cpp — `rodforge plot`: reads the tables, selects rows and columns, and writes the plot
// (exporter's SVG line plot) and the merged table atomically. Bad input exits 2 with the file named.
#include "cli/run_plot.hpp"

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/run_solve.hpp"
#include "common/csv_row.hpp"
#include "common/regular_file.hpp"
#include "exporter/atomic_file.hpp"
#include "exporter/report.hpp"

namespace rf::cli {
namespace {

struct InputProblem : std::runtime_error {
  using std::runtime_error::runtime_error;
};

int column_of(const std::vector<std::string>& header, const std::string& name, const std::string& file) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  std::string known;
  for (const auto& h : header) known += (known.empty() ? "" : ", ") + h;
  throw InputProblem(file + ":1: no column '" + name + "' (columns: " + known + ")");
}

// One series from a table; rows with a non-finite value are left out with a warning in `warnings`.
exporter::PlotSeries read_series(const std::string& label, const std::string& file, const PlotOptions& o,
                                 std::vector<std::string>& warnings) {
  if (const std::string problem = regular_file_problem(file); !problem.empty())
    throw InputProblem("cannot read '" + file + "': " + problem);
  std::ifstream in(file);
  if (!in) throw InputProblem("cannot read '" + file + "'");
  std::string line;
  if (!std::getline(in, line)) throw InputProblem(file + ": empty table");
  const auto header = split_csv_row(line);
  const int xc = column_of(header, o.x, file);
  std::vector<int> yc;
  const bool norm = o.y.size() > 2 && o.y.front() == '|' && o.y.back() == '|';
  for (const auto& name : norm ? split_csv_row(o.y.substr(1, o.y.size() - 2)) : std::vector<std::string>{o.y})
    yc.push_back(column_of(header, name, file));
  int wc = -1;
  std::string wv;
  if (!o.where.empty()) {
    const size_t eq = o.where.find('=');
    if (eq == std::string::npos) throw InputProblem("--where takes COLUMN=VALUE, got '" + o.where + "'");
    wc = column_of(header, o.where.substr(0, eq), file);
    wv = o.where.substr(eq + 1);
  }
  exporter::PlotSeries s;
  s.label = label;
  int non_finite = 0, first_non_finite = 0;
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    const auto f = split_csv_row(line);
    if (wc >= 0 && (wc >= static_cast<int>(f.size()) || f[wc] != wv)) continue;
    auto number = [&](int c) {
      if (c >= static_cast<int>(f.size()) || f[c].empty())
        throw InputProblem(file + ":" + std::to_string(row) + ": no value in column '" + header[c] + "'");
      size_t used = 0;
      double v = NAN;
      try {
        v = std::stod(f[c], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != f[c].size())
        throw InputProblem(file + ":" + std::to_string(row) + ": '" + f[c] + "' in column '" + header[c] +
                           "' is not a number");
      return v;
    };
    double y = 0.0;
    if (norm) {
      for (int c : yc) y += number(c) * number(c);
      y = std::sqrt(y);
    } else {
      y = number(yc[0]);
    }
    const double x = number(xc);
    if (!std::isfinite(x) || !std::isfinite(y)) {
      if (non_finite++ == 0) first_non_finite = row;
      continue;
    }
    s.x.push_back(x);
    s.y.push_back(y);
  }
  if (non_finite > 0)
    warnings.push_back(file + ":" + std::to_string(first_non_finite) + ": warning: " + std::to_string(non_finite) +
                       (non_finite == 1 ? " row has" : " rows have") +
                       " a non-finite value (nan or inf) and " + (non_finite == 1 ? "is" : "are") +
                       " left out of the plot (the first on this line)");
  if (s.x.empty())
    throw InputProblem(file + ": no rows" + (o.where.empty() ? std::string() : " with " + o.where));
  return s;
}

}  // namespace

int run_plot(const PlotOptions& o) {
  std::vector<exporter::PlotSeries> series;
  try {
    if (o.series.empty()) throw InputProblem("give at least one --series LABEL=TABLE.csv");
    for (const auto& spec : o.series) {
      const size_t eq = spec.find('=');
      if (eq == std::string::npos || eq == 0)
        throw InputProblem("--series takes LABEL=TABLE.csv, got '" + spec + "'");
      std::vector<std::string> warnings;
      series.push_back(read_series(spec.substr(0, eq), spec.substr(eq + 1), o, warnings));
      for (const auto& w : warnings) std::cerr << w << "\n";
    }
  } catch (const InputProblem& e) {
    std::cerr << "rodforge plot: " << e.what() << "\n";
    return kInputError;
  }
  const std::string y_label = o.y_label.empty() ? o.y : o.y_label;
  try {
    exporter::write_file_atomically(o.out_svg, exporter::svg_line_plot(o.title, o.x_label.empty() ? o.x : o.x_label,
                                                                       y_label, series));
    if (!o.out_csv.empty()) {
      // Merged table: rows of the first series' abscissa; the other series must share it.
      std::ostringstream csv;
      csv.precision(17);
      csv << o.x;
      for (const auto& s : series) csv << ',' << s.label;
      csv << '\n';
      for (size_t i = 0; i < series[0].x.size(); ++i) {
        csv << series[0].x[i];
        for (const auto& s : series) {
          csv << ',';
          if (i < s.x.size() && std::abs(s.x[i] - series[0].x[i]) <= 1e-12 * (1.0 + std::abs(s.x[i]))) csv << s.y[i];
        }
        csv << '\n';
      }
      exporter::write_file_atomically(o.out_csv, csv.str());
    }
  } catch (const exporter::OutputError& e) {
    std::cerr << "rodforge plot: " << e.what() << "\n";
    return kOutputError;
  }
  return kOk;
}

}  // namespace rf::cli
