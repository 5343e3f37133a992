// exporter/result_writer.cpp — the output folder of a run.
#include "exporter/result_writer.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "exporter/gltf_writer.hpp"
#include "exporter/mesh_writer.hpp"
#include "exporter/report.hpp"
#include "exporter/svg_to_png.hpp"
#include "exporter/vtk_writer.hpp"
#include "solver/lie/so3.hpp"

namespace rf::exporter {
namespace {

std::string frame_name(const char* prefix, int step, const std::string& ext) {
  char b[64];
  std::snprintf(b, sizeof b, "%s%06d%s", prefix, step, ext.c_str());
  return b;
}

Quat quat_of(const Mat3& R) {
  Quat q(R);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  return q;
}

// File-name-safe version of a part or point name.
std::string safe(const std::string& s) {
  std::string r;
  for (char c : s) r += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  return r;
}

}  // namespace

struct ResultWriter::Extra {
  std::shared_ptr<const Skin> skin;
  ElementFrames ef;
  std::vector<std::vector<Eigen::Vector3f>> positions;  // (parts) placed vertices of the current frame
  std::unique_ptr<AtomicFile> stations, points_csv, reactions_csv;
  std::vector<int> point_index;                         // into model.points
  // ---- ParaView
  std::vector<std::pair<double, std::string>> pvd_beams, pvd_surfaces;
  std::vector<std::int32_t> beam_conn, beam_offsets, surf_conn, surf_offsets, surf_part_point, surf_part_cell;
  std::vector<std::uint8_t> beam_types, surf_types;
  std::vector<float> surf_points, surf_displacement;  // per frame, kept so the buffers are not faulted in anew
  std::vector<std::string> surf_zlib;  // surf_conn, _offsets, _types, _part_point, _part_cell in zlib_blocks form
  std::vector<int> station_elem;                        // (stations) element whose frame is used
  std::vector<double> station_s, station_arc;           // (stations) 0 or 1 along it; arc length along the beam
  std::vector<int> station_beam;
  std::vector<Vec3> station_p0;
  std::vector<Mat3> station_R0;
  std::vector<SectionGeometry> beam_geometry;
  std::vector<float> surf_ref;                          // 3 #V, all parts
  // ---- animation and meshes
  std::unique_ptr<GltfAnimationWriter> animation;
  // ---- history for the report
  std::vector<double> times;
  std::vector<std::vector<Vec3>> point_u;               // (frames) x (points) displacement
  std::vector<SE3> last_X;
  std::vector<Vec6> last_strain, last_stress;
  int last_step = -1;
  double last_time = 0.0;
  bool have_last_mesh = false;
};

ResultWriter::ResultWriter(const solver::Model& model, const std::filesystem::path& out_dir,
                           const WriterOptions& options)
    : model_(model), out_(out_dir), options_(options), extra_(std::make_unique<Extra>()) {
  for (const auto& f : options_.mesh_formats) {
    bool known = false;
    for (const auto& k : mesh_formats()) known |= (k == f);
    if (!known) throw std::invalid_argument("unknown mesh format '" + f + "'");
  }
  Extra& x = *extra_;
  const solver::Model& m = model_;
  ensure_directory(out_);
  ensure_directory(out_ / "tables");
  if (options_.contract_tables) {
    nodes_ = std::make_unique<NodeTableWriter>(out_ / "tables" / "nodes.csv", options_.dynamics);
    elements_ = std::make_unique<ElementTableWriter>(out_ / "tables" / "elements.csv");
  }
  if (options_.tables) {
    x.stations = std::make_unique<AtomicFile>(out_ / "tables" / "stations.csv");
    x.stations->stream() << "step,time,beam,element,station,s,x,y,z,N,V_y,V_z,T,M_y,M_z\n";
    x.points_csv = std::make_unique<AtomicFile>(out_ / "tables" / "points.csv");
    x.points_csv->stream() << "step,time,point,x,y,z,ux,uy,uz,qw,qx,qy,qz"
                           << (options_.dynamics ? ",vx,vy,vz,ax,ay,az" : "") << "\n";
  }
  // Points for points.csv and the plots.
  if (!options_.points.empty()) {
    for (const auto& name : options_.points)
      for (int k = 0; k < static_cast<int>(m.points.size()); ++k)
        if (m.points[k].name == name) x.point_index.push_back(k);
  } else {
    for (int k = 0; k < static_cast<int>(m.points.size()); ++k) {
      const std::string& n = m.points[k].name;
      const bool beam_end = (n.size() > 6 && n.compare(n.size() - 6, 6, ".start") == 0) ||
                            (n.size() > 4 && n.compare(n.size() - 4, 4, ".end") == 0);
      bool body = false;
      for (const auto& b : m.body_name) body |= (b == n);
      if (beam_end || body) x.point_index.push_back(k);
    }
  }
  // Stations of the beam centrelines: each element's start, and the end of each beam's last element.
  for (int b = 0; b < static_cast<int>(m.beam_name.size()); ++b) {
    x.beam_geometry.push_back(section_geometry(
        m, b, b < static_cast<int>(options_.beam_sections.size()) ? options_.beam_sections[b] : BeamSection{}));
    const int adr = m.beam_elem_adr[b], num = m.beam_elem_num[b];
    if (num <= 0) continue;
    const auto first = static_cast<std::int32_t>(x.station_elem.size());
    double arc = 0.0;
    for (int k = 0; k <= num; ++k) {
      const int e = adr + std::min(k, num - 1);
      x.station_elem.push_back(e);
      x.station_s.push_back(k == num ? 1.0 : 0.0);
      x.station_arc.push_back(arc);
      x.station_beam.push_back(b);
      if (k < num) arc += m.elem_length[e];
    }
    for (int k = 0; k < num; ++k) {
      x.beam_conn.push_back(first + k);
      x.beam_conn.push_back(first + k + 1);
      x.beam_offsets.push_back(static_cast<std::int32_t>(x.beam_conn.size()));
      x.beam_types.push_back(3);  // VTK_LINE
    }
  }
  ElementFrames ef0;
  compute_element_frames(m, m.node_X0, ef0);
  for (std::size_t i = 0; i < x.station_elem.size(); ++i) {
    const SE3 H = element_frame(ef0, x.station_elem[i], x.station_s[i]);
    x.station_p0.push_back(H.p);
    x.station_R0.push_back(H.R);
  }
  // Surfaces.
  const bool need_surfaces = options_.surfaces && (options_.vtk || options_.animation || options_.report ||
                                                   !options_.mesh_formats.empty());
  if (need_surfaces) {
    x.skin = options_.skin ? options_.skin
                           : std::make_shared<const Skin>(default_skin(m, options_.beam_sections,
                                                                       options_.surface_segments,
                                                                       options_.rings_per_element));
    if (options_.save_skin) {
      ensure_directory(out_ / "geometry");
      save_skin(out_ / "geometry" / "skin.rfskin", *x.skin);
    }
    std::int32_t base = 0;
    for (std::size_t p = 0; p < x.skin->parts.size(); ++p) {
      const SkinPart& part = x.skin->parts[p];
      for (const auto& t : part.F) {
        for (int k = 0; k < 3; ++k) x.surf_conn.push_back(base + static_cast<std::int32_t>(t[k]));
        x.surf_offsets.push_back(static_cast<std::int32_t>(x.surf_conn.size()));
        x.surf_types.push_back(5);  // VTK_TRIANGLE
        x.surf_part_cell.push_back(static_cast<std::int32_t>(p));
      }
      for (const auto& v : part.X_ref) {
        for (int k = 0; k < 3; ++k) x.surf_ref.push_back(static_cast<float>(v[k]));
        x.surf_part_point.push_back(static_cast<std::int32_t>(p));
      }
      base += static_cast<std::int32_t>(part.X_ref.size());
    }
    x.positions.resize(x.skin->parts.size());
    if (options_.animation && !x.skin->parts.empty()) {
      std::vector<std::string> names;
      std::vector<const std::vector<std::array<std::uint32_t, 3>>*> F;
      std::vector<std::vector<Eigen::Vector3f>> ref;
      for (const auto& part : x.skin->parts) {
        names.push_back(part.name);
        F.push_back(&part.F);
        std::vector<Eigen::Vector3f> r(part.X_ref.size());
        for (std::size_t i = 0; i < r.size(); ++i) r[i] = part.X_ref[i].cast<float>();
        ref.push_back(std::move(r));
      }
      x.animation = std::make_unique<GltfAnimationWriter>(out_ / "animation.glb", names, F, std::move(ref),
                                                          options_.animation_max_frames);
    }
  }
  if (options_.vtk && (!x.station_elem.empty() || x.skin)) ensure_directory(out_ / "vtk");
  for (const auto& f : options_.mesh_formats) ensure_directory(out_ / "meshes" / f);
}

ResultWriter::~ResultWriter() = default;

const Skin& ResultWriter::skin() const {
  static const Skin empty;
  return extra_->skin ? *extra_->skin : empty;
}

void ResultWriter::write_frame(const FrameData& f, bool last) {
  if (!(options_.all_steps || last || f.step == 0)) return;
  Extra& x = *extra_;
  const solver::Model& m = model_;
  const std::vector<SE3>& X = *f.X_WN;
  const bool have_elem = f.elem_strain && f.elem_stress;
  if (nodes_) nodes_->write_step(f.step, f.time, m, X, f.velocity, f.acceleration);
  if (have_elem && elements_) elements_->write_step(f.step, f.time, m, *f.elem_strain, *f.elem_stress);
  compute_element_frames(m, X, x.ef);

  // ---- tables
  if (x.stations && have_elem) {
    std::ostream& os = x.stations->stream();
    for (int b = 0; b < static_cast<int>(m.beam_name.size()); ++b) {
      double arc = 0.0;
      for (int k = 0; k < m.beam_elem_num[b]; ++k) {
        const int e = m.beam_elem_adr[b] + k;
        for (int end = 0; end < 2; ++end) {
          const Vec3 p = element_frame(x.ef, e, end).p;
          os << f.step << ',' << f.time << ',' << m.beam_name[b] << ',' << k << ',' << (end ? "end" : "start") << ','
             << arc + end * m.elem_length[e] << ',' << p.x() << ',' << p.y() << ',' << p.z();
          for (int c = 0; c < 6; ++c) os << ',' << (*f.elem_stress)[e][c];
          os << '\n';
        }
        arc += m.elem_length[e];
      }
    }
  }
  std::vector<Vec3> u_points;
  for (int k : x.point_index) {
    const auto& pt = m.points[k];
    const SE3 P = solver::point_pose(m, X, pt), P0 = solver::point_pose(m, m.node_X0, pt);
    const Vec3 u = P.p - P0.p;
    u_points.push_back(u);
    if (x.points_csv) {
      const Quat q = quat_of(P.R);
      x.points_csv->stream() << f.step << ',' << f.time << ',' << pt.name << ',' << P.p.x() << ',' << P.p.y() << ','
                             << P.p.z() << ',' << u.x() << ',' << u.y() << ',' << u.z() << ',' << q.w() << ','
                             << q.x() << ',' << q.y() << ',' << q.z();
      if (options_.dynamics) {
        if (f.velocity && f.acceleration) {
          const PointMotion pm =
              point_motion(X[pt.node], (*f.velocity)[pt.node], (*f.acceleration)[pt.node], pt.X_NP.p);
          x.points_csv->stream() << ',' << pm.velocity.x() << ',' << pm.velocity.y() << ',' << pm.velocity.z() << ','
                                 << pm.acceleration.x() << ',' << pm.acceleration.y() << ',' << pm.acceleration.z();
        } else {
          x.points_csv->stream() << ",,,,,,";
        }
      }
      x.points_csv->stream() << '\n';
    }
  }
  x.times.push_back(f.time);
  x.point_u.push_back(std::move(u_points));

  // ---- surfaces
  if (x.skin)
    for (std::size_t p = 0; p < x.skin->parts.size(); ++p) place_part(x.skin->parts[p], X, x.ef, x.positions[p]);

  // ---- ParaView
  if (options_.vtk && !x.station_elem.empty()) {
    const std::size_t ns = x.station_elem.size();
    std::vector<float> pts(3 * ns), disp(3 * ns), rot(3 * ns), arc(ns);
    std::vector<float> vel, omega, acc, alpha;
    if (f.velocity) vel.resize(3 * ns), omega.resize(3 * ns);
    if (f.acceleration) acc.resize(3 * ns), alpha.resize(3 * ns);
    for (std::size_t i = 0; i < ns; ++i) {
      const int e = x.station_elem[i];
      const SE3 H = element_frame(x.ef, e, x.station_s[i]);
      const Vec3 u = H.p - x.station_p0[i];
      const Vec3 r = lie::log_so3(H.R * x.station_R0[i].transpose());
      arc[i] = static_cast<float>(x.station_arc[i]);
      // Velocities of the station from its node's body-frame twist [v; w]: R (v + w x p_offset), R w.
      // (Accelerations likewise, without the centripetal term w x (w x p_offset), zero for plain beams.)
      const bool at_b = x.station_s[i] == 1.0;
      const int node = at_b ? m.elem_node_b[e] : m.elem_node_a[e];
      const Vec3 off = (at_b ? m.elem_X_NB[e] : m.elem_X_NA[e]).p;
      for (int k = 0; k < 3; ++k) {
        pts[3 * i + k] = static_cast<float>(H.p[k]);
        disp[3 * i + k] = static_cast<float>(u[k]);
        rot[3 * i + k] = static_cast<float>(r[k]);
      }
      auto twist = [&](const Vec6& t, std::vector<float>& lin, std::vector<float>& ang) {
        const Vec3 l = X[node].R * (t.head<3>() + t.tail<3>().cross(off)), a = X[node].R * t.tail<3>();
        for (int k = 0; k < 3; ++k) lin[3 * i + k] = static_cast<float>(l[k]), ang[3 * i + k] = static_cast<float>(a[k]);
      };
      if (f.velocity) twist((*f.velocity)[node], vel, omega);
      if (f.acceleration) twist((*f.acceleration)[node], acc, alpha);
    }
    // Element quantities: exact per cell; at points the mean of the adjacent elements of the beam.
    const std::size_t ne = static_cast<std::size_t>(m.n_elements);
    std::vector<float> c_eps(3 * ne), c_kap(3 * ne), c_force(3 * ne), c_moment(3 * ne), c_sa(ne), c_sb(ne), c_smax(ne);
    std::vector<std::int32_t> c_beam(ne);
    std::vector<float> p_eps(3 * ns, 0.0f), p_kap(3 * ns, 0.0f), p_force(3 * ns, 0.0f), p_moment(3 * ns, 0.0f),
        p_sa(ns, 0.0f), p_sb(ns, 0.0f), p_smax(ns, 0.0f);
    if (have_elem) {
      for (std::size_t e = 0; e < ne; ++e) {
        const Vec6& eps = (*f.elem_strain)[e];
        const Vec6& s = (*f.elem_stress)[e];
        const SectionGeometry& g = x.beam_geometry[m.elem_beam[e]];
        const double sa = s[0] / g.area;
        const double sb = g.round ? std::hypot(s[4], s[5]) * g.c_y / g.I_y
                                  : std::abs(s[4]) * g.c_z / g.I_y + std::abs(s[5]) * g.c_y / g.I_z;
        for (int k = 0; k < 3; ++k) {
          c_eps[3 * e + k] = static_cast<float>(eps[k]);
          c_kap[3 * e + k] = static_cast<float>(eps[3 + k]);
          c_force[3 * e + k] = static_cast<float>(s[k]);
          c_moment[3 * e + k] = static_cast<float>(s[3 + k]);
        }
        c_sa[e] = static_cast<float>(sa);
        c_sb[e] = static_cast<float>(sb);
        c_smax[e] = static_cast<float>(std::abs(sa) + sb);
        c_beam[e] = m.elem_beam[e];
      }
      // Beam cells are in element order, station i and i+1 bound cell e.
      std::vector<float> weight(ns, 0.0f);
      std::size_t cell = 0;
      for (std::size_t c = 0; c < x.beam_types.size(); ++c, ++cell) {
        const int e = x.station_elem[x.beam_conn[2 * c]];
        for (int end = 0; end < 2; ++end) {
          const std::size_t i = static_cast<std::size_t>(x.beam_conn[2 * c + end]);
          weight[i] += 1.0f;
          for (int k = 0; k < 3; ++k) {
            p_eps[3 * i + k] += c_eps[3 * e + k];
            p_kap[3 * i + k] += c_kap[3 * e + k];
            p_force[3 * i + k] += c_force[3 * e + k];
            p_moment[3 * i + k] += c_moment[3 * e + k];
          }
          p_sa[i] += c_sa[e];
          p_sb[i] += c_sb[e];
          p_smax[i] += c_smax[e];
        }
      }
      for (std::size_t i = 0; i < ns; ++i) {
        const float w = weight[i] > 0 ? 1.0f / weight[i] : 0.0f;
        for (int k = 0; k < 3; ++k) p_eps[3 * i + k] *= w, p_kap[3 * i + k] *= w, p_force[3 * i + k] *= w, p_moment[3 * i + k] *= w;
        p_sa[i] *= w, p_sb[i] *= w, p_smax[i] *= w;
      }
    }
    std::vector<std::int32_t> p_beam(x.station_beam.begin(), x.station_beam.end());
    VtuPiece pc;
    pc.n_points = ns;
    pc.points = pts.data();
    pc.n_cells = x.beam_types.size();
    pc.connectivity = x.beam_conn.data();
    pc.offsets = x.beam_offsets.data();
    pc.types = x.beam_types.data();
    pc.field_data = {{"TimeValue", f.time}};
    const std::vector<std::string> sc = {"axial", "shear_y", "shear_z"}, rc = {"twist", "curvature_y", "curvature_z"},
                                   fc = {"N", "V_y", "V_z"}, mc = {"T", "M_y", "M_z"};
    pc.point_data = {{"displacement", "Float32", 3, disp.data(), ns, {}},
                     {"rotation", "Float32", 3, rot.data(), ns, {}},
                     {"arc_length", "Float32", 1, arc.data(), ns, {}},
                     {"beam", "Int32", 1, p_beam.data(), ns, {}}};
    if (f.velocity) {
      pc.point_data.push_back({"velocity", "Float32", 3, vel.data(), ns, {}});
      pc.point_data.push_back({"angular_velocity", "Float32", 3, omega.data(), ns, {}});
    }
    if (f.acceleration) {
      pc.point_data.push_back({"acceleration", "Float32", 3, acc.data(), ns, {}});
      pc.point_data.push_back({"angular_acceleration", "Float32", 3, alpha.data(), ns, {}});
    }
    if (have_elem) {
      auto both = [&](const char* name, int nc, const std::vector<float>& pd, const std::vector<float>& cd,
                      const std::vector<std::string>& comp) {
        pc.point_data.push_back({name, "Float32", nc, pd.data(), ns, comp});
        pc.cell_data.push_back({name, "Float32", nc, cd.data(), ne, comp});
      };
      both("strain", 3, p_eps, c_eps, sc);
      both("curvature", 3, p_kap, c_kap, rc);
      both("section_force", 3, p_force, c_force, fc);
      both("section_moment", 3, p_moment, c_moment, mc);
      both("axial_stress", 1, p_sa, c_sa, {});
      both("bending_stress", 1, p_sb, c_sb, {});
      both("max_stress", 1, p_smax, c_smax, {});
      pc.cell_data.push_back({"beam", "Int32", 1, c_beam.data(), ne, {}});
    }
    const std::string name = frame_name("vtk/beams_", f.step, ".vtu");
    write_vtu(out_ / name, pc);
    x.pvd_beams.emplace_back(f.time, name);
  }
  if (options_.vtk && x.skin && !x.skin->parts.empty()) {
    const std::size_t nv = x.surf_ref.size() / 3;
    std::vector<float>& pts = x.surf_points;
    std::vector<float>& disp = x.surf_displacement;
    pts.resize(3 * nv), disp.resize(3 * nv);
    std::size_t i = 0;
    for (const auto& pos : x.positions)
      for (const auto& v : pos) {
        for (int k = 0; k < 3; ++k) pts[3 * i + k] = v[k], disp[3 * i + k] = v[k] - x.surf_ref[3 * i + k];
        ++i;
      }
    VtuPiece pc;
    pc.n_points = nv;
    pc.points = pts.data();
    pc.n_cells = x.surf_types.size();
    pc.connectivity = x.surf_conn.data();
    pc.offsets = x.surf_offsets.data();
    pc.types = x.surf_types.data();
    pc.field_data = {{"TimeValue", f.time}};
    // Two thirds of a surface file (cells, part numbers) are the same in every frame: compressed once, copied.
    if (x.surf_zlib.empty()) {
      auto z = [](const auto& v) { return zlib_blocks(v.data(), v.size() * sizeof(v[0]), 6); };
      x.surf_zlib = {z(x.surf_conn), z(x.surf_offsets), z(x.surf_types), z(x.surf_part_point), z(x.surf_part_cell)};
    }
    pc.zlib = true;
    pc.connectivity_zlib = &x.surf_zlib[0];
    pc.offsets_zlib = &x.surf_zlib[1];
    pc.types_zlib = &x.surf_zlib[2];
    pc.point_data = {{"displacement", "Float32", 3, disp.data(), nv, {}},
                     {"part", "Int32", 1, x.surf_part_point.data(), nv, {}, &x.surf_zlib[3]}};
    pc.cell_data = {{"part", "Int32", 1, x.surf_part_cell.data(), pc.n_cells, {}, &x.surf_zlib[4]}};
    const std::string name = frame_name("vtk/surfaces_", f.step, ".vtu");
    write_vtu(out_ / name, pc);
    x.pvd_surfaces.emplace_back(f.time, name);
  }

  // ---- animation and meshes
  if (x.animation) x.animation->add_frame(f.time, x.positions);
  if (x.skin && !options_.meshes_last_frame_only) {
    std::vector<GltfMesh> meshes;
    for (std::size_t p = 0; p < x.skin->parts.size(); ++p)
      meshes.push_back({x.skin->parts[p].name, &x.skin->parts[p].F, &x.positions[p]});
    for (const auto& fmt : options_.mesh_formats)
      write_mesh_file(out_ / "meshes" / fmt / frame_name("frame_", f.step, mesh_extension(fmt)), fmt, meshes);
  }
  x.last_X = X;
  if (have_elem) x.last_strain = *f.elem_strain, x.last_stress = *f.elem_stress;
  x.last_step = f.step;
  x.last_time = f.time;
  x.have_last_mesh = static_cast<bool>(x.skin);
}

void ResultWriter::finish(const RunSummary& run_in) {
  Extra& x = *extra_;
  const solver::Model& m = model_;
  RunSummary run = run_in;
  if (run.model_hash.empty()) run.model_hash = file_content_hash(run.model_file);
  if (nodes_) nodes_->close();
  if (elements_) elements_->close();
  if (x.stations) x.stations->commit();
  if (x.points_csv) x.points_csv->commit();
  if (options_.tables) {
    AtomicFile f(out_ / "tables" / "reactions.csv");
    f.stream() << "step,time,point,node,Fx,Fy,Fz,Mx,My,Mz\n";
    if (run.reactions.size() == 6 * m.n_nodes && run.X_WN.size() == static_cast<std::size_t>(m.n_nodes))
      for (const auto& name : run.support_points)
        for (const auto& p : m.points)
          if (p.name == name) {
            const Mat3& R = run.X_WN[p.node].R;
            const Vec3 fo = R * run.reactions.segment<3>(6 * p.node), mo = R * run.reactions.segment<3>(6 * p.node + 3);
            f.stream() << x.last_step << ',' << x.last_time << ',' << name << ',' << m.node_name[p.node] << ','
                       << fo.x() << ',' << fo.y() << ',' << fo.z() << ',' << mo.x() << ',' << mo.y() << ',' << mo.z()
                       << '\n';
          }
    f.commit();
  }
  if (options_.vtk) {
    if (!x.pvd_beams.empty()) write_pvd(out_ / "beams.pvd", x.pvd_beams);
    if (!x.pvd_surfaces.empty()) write_pvd(out_ / "surfaces.pvd", x.pvd_surfaces);
  }
  const bool statics = run.analysis.empty() || run.analysis == "static";
  if (x.animation && x.animation->frame_count() > 0)
    x.animation->finish(options_.animation_max_frames, statics ? options_.animation_seconds : 1.0);
  x.animation.reset();
  if (x.skin && options_.meshes_last_frame_only && x.have_last_mesh) {
    std::vector<GltfMesh> meshes;
    for (std::size_t p = 0; p < x.skin->parts.size(); ++p)
      meshes.push_back({x.skin->parts[p].name, &x.skin->parts[p].F, &x.positions[p]});
    for (const auto& fmt : options_.mesh_formats)
      write_mesh_file(out_ / "meshes" / fmt / frame_name("frame_", x.last_step, mesh_extension(fmt)), fmt, meshes);
  }
  if (options_.report && x.last_step >= 0) {
    ensure_directory(out_ / "plots");
    const std::string xl = statics ? "load factor \u03bb [-]" : "time t [s]";
    std::ostringstream figs;
    auto add_fig = [&](const std::string& file, const std::string& svg) {
      write_file_atomically(out_ / "plots" / file, svg);
      figs << "<figure>" << svg << "<figcaption><a href=\"plots/" << html_escape(file) << "\">" << html_escape(file)
           << "</a>";
      if (options_.png_plots) {
        const std::string png = std::filesystem::path(file).replace_extension(".png").string();
        std::string bytes;
        try {
          bytes = svg_to_png(svg);
        } catch (const std::runtime_error& e) {
          throw OutputError("cannot write " + (out_ / "plots" / png).string() + ": " + e.what());
        }
        write_file_atomically(out_ / "plots" / png, bytes);
        figs << " <a href=\"plots/" << html_escape(png) << "\">PNG</a>";
      }
      figs << "</figcaption></figure>\n";
    };
    // Still of the deformed geometry at the last frame (at most ~20000 triangles drawn).
    StillScene still;
    if (x.skin) {
      std::size_t nt = x.skin->triangle_count();
      const std::size_t stride = std::max<std::size_t>(1, nt / 20000);
      for (std::size_t p = 0; p < x.skin->parts.size(); ++p)
        for (std::size_t t = 0; t < x.skin->parts[p].F.size(); t += stride)
          for (int k = 0; k < 3; ++k) still.tri_vertices.push_back(x.positions[p][x.skin->parts[p].F[t][k]]);
    }
    ElementFrames ef_last, ef0;
    compute_element_frames(m, x.last_X, ef_last);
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
    std::snprintf(cap, sizeof cap, "deformed geometry, step %d (%s %.4g); dashed: reference", x.last_step,
                  statics ? "load factor" : "t =", x.last_time);
    add_fig("deformed.svg", svg_still(still, cap));
    // Displacement of the output points against the load factor / time.
    for (std::size_t j = 0; j < x.point_index.size(); ++j) {
      PlotSeries ux{"u_x", {}, {}}, uy{"u_y", {}, {}}, uz{"u_z", {}, {}}, un{"|u|", {}, {}};
      for (std::size_t k = 0; k < x.times.size(); ++k) {
        const Vec3& u = x.point_u[k][j];
        for (PlotSeries* s : {&ux, &uy, &uz, &un}) s->x.push_back(x.times[k]);
        ux.y.push_back(u.x()), uy.y.push_back(u.y()), uz.y.push_back(u.z()), un.y.push_back(u.norm());
      }
      const std::string& pn = m.points[x.point_index[j]].name;
      add_fig("displacement_" + safe(pn) + ".svg",
              svg_line_plot("displacement of " + pn, xl, "displacement [m]", {ux, uy, uz, un}));
    }
    // Section forces and moments along each beam at the last frame (constant per element).
    if (x.last_stress.size() == static_cast<std::size_t>(m.n_elements))
      for (int b = 0; b < static_cast<int>(m.beam_name.size()); ++b) {
        std::vector<PlotSeries> F = {{"N", {}, {}}, {"V_y", {}, {}}, {"V_z", {}, {}}},
                                M = {{"T", {}, {}}, {"M_y", {}, {}}, {"M_z", {}, {}}};
        double arc = 0.0;
        for (int k = 0; k < m.beam_elem_num[b]; ++k) {
          const int e = m.beam_elem_adr[b] + k;
          for (double s : {arc, arc + m.elem_length[e]})
            for (int c = 0; c < 3; ++c) {
              F[c].x.push_back(s), F[c].y.push_back(x.last_stress[e][c]);
              M[c].x.push_back(s), M[c].y.push_back(x.last_stress[e][3 + c]);
            }
          arc += m.elem_length[e];
        }
        const std::string& bn = m.beam_name[b];
        add_fig("forces_" + safe(bn) + ".svg",
                svg_line_plot("section forces along " + bn + " (last frame, section axes)", "arc length s [m]",
                              "force [N]", F));
        add_fig("moments_" + safe(bn) + ".svg",
                svg_line_plot("section moments along " + bn + " (last frame, section axes)", "arc length s [m]",
                              "moment [N m]", M));
      }
    // The report page.
    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>rodforge: "
      << html_escape(m.title.empty() ? run.model_file : m.title) << "</title>\n<style>body{font-family:sans-serif;"
      << "margin:2em;max-width:1100px}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;"
      << "text-align:left}figure{display:inline-block;margin:0.5em}figcaption{font-size:small}</style></head><body>\n"
      << "<h1>" << html_escape(m.title.empty() ? "rodforge run" : m.title) << "</h1>\n<table>\n";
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
    if (!x.point_index.empty()) {
      h << "<h2>Points (last frame)</h2>\n<table><tr><th>point</th><th>x [m]</th><th>y [m]</th><th>z [m]</th>"
        << "<th>u_x [m]</th><th>u_y [m]</th><th>u_z [m]</th></tr>\n";
      for (std::size_t j = 0; j < x.point_index.size(); ++j) {
        const auto& pt = m.points[x.point_index[j]];
        const Vec3 p = solver::point_pose(m, x.last_X, pt).p, u = x.point_u.back()[j];
        h << "<tr><td>" << html_escape(pt.name) << "</td>";
        for (double v : {p.x(), p.y(), p.z(), u.x(), u.y(), u.z()}) h << "<td>" << std::setprecision(6) << v << "</td>";
        h << "</tr>\n";
      }
      h << "</table>\n";
    }
    h << "<h2>Figures</h2>\n" << figs.str()
      << "<h2>Files</h2>\n<ul><li><a href=\"summary.json\">summary.json</a></li><li><a href=\"tables/\">tables/</a> "
      << "(nodes, elements, stations, points, reactions)</li>"
      << (x.pvd_beams.empty() ? "" : "<li><a href=\"beams.pvd\">beams.pvd</a>, <a href=\"surfaces.pvd\">surfaces.pvd</a> (ParaView)</li>")
      << (options_.animation && x.skin ? "<li><a href=\"animation.glb\">animation.glb</a> (animated glTF)</li>" : "")
      << "</ul>\n</body></html>\n";
    write_file_atomically(out_ / "report.html", h.str());
  }
  write_summary(out_ / "summary.json", m, run);
}

}  // namespace rf::exporter
