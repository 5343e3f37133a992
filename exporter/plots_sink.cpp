// exporter/plots_sink.cpp — the SVG (and PNG) plots of a run, drawn at finish from the history kept per frame.
#include "exporter/plots_sink.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>

#include "common/format_number.hpp"
#include "exporter/report.hpp"
#include "exporter/svg_to_png.hpp"

namespace rf::exporter {
namespace {

// File-name-safe version of a part or point name.
std::string safe(const std::string& s) {
  std::string r;
  for (char c : s) r += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  return r;
}

}  // namespace

void PlotsSink::begin(const SinkContext& run) {
  run_ = &run;
  point_index_ = output_point_indices(run.model, run.options.points);
}

void PlotsSink::on_frame(const Frame& frame) {
  const solver::Model& m = run_->model;
  const FrameData& f = frame.data;
  std::vector<Vec3> u;
  for (int k : point_index_) {
    const auto& pt = m.points[k];
    u.push_back(solver::point_pose(m, *f.X_WN, pt).p - solver::point_pose(m, m.node_X0, pt).p);
  }
  times_.push_back(f.time);
  point_u_.push_back(std::move(u));
  last_X_ = *f.X_WN;
  if (f.elem_strain && f.elem_stress) last_stress_ = *f.elem_stress, last_strain_ = *f.elem_strain;
  last_step_ = f.step;
  last_time_ = f.time;
}

void PlotsSink::add_figure(const std::string& file, std::string svg) {
  const std::filesystem::path dir = run_->out / "plots";
  write_file_atomically(dir / file, svg);
  PlotFigure fig{file, std::move(svg), ""};
  if (run_->options.png_plots) {
    fig.png_file = std::filesystem::path(file).replace_extension(".png").string();
    std::string bytes;
    try {
      bytes = svg_to_png(fig.svg);
    } catch (const std::runtime_error& e) {
      throw OutputError("cannot write " + (dir / fig.png_file).string() + ": " + e.what());
    }
    write_file_atomically(dir / fig.png_file, bytes);
  }
  figures_.push_back(std::move(fig));
}

// Still of the deformed geometry at the last frame (at most ~20000 triangles drawn).
std::string PlotsSink::deformed_still() const {
  const solver::Model& m = run_->model;
  StillScene still;
  if (const PlacedSkin* s = run_->surfaces) {
    std::size_t nt = s->skin->triangle_count();
    const std::size_t stride = std::max<std::size_t>(1, nt / 20000);
    for (std::size_t p = 0; p < s->skin->parts.size(); ++p)
      for (std::size_t t = 0; t < s->skin->parts[p].F.size(); t += stride)
        for (int k = 0; k < 3; ++k) still.tri_vertices.push_back(s->positions[p][s->skin->parts[p].F[t][k]]);
  }
  ElementFrames ef_last, ef0;
  compute_element_frames(m, last_X_, ef_last);
  compute_element_frames(m, m.node_X0, ef0);
  for (int b = 0; b < static_cast<int>(m.beam_name.size()); ++b) {
    std::vector<Vec3> ld, lr;
    for (int k = 0; k < m.beam_elem_num[b]; ++k)
      for (int j = 0; j < 8; ++j) {
        const int e = m.beam_elem_adr[b] + k;
        ld.push_back(element_frame(ef_last, e, j / 8.0).p);
        lr.push_back(element_frame(ef0, e, j / 8.0).p);
      }
    if (m.beam_elem_num[b] > 0) {
      const int e = m.beam_elem_adr[b] + m.beam_elem_num[b] - 1;
      ld.push_back(element_frame(ef_last, e, 1.0).p);
      lr.push_back(element_frame(ef0, e, 1.0).p);
    }
    still.deformed_lines.push_back(std::move(ld));
    still.reference_lines.push_back(std::move(lr));
  }
  char cap[96];
  std::snprintf(cap, sizeof cap, "deformed geometry, step %d (%s %.4g); dashed: reference", last_step_,
                statics_ ? "load factor" : "t =", last_time_);
  return svg_still(still, cap);
}

// Displacement of the output points against the load factor / time.
void PlotsSink::add_displacement_plots(const std::string& x_label) {
  const solver::Model& m = run_->model;
  for (std::size_t j = 0; j < point_index_.size(); ++j) {
    PlotSeries ux{"u_x", {}, {}}, uy{"u_y", {}, {}}, uz{"u_z", {}, {}}, un{"|u|", {}, {}};
    for (std::size_t k = 0; k < times_.size(); ++k) {
      const Vec3& u = point_u_[k][j];
      for (PlotSeries* s : {&ux, &uy, &uz, &un}) s->x.push_back(times_[k]);
      ux.y.push_back(u.x()), uy.y.push_back(u.y()), uz.y.push_back(u.z()), un.y.push_back(u.norm());
    }
    const std::string& pn = m.points[point_index_[j]].name;
    add_figure("displacement_" + safe(pn) + ".svg",
               svg_line_plot("displacement of " + pn, x_label, "displacement [m]", {ux, uy, uz, un}));
  }
}

namespace {

// Largest |v| of components [c0, c0 + 3) over the elements [adr, adr + n).
double largest(const std::vector<Vec6>& v, int adr, int n, int c0) {
  double x = 0.0;
  for (int e = adr; e < adr + n; ++e) x = std::max(x, v[e].segment<3>(c0).cwiseAbs().maxCoeff());
  return x;
}

// Below this fraction of the forces at play, a section force is round-off and the solver's tolerance
// (residuals of 1e-10 relative, summed over the nodes beyond a section), not a force.
constexpr double kRoundoffFraction = 1e-7;

}  // namespace

// Along each beam at the last frame (constant per element): section forces and moments, twist and
// curvatures, and for an actuated beam the active stress C (eps - eps0) - sigma that its elastic stress balances.
void PlotsSink::add_section_plots() {
  const solver::Model& m = run_->model;
  if (last_stress_.size() != static_cast<std::size_t>(m.n_elements) || last_strain_.size() != last_stress_.size())
    return;
  std::vector<Vec6> elastic(m.n_elements), active(m.n_elements);  // C (eps - eps0), and that minus sigma
  for (int e = 0; e < m.n_elements; ++e) {
    elastic[e] = m.elem_stiffness[e] * last_strain_[e];
    active[e] = elastic[e] - last_stress_[e];
  }
  std::vector<char> actuated(m.n_elements, 0);
  for (const solver::BeamActuation& act : m.actuations)
    for (int e : act.elements) actuated[e] = 1;
  for (int b = 0; b < static_cast<int>(m.beam_name.size()); ++b) {
    const int adr = m.beam_elem_adr[b], n = m.beam_elem_num[b];
    if (n == 0) continue;
    bool has_actuation = false;
    for (int e = adr; e < adr + n; ++e) has_actuation = has_actuation || actuated[e];
    // Series of components [c0, c0 + 3) of v, stepwise along the arc length.
    auto series = [&](const std::vector<Vec6>& v, int c0, const std::array<const char*, 3>& labels) {
      std::vector<PlotSeries> out = {{labels[0], {}, {}}, {labels[1], {}, {}}, {labels[2], {}, {}}};
      double arc = 0.0;
      for (int e = adr; e < adr + n; ++e) {
        for (double s : {arc, arc + m.elem_length[e]})
          for (int c = 0; c < 3; ++c) out[c].x.push_back(s), out[c].y.push_back(v[e][c0 + c]);
        arc += m.elem_length[e];
      }
      return out;
    };
    double length = 0.0;
    for (int e = adr; e < adr + n; ++e) length += m.elem_length[e];
    // The forces at play: what the deformation alone would carry elastically, and the active stress, with
    // moments over the beam's length counted as forces (and forces times it as moments).
    const double play_F = std::max({largest(elastic, adr, n, 0), largest(active, adr, n, 0),
                                    std::max(largest(elastic, adr, n, 3), largest(active, adr, n, 3)) / length});
    const double play_M = std::max({largest(elastic, adr, n, 3), largest(active, adr, n, 3), play_F * length});
    const std::string& bn = m.beam_name[b];
    const struct {
      int c0;
      const char* file;
      const char* what;
      const char* unit;
      const char* y_label;
      std::array<const char*, 3> labels;
      double play;
    } groups[] = {{0, "forces_", "section forces", "N", "force [N]", {"N", "V_y", "V_z"}, play_F},
                  {3, "moments_", "section moments", "N m", "moment [N m]", {"T", "M_y", "M_z"}, play_M}};
    for (const auto& g : groups) {
      const double net = largest(last_stress_, adr, n, g.c0);
      std::string title = std::string(g.what) + " along " + bn + " (last frame, section axes)";
      std::vector<PlotSeries> s = series(last_stress_, g.c0, g.labels);
      double half_range = 0.0;
      if (net <= kRoundoffFraction * g.play) {
        // Drawn as zero on the scale of the forces at play, not stretched round-off.
        title = std::string(g.what) + " along " + bn + ": zero to within round-off (largest " +
                format_significant(net, 3) + " " + g.unit + ")";
        for (auto& x : s) std::fill(x.y.begin(), x.y.end(), 0.0);
        half_range = g.play > 0 ? g.play : 1.0;
      }
      add_figure(g.file + safe(bn) + ".svg",
                 svg_line_plot(title, "arc length s [m]", g.y_label, s, 640, 400, half_range));
    }
    add_figure("curvatures_" + safe(bn) + ".svg",
               svg_line_plot("twist and curvatures along " + bn + " (last frame, section axes)", "arc length s [m]",
                             "curvature [1/m]", series(last_strain_, 3, {"twist", "curvature_y", "curvature_z"})));
    if (!has_actuation) continue;
    add_figure("active_forces_" + safe(bn) + ".svg",
               svg_line_plot("active section forces along " + bn + " (the actuation's stress, last frame)",
                             "arc length s [m]", "force [N]", series(active, 0, {"N_a", "V_y,a", "V_z,a"})));
    add_figure("active_moments_" + safe(bn) + ".svg",
               svg_line_plot("active section moments along " + bn + " (the actuation's stress, last frame)",
                             "arc length s [m]", "moment [N m]", series(active, 3, {"T_a", "M_y,a", "M_z,a"})));
  }
}

void PlotsSink::finish(const RunSummary& run) {
  if (times_.empty()) return;
  statics_ = is_statics(run);
  ensure_directory(run_->out / "plots");
  add_figure("deformed.svg", deformed_still());
  add_displacement_plots(statics_ ? "load factor \u03bb [-]" : "time t [s]");
  add_section_plots();
}

}  // namespace rf::exporter
