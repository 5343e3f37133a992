// exporter/tables_sink.cpp — tables/*.csv of a run, streamed frame by frame.
#include "exporter/tables_sink.hpp"

#include <cmath>

namespace rf::exporter {

void TablesSink::begin(const SinkContext& run) {
  run_ = &run;
  const WriterOptions& o = run.options;
  const std::filesystem::path dir = run.out / "tables";
  if (o.contract_tables) {
    nodes_ = std::make_unique<NodeTableWriter>(dir / "nodes.csv", o.dynamics);
    elements_ = std::make_unique<ElementTableWriter>(dir / "elements.csv");
  }
  if (o.tables) {
    stations_ = std::make_unique<AtomicFile>(dir / "stations.csv");
    stations_->stream() << "step,time,beam,element,station,s,x,y,z,N,V_y,V_z,T,M_y,M_z\n";
    points_ = std::make_unique<AtomicFile>(dir / "points.csv");
    points_->stream() << "step,time,point,x,y,z,ux,uy,uz,qw,qx,qy,qz" << (o.dynamics ? ",vx,vy,vz,ax,ay,az" : "")
                      << "\n";
    point_index_ = output_point_indices(run.model, o.points);
  }
  const bool step_tables = o.contract_tables && o.step_tables;
  if (step_tables && o.dynamics) energy_ = std::make_unique<EnergyTableWriter>(dir / "energy.csv");
  if (step_tables && !run.model.joints.empty())
    joints_ = std::make_unique<JointTableWriter>(dir / "joints.csv");
  if (step_tables && o.dynamics && !run.model.controllers.empty())
    controllers_ = std::make_unique<ControllerTableWriter>(dir / "controllers.csv");
}

void TablesSink::on_step(const FrameData& f) {
  if (energy_ && f.energy) energy_->write(*f.energy);
  if (controllers_ && f.controllers) controllers_->write(f.step, f.time, run_->model, *f.controllers);
  if (joints_ && f.constraint_forces) {
    // Drives are evaluated at the step's time in dynamics and at its load factor in statics.
    const solver::DriveTime when =
        run_->options.dynamics ? solver::DriveTime{f.time, 1.0, f.inputs} : solver::DriveTime{NAN, f.time, f.inputs};
    joints_->write(f.step, f.time, run_->model,
                   solver::compute_joint_states(run_->model, *f.X_WN, *f.constraint_forces, f.velocity,
                                                f.acceleration, when, f.joint_q));
  }
}

void TablesSink::on_frame(const Frame& frame) {
  const FrameData& f = frame.data;
  const bool have_elem = f.elem_strain && f.elem_stress;
  if (nodes_) nodes_->write_step(f.step, f.time, run_->model, *f.X_WN, f.velocity, f.acceleration);
  if (have_elem && elements_) elements_->write_step(f.step, f.time, run_->model, *f.elem_strain, *f.elem_stress);
  if (stations_ && have_elem) write_stations(frame);
  if (points_) write_points(frame);
  last_step_ = f.step;
  last_time_ = f.time;
}

// Both ends of every element: position and section forces.
void TablesSink::write_stations(const Frame& frame) {
  const solver::Model& m = run_->model;
  const FrameData& f = frame.data;
  std::ostream& os = stations_->stream();
  for (int b = 0; b < static_cast<int>(m.beam_name.size()); ++b) {
    double arc = 0.0;
    for (int k = 0; k < m.beam_elem_num[b]; ++k) {
      const int e = m.beam_elem_adr[b] + k;
      for (int end = 0; end < 2; ++end) {
        const Vec3 p = element_frame(frame.element_frames, e, end).p;
        os << f.step << ',' << f.time << ',' << m.beam_name[b] << ',' << k << ',' << (end ? "end" : "start") << ','
           << arc + end * m.elem_length[e] << ',' << p.x() << ',' << p.y() << ',' << p.z();
        for (int c = 0; c < 6; ++c) os << ',' << (*f.elem_stress)[e][c];
        os << '\n';
      }
      arc += m.elem_length[e];
    }
  }
}

void TablesSink::write_points(const Frame& frame) {
  const solver::Model& m = run_->model;
  const FrameData& f = frame.data;
  const std::vector<SE3>& X = *f.X_WN;
  std::ostream& os = points_->stream();
  for (int k : point_index_) {
    const auto& pt = m.points[k];
    const SE3 P = solver::point_pose(m, X, pt), P0 = solver::point_pose(m, m.node_X0, pt);
    const Vec3 u = P.p - P0.p;
    const Quat q = table_quaternion(P.R);
    os << f.step << ',' << f.time << ',' << pt.name << ',' << P.p.x() << ',' << P.p.y() << ',' << P.p.z() << ','
       << u.x() << ',' << u.y() << ',' << u.z() << ',' << q.w() << ',' << q.x() << ',' << q.y() << ',' << q.z();
    if (run_->options.dynamics) {
      if (f.velocity && f.acceleration) {
        const PointMotion pm = point_motion(X[pt.node], (*f.velocity)[pt.node], (*f.acceleration)[pt.node], pt.X_NP.p);
        os << ',' << pm.velocity.x() << ',' << pm.velocity.y() << ',' << pm.velocity.z() << ','
           << pm.acceleration.x() << ',' << pm.acceleration.y() << ',' << pm.acceleration.z();
      } else {
        os << ",,,,,,";
      }
    }
    os << '\n';
  }
}

// Support reactions of the final state, in world axes.
void TablesSink::write_reactions(const RunSummary& run) {
  const solver::Model& m = run_->model;
  AtomicFile f(run_->out / "tables" / "reactions.csv");
  f.stream() << "step,time,point,node,Fx,Fy,Fz,Mx,My,Mz\n";
  if (run.reactions.size() == 6 * m.n_nodes && run.X_WN.size() == static_cast<std::size_t>(m.n_nodes))
    for (const auto& name : run.support_points)
      for (const auto& p : m.points)
        if (p.name == name) {
          const Mat3& R = run.X_WN[p.node].R;
          const Vec3 fo = R * run.reactions.segment<3>(6 * p.node), mo = R * run.reactions.segment<3>(6 * p.node + 3);
          f.stream() << last_step_ << ',' << last_time_ << ',' << name << ',' << m.node_name[p.node] << ','
                     << fo.x() << ',' << fo.y() << ',' << fo.z() << ',' << mo.x() << ',' << mo.y() << ',' << mo.z()
                     << '\n';
        }
  f.commit();
}

void TablesSink::finish(const RunSummary& run) {
  if (nodes_) nodes_->close();
  if (elements_) elements_->close();
  if (stations_) stations_->commit();
  if (points_) points_->commit();
  if (energy_) energy_->close();
  if (joints_) joints_->close();
  if (controllers_) controllers_->close();
  if (run_->options.tables) write_reactions(run);
}

}  // namespace rf::exporter
