// study/study_report.cpp — report.html of a study. The plots are drawn here as inline SVG, as the run
// report's are (exporter/report.hpp), so the page needs no script and no network.
#include "study/study_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>

#include "common/csv_row.hpp"
#include "common/format_number.hpp"
#include "exporter/report.hpp"

namespace rf::study {

namespace fs = std::filesystem;
using exporter::html_escape;

namespace {

std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<size_t> order(v.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    const double mean_rank = 0.5 * static_cast<double>(i + j);  // ties share their mean rank
    for (size_t k = i; k <= j; ++k) r[order[k]] = mean_rank;
    i = j + 1;
  }
  return r;
}

std::optional<double> pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n, my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx <= 0 || syy <= 0) return std::nullopt;
  return sxy / std::sqrt(sxx * syy);
}

/// The smallest relative margin of a design's requirements (+inf without any).
double relative_margin(const StudySpec& s, const DesignOutcome& o) {
  double worst = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < s.criteria.size() && k < o.evaluation.criteria.size(); ++k) {
    const CriterionResult& r = o.evaluation.criteria[k];
    if (!r.margin) continue;
    const Criterion& c = s.criteria[k];
    double scale = 0.0;
    if (c.min) scale = std::max(scale, std::abs(*c.min));
    if (c.max) scale = std::max(scale, std::abs(*c.max));
    worst = std::min(worst, scale > 0 ? *r.margin / scale : *r.margin);
  }
  return worst;
}

std::string status_colour(const std::string& status) {
  if (status == "passed") return "#2a9d3a";
  if (status == "failed") return "#d1342f";
  return "#888888";
}

/// One polyline per design over the axes of the parameters and the criteria with values.
std::string parallel_coordinates(const StudySpec& s, const std::vector<DesignOutcome>& outcomes) {
  struct Axis {
    std::string name;
    std::vector<std::optional<double>> values;  // per design
    double lo = 0, hi = 0;
  };
  std::vector<Axis> axes;
  for (size_t k = 0; k < s.parameters.size(); ++k) {
    Axis a{s.parameters[k], {}};
    for (const Design& d : s.designs) a.values.emplace_back(d.values[k]);
    axes.push_back(a);
  }
  for (size_t k = 0; k < s.criteria.size(); ++k) {
    Axis a{s.criteria[k].name, {}};
    for (const DesignOutcome& o : outcomes)
      a.values.push_back(k < o.evaluation.criteria.size() ? o.evaluation.criteria[k].value : std::nullopt);
    axes.push_back(a);
  }
  for (Axis& a : axes) {
    a.lo = std::numeric_limits<double>::infinity();
    a.hi = -a.lo;
    for (const auto& v : a.values)
      if (v) a.lo = std::min(a.lo, *v), a.hi = std::max(a.hi, *v);
  }
  const int width = std::max(480, 130 * static_cast<int>(axes.size())), height = 380, top = 50, bottom = 330;
  const auto x_of = [&](size_t k) {
    return axes.size() == 1 ? width / 2.0 : 60.0 + (width - 120.0) * static_cast<double>(k) / (axes.size() - 1);
  };
  const auto y_of = [&](const Axis& a, double v) {
    return a.hi > a.lo ? bottom - (bottom - top) * (v - a.lo) / (a.hi - a.lo) : (top + bottom) / 2.0;
  };
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  for (size_t i = 0; i < s.designs.size(); ++i) {
    std::ostringstream points;
    bool drawn = false;
    for (size_t k = 0; k < axes.size(); ++k)
      if (axes[k].values[i]) {
        points << (drawn ? " L" : "M") << format_significant(x_of(k), 6) << ","
               << format_significant(y_of(axes[k], *axes[k].values[i]), 6);
        drawn = true;
      }
    if (drawn)
      svg << "<path d=\"" << points.str() << "\" fill=\"none\" stroke=\"" << status_colour(outcomes[i].status)
          << "\" stroke-opacity=\"0.6\"><title>" << html_escape(s.designs[i].id + ": " + outcomes[i].status)
          << "</title></path>\n";
  }
  for (size_t k = 0; k < axes.size(); ++k) {
    const double x = x_of(k);
    svg << "<line x1=\"" << x << "\" y1=\"" << top << "\" x2=\"" << x << "\" y2=\"" << bottom
        << "\" stroke=\"#222\"/>\n<text x=\"" << x << "\" y=\"" << top - 22 << "\" text-anchor=\"middle\" "
        << "font-weight=\"bold\">" << html_escape(axes[k].name) << "</text>\n";
    if (axes[k].lo <= axes[k].hi)
      svg << "<text x=\"" << x << "\" y=\"" << top - 6 << "\" text-anchor=\"middle\">"
          << format_significant(axes[k].hi, 4) << "</text>\n<text x=\"" << x << "\" y=\"" << bottom + 16
          << "\" text-anchor=\"middle\">" << format_significant(axes[k].lo, 4) << "</text>\n";
  }
  svg << "<text x=\"10\" y=\"" << height - 8 << "\">green: passed, red: failed, grey: did not run to its end</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

/// The beams' centerlines at the first and last stored frame of a run (nodes named BEAM.K).
exporter::StillScene deformed_shape(const fs::path& nodes_csv) {
  exporter::StillScene scene;
  std::ifstream in(nodes_csv);
  std::string line;
  if (!std::getline(in, line)) return scene;
  const std::vector<std::string> header = split_csv_row(line);
  const auto col = [&](const std::string& c) {
    return static_cast<size_t>(std::find(header.begin(), header.end(), c) - header.begin());
  };
  const size_t step_c = col("step"), node_c = col("node"), x_c = col("x"), y_c = col("y"), z_c = col("z");
  if (std::max({step_c, node_c, x_c, y_c, z_c}) >= header.size()) return scene;
  // beam -> node index -> position, at the first step and at the latest one read
  std::map<std::string, std::map<int, Vec3>> first, last;
  long first_step = -1, last_step = -1;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split_csv_row(line);
    if (cells.size() < header.size()) continue;
    const std::string& node = cells[node_c];
    const size_t dot = node.rfind('.');
    if (dot == std::string::npos || node.find_first_not_of("0123456789", dot + 1) != std::string::npos) continue;
    const long step = std::stol(cells[step_c]);
    const Vec3 p(std::stod(cells[x_c]), std::stod(cells[y_c]), std::stod(cells[z_c]));
    const std::string beam = node.substr(0, dot);
    const int index = std::stoi(node.substr(dot + 1));
    if (first_step < 0) first_step = step;
    if (step == first_step) first[beam][index] = p;
    if (step > last_step) {
      last_step = step;
      last.clear();
    }
    if (step == last_step) last[beam][index] = p;
  }
  for (const auto& [beam, nodes] : first) {
    std::vector<Vec3> line_points;
    for (const auto& [k, p] : nodes) line_points.push_back(p);
    scene.reference_lines.push_back(line_points);
  }
  for (const auto& [beam, nodes] : last) {
    std::vector<Vec3> line_points;
    for (const auto& [k, p] : nodes) line_points.push_back(p);
    scene.deformed_lines.push_back(line_points);
  }
  return scene;
}

}  // namespace

