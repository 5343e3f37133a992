// exporter/report_sink.cpp — the HTML report of a run.
#include "exporter/report_sink.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "exporter/report.hpp"
#include "exporter/write_modes.hpp"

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

// The modes' table (as tables/modes.csv's main columns) and pictures of the first kReportModes: the model at its
// state (dashed centrelines) and displaced by the mode (mode_amplitude: 10 % of the model size), with the skin when
// it is small enough to draw.
constexpr int kReportModes = 4;
constexpr std::size_t kReportMaxTriangles = 20000;

void ReportSink::write_modes_section(std::ostream& h, const RunSummary& run) const {
  const solver::ModalResult& r = *run.modes;
  const solver::Model& m = run_->model;
  h << "<h2>Modes</h2>\n<p>" << r.modes.size() << " modes about the " << html_escape(run.modes_about)
    << (run.modes_about == "reference" ? " state" : " equilibrium") << "; " << r.n_dof << " degrees of freedom ("
    << (r.dense ? "dense" : "shift-invert") << (r.damped ? "; joint dampers: damped roots" : "") << ").</p>\n"
    << "<table><tr><th>mode</th><th>kind</th><th>frequency [Hz]</th><th>angular frequency [rad/s]</th>";
  if (r.damped) h << "<th>damping ratio</th><th>damped frequency [Hz]</th>";
  h << "<th>modal mass [kg]</th>" << (links_.animation ? "<th>animation</th>" : "") << "</tr>\n";
  const int count = static_cast<int>(r.modes.size());
  for (int i = 0; i < count; ++i) {
    const solver::Mode& mode = r.modes[i];
    h << "<tr><td>" << i + 1 << "</td><td>" << solver::mode_kind_name(mode.kind)
      << (mode.overdamped ? " (overdamped)" : "") << "</td>";
    for (double v : {mode.frequency, mode.angular_frequency}) h << "<td>" << std::setprecision(6) << v << "</td>";
    if (r.damped)
      for (double v : {mode.damping_ratio, mode.damped_frequency}) h << "<td>" << std::setprecision(6) << v << "</td>";
    h << "<td>" << std::setprecision(6) << mode.modal_mass << "</td>";
    if (links_.animation) {
      const std::string file = mode_animation_file(i + 1, count);
      h << "<td><a href=\"" << file << "\">" << file << "</a></td>";
    }
    h << "</tr>\n";
  }
  h << "</table>\n";
  const Skin* skin = run_->surfaces ? run_->surfaces->skin.get() : nullptr;
  std::size_t triangles = 0;
  if (skin)
    for (const SkinPart& part : skin->parts) triangles += part.F.size();
  const bool draw_skin = skin && triangles <= kReportMaxTriangles;
  auto centrelines = [&](const std::vector<SE3>& X) {
    std::vector<std::vector<Vec3>> lines;
    for (int e = 0; e < m.n_elements; ++e) lines.push_back({X[m.elem_node_a[e]].p, X[m.elem_node_b[e]].p});
    return lines;
  };
  ElementFrames ef;
  std::vector<Eigen::Vector3f> placed;
  for (int i = 0; i < std::min(count, kReportModes); ++i) {
    const solver::Mode& mode = r.modes[i];
    const std::vector<SE3> X = displaced_poses(last_X_, mode, mode_amplitude(mode, 0.1 * m.characteristic_length));
    StillScene scene;
    scene.reference_lines = centrelines(last_X_);
    scene.deformed_lines = centrelines(X);
    if (draw_skin) {
      compute_element_frames(m, X, ef);
      for (const SkinPart& part : skin->parts) {
        place_part(part, X, ef, placed);
        for (const auto& t : part.F)
          for (std::uint32_t v : t) scene.tri_vertices.push_back(placed[v]);
      }
    }
    std::ostringstream title;
    title << "mode " << i + 1 << ": " << std::setprecision(6) << mode.frequency << " Hz";
    if (mode.kind != solver::ModeKind::Regular) title << " (" << solver::mode_kind_name(mode.kind) << ")";
    if (r.damped && mode.kind == solver::ModeKind::Regular)
      title << ", zeta " << std::setprecision(3) << mode.damping_ratio;
    h << "<figure>" << svg_still(scene, title.str(), 480, 320) << "<figcaption>mode " << i + 1
      << " (the shape scaled to 10 % of the model size; dashed: the state the modes are about)</figcaption></figure>\n";
  }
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
  if (run.modes) write_modes_section(h, run);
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
