// exporter/report_sink.cpp — the HTML report of a run.
#include "exporter/report_sink.hpp"

#include <iomanip>
#include <sstream>

#include "exporter/report.hpp"

namespace rf::exporter {

void ReportSink::begin(const SinkContext& run) {
  run_ = &run;
  point_index_ = output_point_indices(run.model, run.options.points);
}

void ReportSink::on_frame(const Frame& frame) {
  last_X_ = *frame.data.X_WN;
  have_frame_ = true;
}

void ReportSink::write_summary_table(std::ostream& h, const RunSummary& run) const {
  const solver::Model& m = run_->model;
  h << "<table>\n";
  auto row = [&](const std::string& k, const std::string& v) {
    h << "<tr><th>" << html_escape(k) << "</th><td>" << html_escape(v) << "</td></tr>\n";
  };
  row("status", run.status);
  row("message", run.message);
  row("analysis", run.analysis);
  row("model file", run.model_file);
  row("model hash", run.model_hash);
  row("nodes / elements / beams / rigid bodies", std::to_string(m.n_nodes) + " / " + std::to_string(m.n_elements) +
                                                     " / " + std::to_string(m.beam_name.size()) + " / " +
                                                     std::to_string(m.body_name.size()));
  row("steps (rejected)", std::to_string(run.steps) + " (" + std::to_string(run.rejected_steps) + ")");
  row("Newton iterations", std::to_string(run.newton_iterations));
  std::ostringstream lf;
  lf << run.load_factor;
  row("load factor reached", lf.str());
  for (const auto& w : run.warnings) row("warning", w);
  h << "</table>\n";
}

// Position and displacement of the output points at the last frame.
void ReportSink::write_points_table(std::ostream& h) const {
  const solver::Model& m = run_->model;
  if (point_index_.empty()) return;
  h << "<h2>Points (last frame)</h2>\n<table><tr><th>point</th><th>x [m]</th><th>y [m]</th><th>z [m]</th>"
    << "<th>u_x [m]</th><th>u_y [m]</th><th>u_z [m]</th></tr>\n";
  for (int k : point_index_) {
    const auto& pt = m.points[k];
    const Vec3 p = solver::point_pose(m, last_X_, pt).p, u = p - solver::point_pose(m, m.node_X0, pt).p;
    h << "<tr><td>" << html_escape(pt.name) << "</td>";
    for (double v : {p.x(), p.y(), p.z(), u.x(), u.y(), u.z()}) h << "<td>" << std::setprecision(6) << v << "</td>";
    h << "</tr>\n";
  }
  h << "</table>\n";
}

void ReportSink::finish(const RunSummary& run) {
  if (!have_frame_) return;
  const solver::Model& m = run_->model;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>rodforge: "
    << html_escape(m.title.empty() ? run.model_file : m.title) << "</title>\n<style>body{font-family:sans-serif;"
    << "margin:2em;max-width:1100px}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;"
    << "text-align:left}figure{display:inline-block;margin:0.5em}figcaption{font-size:small}</style></head><body>\n"
    << "<h1>" << html_escape(m.title.empty() ? "rodforge run" : m.title) << "</h1>\n";
  write_summary_table(h, run);
  write_points_table(h);
  h << "<h2>Figures</h2>\n";
  if (plots_)
    for (const PlotFigure& f : plots_->figures()) {
      h << "<figure>" << f.svg << "<figcaption><a href=\"plots/" << html_escape(f.file) << "\">" << html_escape(f.file)
        << "</a>";
      if (!f.png_file.empty()) h << " <a href=\"plots/" << html_escape(f.png_file) << "\">PNG</a>";
      h << "</figcaption></figure>\n";
    }
  h << "<h2>Files</h2>\n<ul><li><a href=\"summary.json\">summary.json</a></li><li><a href=\"tables/\">tables/</a> "
    << "(nodes, elements, stations, points, reactions)</li>"
    << (links_.paraview ? "<li><a href=\"beams.pvd\">beams.pvd</a>, <a href=\"surfaces.pvd\">surfaces.pvd</a> (ParaView)</li>"
                        : "")
    << (links_.animation ? "<li><a href=\"animation.glb\">animation.glb</a> (animated glTF)</li>" : "")
    << "</ul>\n</body></html>\n";
  write_file_atomically(run_->out / "report.html", h.str());
}

}  // namespace rf::exporter
