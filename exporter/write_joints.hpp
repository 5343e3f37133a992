// exporter/write_joints.hpp — tables/joints.csv: per joint and stored frame, its coordinate and rate and the
// wrench it exerts on its second body, streamed frame by frame.
#pragma once
#include <filesystem>
#include <vector>

#include "exporter/atomic_file.hpp"
#include "solver/assembly.hpp"
#include "solver/model.hpp"

namespace rf::exporter {

/// Header: step,time,joint,type,q,q_dot,fx,fy,fz,mx,my,mz,q_ddot,drive_force,dx,dy,dz,rx,ry,rz,
/// dx_dot,dy_dot,dz_dot,wx,wy,wz. q, q_dot, q_ddot (rad, rad/s,
/// rad/s^2 or m, m/s, m/s^2) for revolute and prismatic joints, empty otherwise (rates in dynamics only);
/// f [N] and m [N m, about the joint origin] act on body b, in its joint frame; drive_force [N m or N] is the
/// generalized force a drive applies on the coordinate (driven joints only); then, for every joint, the
/// relative pose of b's joint frame in a's (dx,dy,dz [m], rotation vector rx,ry,rz [rad]) and, in dynamics,
/// its rates (dx_dot.. [m/s], relative angular velocity wx,wy,wz [rad/s]), in a's joint frame.
class JointTableWriter {
 public:
  explicit JointTableWriter(const std::filesystem::path& path);
  void write(int step, double time, const solver::Model& model, const std::vector<solver::JointState>& states);
  void close();

 private:
  AtomicFile file_;
};

}  // namespace rf::exporter
