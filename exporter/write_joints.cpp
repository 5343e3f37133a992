// exporter/write_joints.cpp — joints.csv.
#include "exporter/write_joints.hpp"

#include <cmath>

namespace rf::exporter {

JointTableWriter::JointTableWriter(const std::filesystem::path& path) : file_(path) {
  file_.stream() << "step,time,joint,type,q,q_dot,fx,fy,fz,mx,my,mz,q_ddot,drive_force,dx,dy,dz,rx,ry,rz,dx_dot,dy_dot,dz_dot,wx,wy,wz\n";
}

void JointTableWriter::write(int step, double time, const solver::Model& m,
                             const std::vector<solver::JointState>& states) {
  std::ostream& os = file_.stream();
  for (size_t j = 0; j < states.size(); ++j) {
    const solver::JointState& s = states[j];
    os << step << ',' << time << ',' << m.joints[j].name << ',' << solver::joint_type_name(m.joints[j].type) << ',';
    if (!std::isnan(s.q)) os << s.q;
    os << ',';
    if (!std::isnan(s.q_dot)) os << s.q_dot;
    for (int k = 0; k < 6; ++k) os << ',' << s.wrench_on_b[k];
    os << ',';
    if (!std::isnan(s.q_ddot)) os << s.q_ddot;
    os << ',';
    if (!std::isnan(s.drive_force)) os << s.drive_force;
    for (int k = 0; k < 3; ++k) os << ',' << s.translation[k];
    for (int k = 0; k < 3; ++k) os << ',' << s.rotation[k];
    for (const Vec3* rate : {&s.translation_rate, &s.angular_velocity})
      for (int k = 0; k < 3; ++k) {
        os << ',';
        if (!std::isnan((*rate)[k])) os << (*rate)[k];
      }
    os << '\n';
  }
}

void JointTableWriter::close() { file_.commit(); }

}  // namespace rf::exporter
