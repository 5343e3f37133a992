// exporter/write_modes.cpp — modes.csv, mode_shapes.csv, the modes' ParaView series and their GLB animations.
#include "exporter/write_modes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "exporter/atomic_file.hpp"
#include "exporter/gltf_writer.hpp"
#include "exporter/sink.hpp"
#include "exporter/vtk_writer.hpp"
#include "solver/lie/se3.hpp"

namespace rf::exporter {

void write_modes_table(const std::filesystem::path& path, const solver::ModalResult& r) {
  AtomicFile file(path);
  std::ostream& os = file.stream();
  os << "mode,kind,frequency,angular_frequency,growth_rate,eigenvalue,damping_ratio,damped_frequency,"
        "damped_angular_frequency,natural_angular_frequency,overdamped,modal_mass,modal_inertia,participation_x,"
        "participation_y,participation_z,participation_rx,participation_ry,participation_rz,effective_mass_x,"
        "effective_mass_y,effective_mass_z,effective_mass_rx,effective_mass_ry,effective_mass_rz\n";
  for (size_t i = 0; i < r.modes.size(); ++i) {
    const solver::Mode& m = r.modes[i];
    os << i + 1 << ',' << solver::mode_kind_name(m.kind) << ',' << m.frequency << ',' << m.angular_frequency << ','
       << m.growth_rate << ',' << m.eigenvalue << ',' << m.damping_ratio << ',' << m.damped_frequency << ','
       << m.damped_angular_frequency << ',' << m.natural_angular_frequency << ',' << (m.overdamped ? 1 : 0) << ','
       << m.modal_mass << ',' << m.modal_inertia;
    for (int k = 0; k < 6; ++k) os << ',' << m.participation[k];
    for (int k = 0; k < 6; ++k) os << ',' << m.effective_mass[k];
    os << '\n';
  }
  file.commit();
}

void write_mode_shapes_table(const std::filesystem::path& path, const solver::Model& model,
                             const std::vector<SE3>& X_WN, const solver::ModalResult& r) {
  AtomicFile file(path);
  std::ostream& os = file.stream();
  os << "mode,node,ux,uy,uz,rx,ry,rz\n";
  for (size_t i = 0; i < r.modes.size(); ++i) {
    const std::vector<Vec6> u = world_mode_shape(X_WN, r.modes[i], 0.0);
    for (int n = 0; n < model.n_nodes; ++n) {
      os << i + 1 << ',' << model.node_name[n];
      for (int k = 0; k < 6; ++k) os << ',' << u[n][k];
      os << '\n';
    }
  }
  file.commit();
}

std::vector<Vec6> world_mode_shape(const std::vector<SE3>& X_WN, const solver::Mode& mode, double largest) {
  std::vector<Vec6> u(mode.shape.size());
  double max_translation = 0.0;
  for (size_t n = 0; n < mode.shape.size(); ++n) {
    const Mat3& R = X_WN[n].R;
    u[n] << R * mode.shape[n].head<3>(), R * mode.shape[n].tail<3>();
    max_translation = std::max(max_translation, u[n].head<3>().norm());
  }
  if (largest > 0.0 && max_translation > 0.0)
    for (Vec6& v : u) v *= largest / max_translation;
  return u;
}

void write_mode_series(const std::filesystem::path& out, const solver::Model& model, const std::vector<SE3>& X_WN,
                       const solver::ModalResult& r) {
  ensure_directory(out / "vtk");
  std::vector<float> points;
  for (int n = 0; n < model.n_nodes; ++n)
    for (int k = 0; k < 3; ++k) points.push_back(static_cast<float>(X_WN[n].p[k]));
  std::vector<std::int32_t> conn, offsets;
  std::vector<std::uint8_t> types;
  for (int e = 0; e < model.n_elements; ++e) {
    conn.push_back(model.elem_node_a[e]);
    conn.push_back(model.elem_node_b[e]);
    offsets.push_back(static_cast<std::int32_t>(conn.size()));
    types.push_back(3);  // VTK_LINE
  }
  std::vector<std::pair<double, std::string>> entries;
  for (size_t i = 0; i < r.modes.size(); ++i) {
    const std::vector<Vec6> u = world_mode_shape(X_WN, r.modes[i], 0.1 * model.characteristic_length);
    std::vector<float> displacement, rotation;
    for (const Vec6& v : u)
      for (int k = 0; k < 3; ++k) {
        displacement.push_back(static_cast<float>(v[k]));
        rotation.push_back(static_cast<float>(v[3 + k]));
      }
    VtuPiece piece;
    piece.n_points = static_cast<std::size_t>(model.n_nodes);
    piece.points = points.data();
    piece.n_cells = types.size();
    piece.connectivity = conn.data();
    piece.offsets = offsets.data();
    piece.types = types.data();
    piece.point_data.push_back({"displacement", "Float32", 3, displacement.data(), u.size(), {}, nullptr});
    piece.point_data.push_back({"rotation", "Float32", 3, rotation.data(), u.size(), {}, nullptr});
    piece.field_data = {{"TimeValue", static_cast<double>(i + 1)}, {"frequency", r.modes[i].frequency}};
    const std::string file = frame_file_name("vtk/modes_", static_cast<int>(i + 1), ".vtu");
    write_vtu(out / file, piece);
    entries.emplace_back(static_cast<double>(i + 1), file);
  }
  write_pvd(out / "modes.pvd", entries);
}

double mode_amplitude(const solver::Mode& mode, double largest, double largest_rotation) {
  double u = 0.0, w = 0.0;
  for (const Vec6& v : mode.shape) {
    u = std::max(u, v.head<3>().norm());
    w = std::max(w, v.tail<3>().norm());
  }
  double a = u > 0.0 ? largest / u : INFINITY;
  if (w > 0.0) a = std::min(a, largest_rotation / w);
  return std::isfinite(a) ? a : 0.0;
}

std::vector<SE3> displaced_poses(const std::vector<SE3>& X_WN, const solver::Mode& mode, double a) {
  std::vector<SE3> X(X_WN.size());
  for (std::size_t n = 0; n < X.size(); ++n) X[n] = X_WN[n] * lie::exp_se3(a * mode.shape[n]);
  return X;
}

std::string mode_animation_file(int mode, int count) {
  const int digits = std::max(2, static_cast<int>(std::to_string(count).size()));
  char name[32];
  std::snprintf(name, sizeof name, "modes/mode_%0*d.glb", digits, mode);
  return name;
}

void write_mode_animations(const std::filesystem::path& out, const solver::Model& model, const std::vector<SE3>& X_WN,
                           const solver::ModalResult& r, const Skin& skin, int frames, double cycle_seconds) {
  if (skin.parts.empty() || r.modes.empty()) return;
  ensure_directory(out / "modes");
  std::vector<std::string> names;
  std::vector<const std::vector<std::array<std::uint32_t, 3>>*> F;
  std::vector<std::vector<Eigen::Vector3f>> ref;
  for (const SkinPart& part : skin.parts) {
    names.push_back(part.name);
    F.push_back(&part.F);
    std::vector<Eigen::Vector3f> x(part.X_ref.size());
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = part.X_ref[i].cast<float>();
    ref.push_back(std::move(x));
  }
  ElementFrames ef;
  std::vector<std::vector<Eigen::Vector3f>> positions(skin.parts.size());
  const int count = static_cast<int>(r.modes.size());
  for (int i = 0; i < count; ++i) {
    const solver::Mode& mode = r.modes[i];
    const double a = mode_amplitude(mode, 0.1 * model.characteristic_length);
    GltfAnimationWriter animation(out / mode_animation_file(i + 1, count), names, F, ref, frames + 1);
    for (int k = 0; k <= frames; ++k) {
      const double phase = static_cast<double>(k) / frames;
      const std::vector<SE3> X = displaced_poses(X_WN, mode, a * std::sin(2.0 * M_PI * phase));
      compute_element_frames(model, X, ef);
      for (std::size_t p = 0; p < skin.parts.size(); ++p) place_part(skin.parts[p], X, ef, positions[p]);
      animation.add_frame(phase, positions);
    }
    animation.finish(frames + 1, cycle_seconds);
  }
}

}  // namespace rf::exporter
