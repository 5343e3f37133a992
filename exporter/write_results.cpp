// exporter/write_results.cpp — nodes.csv, elements.csv and summary.json.
#include "exporter/write_results.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

namespace rf::exporter {

Quat table_quaternion(const Mat3& R) {
  Quat q(R);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  return q;
}

std::string file_content_hash(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a, 64 bit
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 1099511628211ull;
    }
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return std::string("fnv1a64:") + hex;
}

std::string model_content_hash(const std::filesystem::path& model_file, const std::vector<std::string>& referenced) {
  std::string text = file_content_hash(model_file);
  if (referenced.empty()) return text;
  // The hash of the list "model hash, then each file's path (from the model's folder, so that the same model
  // elsewhere hashes the same) and hash", one per line. A file that cannot be read hashes as "".
  const std::filesystem::path folder = std::filesystem::absolute(model_file).parent_path();
  for (const std::string& f : referenced)
    text += "\n" + std::filesystem::path(f).lexically_relative(folder).string() + " " + file_content_hash(f);
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a, 64 bit, as file_content_hash
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return std::string("fnv1a64:") + hex;
}

PointMotion point_motion(const SE3& X, const Vec6& v, const Vec6& vdot, const Vec3& r) {
  const Vec3 lin = v.head<3>(), w = v.tail<3>();
  const Vec3 vel_body = lin + w.cross(r);
  PointMotion pm;
  pm.velocity = X.R * vel_body;
  pm.acceleration = X.R * (w.cross(vel_body) + vdot.head<3>() + vdot.tail<3>().cross(r));
  pm.angular_velocity = X.R * w;
  pm.angular_acceleration = X.R * vdot.tail<3>();
  return pm;
}

NodeTableWriter::NodeTableWriter(const std::filesystem::path& path, bool with_rates)
    : file_(path), with_rates_(with_rates) {
  file_.stream() << "step,time,node,x,y,z,qw,qx,qy,qz"
                 << (with_rates ? ",vx,vy,vz,wx,wy,wz,ax,ay,az,alpha_x,alpha_y,alpha_z" : "") << "\n";
}

void NodeTableWriter::write_step(int step, double time, const solver::Model& m, const std::vector<SE3>& X,
                                 const std::vector<Vec6>* v, const std::vector<Vec6>* vdot) {
  std::ostream& os = file_.stream();
  for (int n = 0; n < m.n_nodes; ++n) {
    const Quat q = table_quaternion(X[n].R);
    os << step << ',' << time << ',' << m.node_name[n] << ',' << X[n].p.x() << ',' << X[n].p.y() << ','
       << X[n].p.z() << ',' << q.w() << ',' << q.x() << ',' << q.y() << ',' << q.z();
    if (with_rates_) {
      if (v && vdot) {
        const PointMotion pm = point_motion(X[n], (*v)[n], (*vdot)[n], Vec3::Zero());
        for (const Vec3* c : {&pm.velocity, &pm.angular_velocity, &pm.acceleration, &pm.angular_acceleration})
          os << ',' << c->x() << ',' << c->y() << ',' << c->z();
      } else {
        os << ",,,,,,,,,,,,";
      }
    }
    os << '\n';
  }
}

void NodeTableWriter::close() { file_.commit(); }

ElementTableWriter::ElementTableWriter(const std::filesystem::path& path) : file_(path) {
  file_.stream() << "step,time,beam,element,axial_strain,shear_strain_y,shear_strain_z,twist,curvature_y,"
                    "curvature_z,N,V_y,V_z,T,M_y,M_z,fibre_strain_max,fibre_strain_min,fibre_stress_max,"
                    "fibre_stress_min\n";
}

FibreExtremes fibre_extremes(const solver::Model& m, int e, const Vec6& strain) {
  FibreExtremes x;
  const size_t k = static_cast<size_t>(e);
  if (k >= m.elem_fibre_num.size()) return x;  // a model compiled without fibres
  const double eps = strain[0], kappa_y = strain[4], kappa_z = strain[5];
  bool known = false;
  if (m.elem_fibre_radius[k] > 0.0) {  // round: the fibre on the bending plane's normal
    const double bend = m.elem_fibre_radius[k] * std::hypot(kappa_y, kappa_z);
    x.strain_max = eps + bend;
    x.strain_min = eps - bend;
    known = true;
  }
  for (int i = m.elem_fibre_adr[k]; i < m.elem_fibre_adr[k] + m.elem_fibre_num[k]; ++i) {
    const double f = eps + m.fibre_yz[i].y() * kappa_y - m.fibre_yz[i].x() * kappa_z;  // eps + z kappa_y - y kappa_z
    x.strain_max = known ? std::max(*x.strain_max, f) : f;
    x.strain_min = known ? std::min(*x.strain_min, f) : f;
    known = true;
  }
  if (known && std::isfinite(m.elem_modulus[k])) {
    x.stress_max = m.elem_modulus[k] * *x.strain_max;
    x.stress_min = m.elem_modulus[k] * *x.strain_min;
  }
  return x;
}

