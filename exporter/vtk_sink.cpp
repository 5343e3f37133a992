// exporter/vtk_sink.cpp — ParaView series of a run, one .vtu per stored frame and a .pvd per series.
#include "exporter/vtk_sink.hpp"

#include <cmath>

#include "exporter/vtk_writer.hpp"
#include "solver/lie/so3.hpp"

namespace rf::exporter {
namespace {

BeamStations beam_stations(const solver::Model& m) {
  BeamStations st;
  for (int b = 0; b < static_cast<int>(m.beam_name.size()); ++b) {
    const int adr = m.beam_elem_adr[b], num = m.beam_elem_num[b];
    if (num <= 0) continue;
    const auto first = static_cast<std::int32_t>(st.elem.size());
    double arc = 0.0;
    for (int k = 0; k <= num; ++k) {
      const int e = adr + std::min(k, num - 1);
      st.elem.push_back(e);
      st.s.push_back(k == num ? 1.0 : 0.0);
      st.arc.push_back(arc);
      st.beam.push_back(b);
      if (k < num) arc += m.elem_length[e];
    }
    for (int k = 0; k < num; ++k) {
      st.conn.push_back(first + k);
      st.conn.push_back(first + k + 1);
      st.offsets.push_back(static_cast<std::int32_t>(st.conn.size()));
      st.types.push_back(3);  // VTK_LINE
    }
  }
  ElementFrames ef0;
  compute_element_frames(m, m.node_X0, ef0);
  for (std::size_t i = 0; i < st.elem.size(); ++i) {
    const SE3 H = element_frame(ef0, st.elem[i], st.s[i]);
    st.p0.push_back(H.p);
    st.R0.push_back(H.R);
  }
  return st;
}

// Point data of the stations: positions, displacements, rotation vectors, arc lengths and world-frame rates.
struct StationArrays {
  std::vector<float> pts, disp, rot, arc, vel, omega, acc, alpha;
};

StationArrays station_arrays(const solver::Model& m, const BeamStations& st, const Frame& frame) {
  const FrameData& f = frame.data;
  const std::vector<SE3>& X = *f.X_WN;
  const std::size_t ns = st.elem.size();
  StationArrays a;
  a.pts.resize(3 * ns), a.disp.resize(3 * ns), a.rot.resize(3 * ns), a.arc.resize(ns);
  if (f.velocity) a.vel.resize(3 * ns), a.omega.resize(3 * ns);
  if (f.acceleration) a.acc.resize(3 * ns), a.alpha.resize(3 * ns);
  for (std::size_t i = 0; i < ns; ++i) {
    const int e = st.elem[i];
    const SE3 H = element_frame(frame.element_frames, e, st.s[i]);
    const Vec3 u = H.p - st.p0[i];
    const Vec3 r = lie::log_so3(H.R * st.R0[i].transpose());
    a.arc[i] = static_cast<float>(st.arc[i]);
    // Velocities of the station from its node's body-frame twist [v; w]: R (v + w x p_offset), R w.
    // (Accelerations likewise, without the centripetal term w x (w x p_offset), zero for plain beams.)
    const bool at_b = st.s[i] == 1.0;
    const int node = at_b ? m.elem_node_b[e] : m.elem_node_a[e];
    const Vec3 off = (at_b ? m.elem_X_NB[e] : m.elem_X_NA[e]).p;
    for (int k = 0; k < 3; ++k) {
      a.pts[3 * i + k] = static_cast<float>(H.p[k]);
      a.disp[3 * i + k] = static_cast<float>(u[k]);
      a.rot[3 * i + k] = static_cast<float>(r[k]);
    }
    auto twist = [&](const Vec6& t, std::vector<float>& lin, std::vector<float>& ang) {
      const Vec3 l = X[node].R * (t.head<3>() + t.tail<3>().cross(off)), w = X[node].R * t.tail<3>();
      for (int k = 0; k < 3; ++k) lin[3 * i + k] = static_cast<float>(l[k]), ang[3 * i + k] = static_cast<float>(w[k]);
    };
    if (f.velocity) twist((*f.velocity)[node], a.vel, a.omega);
    if (f.acceleration) twist((*f.acceleration)[node], a.acc, a.alpha);
  }
  return a;
}

// Element quantities: exact per cell (c_*); at points (p_*) the mean of the adjacent elements of the beam.
struct ElementArrays {
  std::vector<float> c_eps, c_kap, c_force, c_moment, c_sa, c_sb, c_smax;
  std::vector<std::int32_t> c_beam;
  std::vector<float> p_eps, p_kap, p_force, p_moment, p_sa, p_sb, p_smax;
};

void fill_cells(const solver::Model& m, const std::vector<SectionGeometry>& geometry, const FrameData& f,
                ElementArrays& a) {
  const std::size_t ne = static_cast<std::size_t>(m.n_elements);
  for (std::size_t e = 0; e < ne; ++e) {
    const Vec6& eps = (*f.elem_strain)[e];
    const Vec6& s = (*f.elem_stress)[e];
    const SectionGeometry& g = geometry[m.elem_beam[e]];
    const double sa = s[0] / g.area;
    const double sb = g.round ? std::hypot(s[4], s[5]) * g.c_y / g.I_y
                              : std::abs(s[4]) * g.c_z / g.I_y + std::abs(s[5]) * g.c_y / g.I_z;
    for (int k = 0; k < 3; ++k) {
      a.c_eps[3 * e + k] = static_cast<float>(eps[k]);
      a.c_kap[3 * e + k] = static_cast<float>(eps[3 + k]);
      a.c_force[3 * e + k] = static_cast<float>(s[k]);
      a.c_moment[3 * e + k] = static_cast<float>(s[3 + k]);
    }
    a.c_sa[e] = static_cast<float>(sa);
    a.c_sb[e] = static_cast<float>(sb);
    a.c_smax[e] = static_cast<float>(std::abs(sa) + sb);
    a.c_beam[e] = m.elem_beam[e];
  }
}

void average_to_points(const BeamStations& st, ElementArrays& a) {
  const std::size_t ns = st.elem.size();
  std::vector<float> weight(ns, 0.0f);
  for (std::size_t c = 0; c < st.types.size(); ++c) {
    const int e = st.elem[st.conn[2 * c]];
    for (int end = 0; end < 2; ++end) {
      const std::size_t i = static_cast<std::size_t>(st.conn[2 * c + end]);
      weight[i] += 1.0f;
      for (int k = 0; k < 3; ++k) {
        a.p_eps[3 * i + k] += a.c_eps[3 * e + k];
        a.p_kap[3 * i + k] += a.c_kap[3 * e + k];
        a.p_force[3 * i + k] += a.c_force[3 * e + k];
        a.p_moment[3 * i + k] += a.c_moment[3 * e + k];
      }
      a.p_sa[i] += a.c_sa[e];
      a.p_sb[i] += a.c_sb[e];
      a.p_smax[i] += a.c_smax[e];
    }
  }
  for (std::size_t i = 0; i < ns; ++i) {
    const float w = weight[i] > 0 ? 1.0f / weight[i] : 0.0f;
    for (int k = 0; k < 3; ++k)
      a.p_eps[3 * i + k] *= w, a.p_kap[3 * i + k] *= w, a.p_force[3 * i + k] *= w, a.p_moment[3 * i + k] *= w;
    a.p_sa[i] *= w, a.p_sb[i] *= w, a.p_smax[i] *= w;
  }
}

ElementArrays element_arrays(const solver::Model& m, const std::vector<SectionGeometry>& geometry,
                             const BeamStations& st, const FrameData& f) {
  const std::size_t ne = static_cast<std::size_t>(m.n_elements), ns = st.elem.size();
  ElementArrays a;
  for (auto* v : {&a.c_eps, &a.c_kap, &a.c_force, &a.c_moment}) v->resize(3 * ne);
  for (auto* v : {&a.c_sa, &a.c_sb, &a.c_smax}) v->resize(ne);
  a.c_beam.resize(ne);
  for (auto* v : {&a.p_eps, &a.p_kap, &a.p_force, &a.p_moment}) v->assign(3 * ns, 0.0f);
  for (auto* v : {&a.p_sa, &a.p_sb, &a.p_smax}) v->assign(ns, 0.0f);
  if (f.elem_strain && f.elem_stress) {
    fill_cells(m, geometry, f, a);
    average_to_points(st, a);
  }
  return a;
}

}  // namespace

void VtkSink::begin(const SinkContext& run) {
  run_ = &run;
  const solver::Model& m = run.model;
  for (int b = 0; b < static_cast<int>(m.beam_name.size()); ++b)
    beam_geometry_.push_back(section_geometry(m, b,
                                              b < static_cast<int>(run.options.beam_sections.size())
                                                  ? run.options.beam_sections[b]
                                                  : BeamSection{}));
  stations_ = beam_stations(m);
  if (run.surfaces) begin_surfaces(*run.surfaces->skin);
  if (!stations_.elem.empty() || run.surfaces) ensure_directory(run.out / "vtk");
}

void VtkSink::begin_surfaces(const Skin& skin) {
  std::int32_t base = 0;
  for (std::size_t p = 0; p < skin.parts.size(); ++p) {
    const SkinPart& part = skin.parts[p];
    for (const auto& t : part.F) {
      for (int k = 0; k < 3; ++k) surf_conn_.push_back(base + static_cast<std::int32_t>(t[k]));
      surf_offsets_.push_back(static_cast<std::int32_t>(surf_conn_.size()));
      surf_types_.push_back(5);  // VTK_TRIANGLE
      surf_part_cell_.push_back(static_cast<std::int32_t>(p));
    }
    for (const auto& v : part.X_ref) {
      for (int k = 0; k < 3; ++k) surf_ref_.push_back(static_cast<float>(v[k]));
      surf_part_point_.push_back(static_cast<std::int32_t>(p));
    }
    base += static_cast<std::int32_t>(part.X_ref.size());
  }
}

void VtkSink::on_frame(const Frame& frame) {
  if (!stations_.elem.empty()) write_beams(frame);
  if (run_->surfaces && !run_->surfaces->skin->parts.empty()) write_surfaces(frame);
}

void VtkSink::write_beams(const Frame& frame) {
  const solver::Model& m = run_->model;
  const FrameData& f = frame.data;
  const std::size_t ns = stations_.elem.size(), ne = static_cast<std::size_t>(m.n_elements);
  const StationArrays s = station_arrays(m, stations_, frame);
  const ElementArrays el = element_arrays(m, beam_geometry_, stations_, f);
  std::vector<std::int32_t> p_beam(stations_.beam.begin(), stations_.beam.end());
  VtuPiece pc;
  pc.n_points = ns;
  pc.points = s.pts.data();
  pc.n_cells = stations_.types.size();
  pc.connectivity = stations_.conn.data();
  pc.offsets = stations_.offsets.data();
  pc.types = stations_.types.data();
  pc.field_data = {{"TimeValue", f.time}};
  const std::vector<std::string> sc = {"axial", "shear_y", "shear_z"}, rc = {"twist", "curvature_y", "curvature_z"},
                                 fc = {"N", "V_y", "V_z"}, mc = {"T", "M_y", "M_z"};
  pc.point_data = {{"displacement", "Float32", 3, s.disp.data(), ns, {}},
                   {"rotation", "Float32", 3, s.rot.data(), ns, {}},
                   {"arc_length", "Float32", 1, s.arc.data(), ns, {}},
                   {"beam", "Int32", 1, p_beam.data(), ns, {}}};
  if (f.velocity) {
    pc.point_data.push_back({"velocity", "Float32", 3, s.vel.data(), ns, {}});
    pc.point_data.push_back({"angular_velocity", "Float32", 3, s.omega.data(), ns, {}});
  }
  if (f.acceleration) {
    pc.point_data.push_back({"acceleration", "Float32", 3, s.acc.data(), ns, {}});
    pc.point_data.push_back({"angular_acceleration", "Float32", 3, s.alpha.data(), ns, {}});
  }
  if (f.elem_strain && f.elem_stress) {
    auto both = [&](const char* name, int nc, const std::vector<float>& pd, const std::vector<float>& cd,
                    const std::vector<std::string>& comp) {
      pc.point_data.push_back({name, "Float32", nc, pd.data(), ns, comp});
      pc.cell_data.push_back({name, "Float32", nc, cd.data(), ne, comp});
    };
    both("strain", 3, el.p_eps, el.c_eps, sc);
    both("curvature", 3, el.p_kap, el.c_kap, rc);
    both("section_force", 3, el.p_force, el.c_force, fc);
    both("section_moment", 3, el.p_moment, el.c_moment, mc);
    both("axial_stress", 1, el.p_sa, el.c_sa, {});
    both("bending_stress", 1, el.p_sb, el.c_sb, {});
    both("max_stress", 1, el.p_smax, el.c_smax, {});
    pc.cell_data.push_back({"beam", "Int32", 1, el.c_beam.data(), ne, {}});
  }
  const std::string name = frame_file_name("vtk/beams_", f.step, ".vtu");
  write_vtu(run_->out / name, pc);
  pvd_beams_.emplace_back(f.time, name);
}

void VtkSink::write_surfaces(const Frame& frame) {
  const std::size_t nv = surf_ref_.size() / 3;
  std::vector<float>& pts = surf_points_;
  std::vector<float>& disp = surf_displacement_;
  pts.resize(3 * nv), disp.resize(3 * nv);
  std::size_t i = 0;
  for (const auto& pos : run_->surfaces->positions)
    for (const auto& v : pos) {
      for (int k = 0; k < 3; ++k) pts[3 * i + k] = v[k], disp[3 * i + k] = v[k] - surf_ref_[3 * i + k];
      ++i;
    }
  VtuPiece pc;
  pc.n_points = nv;
  pc.points = pts.data();
  pc.n_cells = surf_types_.size();
  pc.connectivity = surf_conn_.data();
  pc.offsets = surf_offsets_.data();
  pc.types = surf_types_.data();
  pc.field_data = {{"TimeValue", frame.data.time}};
  // Two thirds of a surface file (cells, part numbers) are the same in every frame: compressed once, copied.
  if (surf_zlib_.empty()) {
    auto z = [](const auto& v) { return zlib_blocks(v.data(), v.size() * sizeof(v[0]), 6); };
    surf_zlib_ = {z(surf_conn_), z(surf_offsets_), z(surf_types_), z(surf_part_point_), z(surf_part_cell_)};
  }
  pc.zlib = true;
  pc.connectivity_zlib = &surf_zlib_[0];
  pc.offsets_zlib = &surf_zlib_[1];
  pc.types_zlib = &surf_zlib_[2];
  pc.point_data = {{"displacement", "Float32", 3, disp.data(), nv, {}},
                   {"part", "Int32", 1, surf_part_point_.data(), nv, {}, &surf_zlib_[3]}};
  pc.cell_data = {{"part", "Int32", 1, surf_part_cell_.data(), pc.n_cells, {}, &surf_zlib_[4]}};
  const std::string name = frame_file_name("vtk/surfaces_", frame.data.step, ".vtu");
  write_vtu(run_->out / name, pc);
  pvd_surfaces_.emplace_back(frame.data.time, name);
}

void VtkSink::finish(const RunSummary&) {
  if (!pvd_beams_.empty()) write_pvd(run_->out / "beams.pvd", pvd_beams_);
  if (!pvd_surfaces_.empty()) write_pvd(run_->out / "surfaces.pvd", pvd_surfaces_);
}

}  // namespace rf::exporter