std::optional<double> rank_correlation(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 3) return std::nullopt;
  return pearson(ranks(x), ranks(y));
}

std::optional<double> main_effect(const std::vector<double>& x, const std::vector<double>& y) {
  std::map<double, std::pair<double, int>> by_level;
  for (size_t i = 0; i < x.size() && i < y.size(); ++i) {
    by_level[x[i]].first += y[i];
    ++by_level[x[i]].second;
  }
  if (by_level.size() < 2) return std::nullopt;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& [level, sum] : by_level) {
    const double mean = sum.first / sum.second;
    lo = std::min(lo, mean);
    hi = std::max(hi, mean);
  }
  return hi - lo;
}

std::vector<size_t> worst_first(const StudySpec& s, const std::vector<DesignOutcome>& outcomes) {
  std::vector<size_t> order(outcomes.size());
  std::iota(order.begin(), order.end(), size_t{0});
  const auto rank = [](const std::string& status) { return status == "failed" ? 1 : status == "passed" ? 2 : 0; };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const int ra = rank(outcomes[a].status), rb = rank(outcomes[b].status);
    if (ra != rb) return ra < rb;
    return relative_margin(s, outcomes[a]) < relative_margin(s, outcomes[b]);
  });
  return order;
}

std::string study_report_html(const StudySpec& s, const std::vector<DesignOutcome>& outcomes, const fs::path& out,
                              int shapes) {
  const std::string title = s.title.empty() ? fs::path(s.file).filename().string() : s.title;
  std::map<std::string, int> counts;
  for (const DesignOutcome& o : outcomes) ++counts[o.status.empty() ? "not_run" : o.status];
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << html_escape(title)
    << "</title>\n<style>body{font-family:sans-serif;margin:2em;max-width:90em}table{border-collapse:collapse}"
       "td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}td.t{text-align:left}"
       ".passed{color:#2a9d3a}.failed{color:#d1342f}.error,.timeout,.not_run{color:#888}.miss{background:#fde2e1}"
       "</style></head><body>\n<h1>"
    << html_escape(title) << "</h1>\n<p>Base project: <code>" << html_escape(s.base) << "</code>. " << s.designs.size()
    << " designs (" << html_escape(s.designs_kind) << ")";
  for (const auto& [status, n] : counts) h << ", " << n << " " << html_escape(status);
  h << ". Results table: <a href=\"results.csv\">results.csv</a>, <a href=\"junit.xml\">junit.xml</a>.</p>\n";

  h << "<h2>Designs, worst first</h2>\n<table><tr><th>design</th>";
  for (const std::string& p : s.parameters) h << "<th>" << html_escape(p) << "</th>";
  for (const Criterion& c : s.criteria) {
    std::string req;
    if (c.min) req += "&ge; " + format_significant(*c.min, 4);
    if (c.max) req += std::string(req.empty() ? "" : ", ") + "&le; " + format_significant(*c.max, 4);
    h << "<th>" << html_escape(c.name) << (req.empty() ? "" : "<br><small>" + req + "</small>") << "</th>";
  }
  h << "<th>status</th><th>message</th></tr>\n";
  const std::vector<size_t> order = worst_first(s, outcomes);
  for (size_t i : order) {
    const DesignOutcome& o = outcomes[i];
    const std::string status = o.status.empty() ? "not_run" : o.status;
    h << "<tr><td class=\"t\"><a href=\"designs/" << html_escape(s.designs[i].id) << "/\">"
      << html_escape(s.designs[i].id) << "</a></td>";
    for (double v : s.designs[i].values) h << "<td>" << format_significant(v, 6) << "</td>";
    for (size_t k = 0; k < s.criteria.size(); ++k) {
      const CriterionResult* r = k < o.evaluation.criteria.size() ? &o.evaluation.criteria[k] : nullptr;
      h << "<td" << (r && r->value && !r->passed ? " class=\"miss\"" : "") << ">"
        << (r && r->value ? format_significant(*r->value, 5) : std::string()) << "</td>";
    }
    h << "<td class=\"t " << status << "\">" << status << "</td><td class=\"t\">" << html_escape(o.message)
      << "</td></tr>\n";
  }
  h << "</table>\n";

  h << "<h2>Parameters and criteria</h2>\n" << parallel_coordinates(s, outcomes);

  const bool grid = s.designs_kind == "grid";
  h << "<h2>Sensitivity</h2>\n<p>"
    << (grid ? "Main effects: how far each criterion's mean moves across a parameter's levels (in the criterion's "
               "unit), over the designs that ran."
             : "Spearman rank correlation of each criterion with each parameter, over the designs that ran (1: "
               "rises with it, -1: falls).")
    << "</p>\n<table><tr><th></th>";
  for (const std::string& p : s.parameters) h << "<th>" << html_escape(p) << "</th>";
  h << "</tr>\n";
  for (size_t k = 0; k < s.criteria.size(); ++k) {
    h << "<tr><td class=\"t\">" << html_escape(s.criteria[k].name) << "</td>";
    for (size_t p = 0; p < s.parameters.size(); ++p) {
      std::vector<double> x, y;
      for (size_t i = 0; i < s.designs.size(); ++i)
        if (k < outcomes[i].evaluation.criteria.size() && outcomes[i].evaluation.criteria[k].value) {
          x.push_back(s.designs[i].values[p]);
          y.push_back(*outcomes[i].evaluation.criteria[k].value);
        }
      const std::optional<double> v = grid ? main_effect(x, y) : rank_correlation(x, y);
      h << "<td>" << (v ? format_significant(*v, 3) : std::string("&ndash;")) << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</table>\n";

  h << "<h2>The worst designs' deformed shapes</h2>\n<p>Centerlines at rest (dashed) and at the last frame.</p>\n";
  int drawn = 0;
  for (size_t i : order) {
    if (drawn >= shapes) break;
    const fs::path nodes = out / "designs" / s.designs[i].id / "tables" / "nodes.csv";
    if (outcomes[i].status.empty() || !fs::exists(nodes)) continue;
    const exporter::StillScene scene = deformed_shape(nodes);
    if (scene.deformed_lines.empty()) continue;
    h << exporter::svg_still(scene, s.designs[i].id + " (" + outcomes[i].status + ")", 480, 320) << "\n";
    ++drawn;
  }
  if (!drawn) h << "<p>No design has beam nodes to draw.</p>\n";
  h << "</body></html>\n";
  return h.str();
}

}  // namespace rf::study