void ElementTableWriter::write_step(int step, double time, const solver::Model& m, const std::vector<Vec6>& strain,
                                    const std::vector<Vec6>& stress) {
  std::ostream& os = file_.stream();
  for (int e = 0; e < m.n_elements; ++e) {
    const int b = m.elem_beam[e];
    os << step << ',' << time << ',' << m.beam_name[b] << ',' << (e - m.beam_elem_adr[b]);
    for (int k = 0; k < 6; ++k) os << ',' << strain[e][k];
    for (int k = 0; k < 6; ++k) os << ',' << stress[e][k];
    const FibreExtremes f = fibre_extremes(m, e, strain[e]);
    for (const std::optional<double>* v : {&f.strain_max, &f.strain_min, &f.stress_max, &f.stress_min}) {
      os << ',';
      if (*v) os << **v;
    }
    os << '\n';
  }
}

void ElementTableWriter::close() { file_.commit(); }

void write_summary(const std::filesystem::path& path, const solver::Model& m, const RunSummary& run) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["status"] = run.status;
  j["analysis"] = run.analysis;
  j["message"] = run.message;
  j["warnings"] = run.warnings;
  j["steps"] = run.steps;
  j["rejected_steps"] = run.rejected_steps;
  j["newton_iterations"] = run.newton_iterations;
  j["load_factor"] = run.load_factor;
  j["wall_seconds"] = run.wall_seconds;
  j["model"] = {{"file", run.model_file}, {"title", m.title},        {"nodes", m.n_nodes},
                {"elements", m.n_elements}, {"beams", m.beam_name.size()}, {"rigid_bodies", m.body_name.size()}};
  if (!run.model_file.empty()) {
    std::error_code ec;
    const auto abs = std::filesystem::absolute(run.model_file, ec);
    j["model"]["absolute_file"] = ec ? run.model_file : abs.lexically_normal().string();
  }
  j["model"]["hash"] = run.model_hash.empty() ? file_content_hash(run.model_file) : run.model_hash;
  ordered_json points = ordered_json::object();
  auto add_point = [&](const solver::NamedPoint& p) {
    const SE3 X = solver::point_pose(m, run.X_WN, p);
    const Quat q = table_quaternion(X.R);
    points[p.name] = {{"position", {X.p.x(), X.p.y(), X.p.z()}}, {"rotation", {q.w(), q.x(), q.y(), q.z()}}};
  };
  if (run.output_points.empty()) {
    for (const auto& p : m.points) add_point(p);
  } else {
    for (const auto& name : run.output_points)
      for (const auto& p : m.points)
        if (p.name == name) add_point(p);
  }
  j["points"] = points;
  // Support reactions on the structure, in world axes, at each support's node.
  ordered_json reactions = ordered_json::object();
  if (run.reactions.size() == 6 * m.n_nodes) {
    for (const auto& name : run.support_points)
      for (const auto& p : m.points)
        if (p.name == name) {
          const Mat3& R = run.X_WN[p.node].R;
          const Vec3 f = R * run.reactions.segment<3>(6 * p.node);
          const Vec3 mo = R * run.reactions.segment<3>(6 * p.node + 3);
          reactions[name] = {{"node", m.node_name[p.node]},
                             {"force", {f.x(), f.y(), f.z()}},
                             {"moment", {mo.x(), mo.y(), mo.z()}}};
        }
  }
  j["reactions"] = reactions;
  if (run.modes) {
    const solver::ModalResult& r = *run.modes;
    ordered_json frequencies = ordered_json::array(), kinds = ordered_json::array();
    ordered_json damping = ordered_json::array(), damped = ordered_json::array();
    for (const solver::Mode& mode : r.modes) {
      frequencies.push_back(mode.frequency);
      kinds.push_back(solver::mode_kind_name(mode.kind));
      damping.push_back(mode.damping_ratio);
      damped.push_back(mode.damped_frequency);
    }
    j["modes"] = {{"about", run.modes_about},
                  {"count", r.modes.size()},
                  {"frequencies", frequencies},
                  {"kinds", kinds},
                  {"damped", r.damped},
                  {"damping_ratios", damping},
                  {"damped_frequencies", damped},
                  {"n_free", r.n_free},
                  {"n_dof", r.n_dof},
                  {"redundant_constraints", r.redundant_constraints},
                  {"method", r.dense ? "dense" : "shift-invert"},
                  {"iterations", r.iterations},
                  {"residual", r.residual},
                  {"asymmetry", r.asymmetry}};
  }
  if (!run.linear.empty()) j["linear"] = ordered_json::parse(run.linear);
  if (!run.realtime.empty()) j["realtime"] = ordered_json::parse(run.realtime);
  write_file_atomically(path, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace rf::exporter
