// solver/assembly.cpp — scatter of element and load contributions into the fixed sparse pattern.
#include "solver/assembly.hpp"

#include <algorithm>

#include "solver/beam_element.hpp"
#include "solver/lie/se3.hpp"
#include "solver/lie/so3.hpp"
#include "solver/state.hpp"

namespace rf::solver {
namespace {

// Position of entry (row, col) in a compressed column-major matrix, or -1.
int find_entry(const Eigen::SparseMatrix<double>& M, int row, int col) {
  const int* outer = M.outerIndexPtr();
  const int* inner = M.innerIndexPtr();
  const int* begin = inner + outer[col];
  const int* end = inner + outer[col + 1];
  const int* it = std::lower_bound(begin, end, row);
  return (it != end && *it == row) ? static_cast<int>(it - inner) : -1;
}

}  // namespace

Workspace make_workspace(const Model& m) {
  Workspace ws;
  ws.n_dof = 6 * m.n_nodes;
  ws.free_index.assign(ws.n_dof, -1);
  for (int n = 0; n < m.n_nodes; ++n)
    for (int k = 0; k < 6; ++k)
      if (!(m.node_fixed[n] & (1u << k))) ws.free_index[6 * n + k] = ws.n_free++;

  std::vector<Eigen::Triplet<double>> pattern;
  pattern.reserve(144 * m.n_elements + 36 * m.n_nodes);
  auto add_block = [&](int na, int nb) {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        const int r = ws.free_index[6 * na + i], c = ws.free_index[6 * nb + j];
        if (r >= 0 && c >= 0) pattern.emplace_back(r, c, 0.0);
      }
  };
  for (int n = 0; n < m.n_nodes; ++n) add_block(n, n);
  for (int e = 0; e < m.n_elements; ++e) {
    add_block(m.elem_node_a[e], m.elem_node_b[e]);
    add_block(m.elem_node_b[e], m.elem_node_a[e]);
  }
  // Joints: coupling blocks between their nodes, and the bordering rows and columns of B.
  ws.n_constraints = static_cast<int>(m.constraints.size());
  for (const Joint& j : m.joints)
    if (j.node_a >= 0) add_block(j.node_a, j.node_b), add_block(j.node_b, j.node_a);
  for (int r = 0; r < ws.n_constraints; ++r) {
    const Joint& j = m.joints[m.constraints[r].joint];
    const int row = ws.n_free + r;
    pattern.emplace_back(row, row, 0.0);
    for (int node : {j.node_a, j.node_b}) {
      if (node < 0) continue;
      for (int k = 0; k < 6; ++k)
        if (const int fi = ws.free_index[6 * node + k]; fi >= 0) {
          pattern.emplace_back(row, fi, 0.0);
          pattern.emplace_back(fi, row, 0.0);
        }
    }
  }
  const int n_all = ws.n_free + ws.n_constraints;
  ws.K.resize(n_all, n_all);
  ws.K.setFromTriplets(pattern.begin(), pattern.end());
  ws.K.makeCompressed();

  auto scatter_of = [&](int na, int nb, int* out) {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        const int r = ws.free_index[6 * na + i], c = ws.free_index[6 * nb + j];
        out[6 * i + j] = (r >= 0 && c >= 0) ? find_entry(ws.K, r, c) : -1;
      }
  };
  ws.node_scatter.resize(36 * m.n_nodes);
  for (int n = 0; n < m.n_nodes; ++n) scatter_of(n, n, &ws.node_scatter[36 * n]);
  // Element blocks in the order [AA, AB, BA, BB], each 6x6 row-major.
  ws.elem_scatter.resize(144 * m.n_elements);
  for (int e = 0; e < m.n_elements; ++e) {
    const int a = m.elem_node_a[e], b = m.elem_node_b[e];
    int* s = &ws.elem_scatter[144 * e];
    scatter_of(a, a, s);
    scatter_of(a, b, s + 36);
    scatter_of(b, a, s + 72);
    scatter_of(b, b, s + 108);
  }
  ws.joint_scatter.assign(144 * m.joints.size(), -1);
  for (size_t jj = 0; jj < m.joints.size(); ++jj) {
    const Joint& j = m.joints[jj];
    if (j.node_a < 0) {
      scatter_of(j.node_b, j.node_b, &ws.joint_scatter[144 * jj + 108]);
      continue;
    }
    int* s = &ws.joint_scatter[144 * jj];
    scatter_of(j.node_a, j.node_a, s);
    scatter_of(j.node_a, j.node_b, s + 36);
    scatter_of(j.node_b, j.node_a, s + 72);
    scatter_of(j.node_b, j.node_b, s + 108);
  }
  ws.row_scatter.assign(24 * ws.n_constraints, -1);
  ws.row_diagonal.assign(ws.n_constraints, -1);
  for (int r = 0; r < ws.n_constraints; ++r) {
    const Joint& j = m.joints[m.constraints[r].joint];
    const int row = ws.n_free + r;
    ws.row_diagonal[r] = find_entry(ws.K, row, row);
    for (int side = 0; side < 2; ++side) {
      const int node = side == 0 ? j.node_a : j.node_b;
      if (node < 0) continue;
      for (int k = 0; k < 6; ++k)
        if (const int fi = ws.free_index[6 * node + k]; fi >= 0) {
          ws.row_scatter[24 * r + 6 * side + k] = find_entry(ws.K, row, fi);
          ws.row_scatter[24 * r + 12 + 6 * side + k] = find_entry(ws.K, fi, row);
        }
    }
  }
  ws.phi = Eigen::VectorXd::Zero(ws.n_constraints);
  ws.g = Eigen::VectorXd::Zero(ws.n_dof);
  ws.f = Eigen::VectorXd::Zero(ws.n_dof);
  ws.elem_strain.assign(m.n_elements, Vec6::Zero());
  ws.elem_stress.assign(m.n_elements, Vec6::Zero());
  ws.lu.analyze(ws.K);  // the pattern never changes: symbolic analysis once
  ws.T.assign(m.n_nodes, Mat6::Identity());
  for (auto* x : {&ws.dq, &ws.v1, &ws.vdot1, &ws.a1}) x->assign(m.n_nodes, Vec6::Zero());
  ws.X_trial = m.node_X0;
  ws.lambda_trial = Eigen::VectorXd::Zero(ws.n_constraints);
  ws.rhs = Eigen::VectorXd::Zero(ws.n_free + ws.n_constraints);
  ws.dx = ws.rhs;
  return ws;
}

void compute_internal_forces(const Model& m, const std::vector<SE3>& X_WN, bool tangent, Workspace& ws,
                             const DriveTime& when) {
  ws.g.setZero();
  const std::vector<Vec6>* rest = &m.elem_strain0;
  if (!m.actuations.empty()) {
    ws.elem_rest_strain = m.elem_strain0;
    for (const BeamActuation& act : m.actuations) {
      const double in = when.inputs ? input_at(when.inputs->load_level, act.source) : NAN;
      const double level = !std::isnan(in) ? when.load_factor * in
                           : (!std::isnan(when.time) && act.profile >= 0)
                               ? when.load_factor * m.profiles[act.profile].value(when.time)
                               : when.load_factor;
      for (size_t k = 0; k < act.elements.size(); ++k)
        ws.elem_rest_strain[act.elements[k]] += level * act.rest_strain_shift[k];
    }
    rest = &ws.elem_rest_strain;
  }
  if (tangent) std::fill(ws.K.valuePtr(), ws.K.valuePtr() + ws.K.nonZeros(), 0.0);
  ws.max_relative_angle = 0.0;
  ws.force_roundoff = 0.0;
  double* Kv = ws.K.valuePtr();
  BeamElementOutput out;
  for (int e = 0; e < m.n_elements; ++e) {
    const int a = m.elem_node_a[e], b = m.elem_node_b[e];
    const bool offsets = m.elem_offsets[e] != 0;
    if (!offsets) {
      compute_beam_element(X_WN[a], X_WN[b], m.elem_length[e], (*rest)[e], m.elem_stiffness[e], tangent, out);
    } else {
      compute_beam_element(X_WN[a] * m.elem_X_NA[e], X_WN[b] * m.elem_X_NB[e], m.elem_length[e], (*rest)[e],
                           m.elem_stiffness[e], tangent, out);
      // Node increments map to section increments by Ad(X_NS^-1) (constant): g = T^T g', K = T^T K' T.
      Mat12 T = Mat12::Zero();
      T.topLeftCorner<6, 6>() = lie::Ad(m.elem_X_NA[e].inverse());
      T.bottomRightCorner<6, 6>() = lie::Ad(m.elem_X_NB[e].inverse());
      out.g = T.transpose() * out.g;
      if (tangent) out.K = T.transpose() * out.K * T;
    }
    // The element's strain is measured from its rest strain (actuation included); outputs want the deformation
    // from the reference shape, which for an actuated beam is the actuation's curvature, not about zero.
    ws.elem_strain[e] = rest == &m.elem_strain0 ? out.strain : Vec6(out.strain + (*rest)[e] - m.elem_strain0[e]);
    ws.elem_stress[e] = out.stress;
    ws.max_relative_angle = std::max(ws.max_relative_angle, out.relative_angle);
    // Stiff axial/shear terms make the strain a difference of nearly equal numbers (d/L - eps0): the
    // residual cannot drop below about eps |C| |d/L|, which the convergence test must allow for.
    ws.force_roundoff += 16.0 * 2.2e-16 * m.elem_stiffness[e].cwiseAbs().maxCoeff() *
                         (out.strain + (*rest)[e]).cwiseAbs().maxCoeff();
    ws.g.segment<6>(6 * a) += out.g.head<6>();
    ws.g.segment<6>(6 * b) += out.g.tail<6>();
    if (!tangent) continue;
    if (ws.tangent_right) {
      const Mat6& Ta = (*ws.tangent_right)[a];
      const Mat6& Tb = (*ws.tangent_right)[b];
      out.K.leftCols<6>() = out.K.leftCols<6>() * Ta;
      out.K.rightCols<6>() = out.K.rightCols<6>() * Tb;
    }
    const int* s = &ws.elem_scatter[144 * e];
    for (int blk = 0; blk < 4; ++blk) {
      const int r0 = (blk < 2) ? 0 : 6, c0 = (blk % 2 == 0) ? 0 : 6;
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
          const int pos = s[36 * blk + 6 * i + j];
          if (pos >= 0) Kv[pos] += out.K(r0 + i, c0 + j);
        }
    }
  }
  // Power of the actuations into the system: with W = (L/2) (eps - lambda s)^T C (eps - lambda s) per element,
  // dW/dlambda lambda_dot = -L sigma . s lambda_dot (dynamics only: statics has no rate).
  ws.actuation_power = 0.0;
  if (!std::isnan(when.time))
    for (const BeamActuation& act : m.actuations) {
      if (act.profile < 0) continue;
      if (when.inputs && !std::isnan(input_at(when.inputs->load_level, act.source))) continue;  // held: no rate
      const double rate = when.load_factor * m.profiles[act.profile].evaluate(when.time).rate;
      if (rate == 0.0) continue;
      for (size_t k = 0; k < act.elements.size(); ++k) {
        const int e = act.elements[k];
        ws.actuation_power -= rate * m.elem_length[e] * ws.elem_stress[e].dot(act.rest_strain_shift[k]);
      }
    }
}

namespace {

// Adds a joint's 12x12 coupling stiffness (nodes [A; B]) to ws.K, through the tangent operator if set.
void add_joint_block(const Model& m, Workspace& ws, int jj, Mat12 KJ) {
  const Joint& j = m.joints[jj];
  if (ws.tangent_right) {
    if (j.node_a >= 0) KJ.leftCols<6>() = KJ.leftCols<6>() * (*ws.tangent_right)[j.node_a];
    KJ.rightCols<6>() = KJ.rightCols<6>() * (*ws.tangent_right)[j.node_b];
  }
  double* Kv = ws.K.valuePtr();
  const int* s = &ws.joint_scatter[144 * jj];
  for (int blk = 0; blk < 4; ++blk) {
    const int r = (blk < 2) ? 0 : 6, c = (blk % 2 == 0) ? 0 : 6;
    for (int i = 0; i < 36; ++i)
      if (s[36 * blk + i] >= 0) Kv[s[36 * blk + i]] += KJ(r + i / 6, c + i % 6);
  }
}

}  // namespace

ProfileValue drive_value(const Model& m, const Joint& j, const DriveTime& when) {
  if (j.drive == Joint::Drive::None || j.profile < 0) return {};
  const TimeProfile& p = m.profiles[j.profile];
  if (std::isnan(when.time)) return {when.load_factor * p.final_value(), 0.0, 0.0};
  return p.evaluate(when.time);
}

namespace {

// An input standing for a profile's value: in statics it grows with the load factor, as the final value does.
double input_value(double input, const DriveTime& when) {
  return std::isnan(when.time) ? when.load_factor * input : input;
}

// A force input on a joint coordinate without a force drive (acting alongside its spring), NaN: none.
double extra_joint_force(const Model& m, int jj, const DriveTime& when) {
  const Joint& j = m.joints[jj];
  if (!when.inputs || j.drive == Joint::Drive::Force || j.driven_rigidly() || !has_coordinate(j.type)) return NAN;
  return input_at(when.inputs->joint_force, jj);
}

}  // namespace

ProfileValue drive_value(const Model& m, int jj, const DriveTime& when) {
  const Joint& j = m.joints[jj];
  if (when.inputs) {
    double in = NAN;
    if (j.drive == Joint::Drive::Motion) in = input_at(when.inputs->joint_target, jj);
    if (j.drive == Joint::Drive::Force) in = input_at(when.inputs->joint_force, jj);
    if (!std::isnan(in)) return {input_value(in, when), 0.0, 0.0};
  }
  return drive_value(m, j, when);
}

void compute_constraints(const Model& m, const std::vector<SE3>& X_WN, const Eigen::VectorXd& lambda, bool tangent,
                         Workspace& ws, const DriveTime& when) {
  ws.drive_power_rows = 0.0;
  if (ws.n_constraints == 0) return;
  double* Kv = ws.K.valuePtr();
  // Rows of one joint are consecutive.
  for (int r0 = 0; r0 < ws.n_constraints;) {
    const int jj = m.constraints[r0].joint;
    int r1 = r0;
    while (r1 < ws.n_constraints && m.constraints[r1].joint == jj) ++r1;
    const Joint& j = m.joints[jj];
    const SE3* X_A = j.node_a >= 0 ? &X_WN[j.node_a] : nullptr;
    const SE3& X_B = X_WN[j.node_b];
    Mat12 KJ = Mat12::Zero();
    for (int r = r0; r < r1; ++r) {
      double c;
      Vec6 ga, gb;
      constraint_row(j, m.constraints[r], X_A, X_B, c, ga, gb);
      if (m.constraints[r].kind == ConstraintRow::Kind::Coordinate) {
        const ProfileValue target = drive_value(m, jj, when);
        c -= target.value;
        if (j.type == JointType::Revolute) c = std::remainder(c, 2.0 * M_PI);
        // The row's force on the coordinate is -lambda; the coordinate moves at q_d'.
        ws.drive_power_rows -= lambda[r] * target.rate;
      }
      ws.phi[r] = c;
      if (X_A) ws.g.segment<6>(6 * j.node_a) += lambda[r] * ga;
      ws.g.segment<6>(6 * j.node_b) += lambda[r] * gb;
      if (!tangent) continue;
      // Constraint-force stiffness d(B^T lambda)/dq, analytic per row.
      if (lambda[r] != 0.0) {
        Mat12 H;
        constraint_row_hessian(j, m.constraints[r], X_A, X_B, H);
        KJ += lambda[r] * H;
      }
      Vec6 ga_t = ga, gb_t = gb;  // the row's derivative with respect to the iteration variable
      if (ws.tangent_right) {
        if (X_A) ga_t = (ga.transpose() * (*ws.tangent_right)[j.node_a]).transpose();
        gb_t = (gb.transpose() * (*ws.tangent_right)[j.node_b]).transpose();
      }
      const int* s = &ws.row_scatter[24 * r];
      for (int k = 0; k < 6; ++k) {
        if (s[k] >= 0) Kv[s[k]] += ga_t[k];
        if (s[6 + k] >= 0) Kv[s[6 + k]] += gb_t[k];
        if (s[12 + k] >= 0) Kv[s[12 + k]] += ga[k];
        if (s[18 + k] >= 0) Kv[s[18 + k]] += gb[k];
      }
    }
    if (tangent) add_joint_block(m, ws, jj, KJ);
    r0 = r1;
  }
}

void compute_joint_springs(const Model& m, const std::vector<SE3>& X_WN, const std::vector<double>& joint_q,
                           const std::vector<Vec6>* v, bool tangent, double damping_factor, Workspace& ws,
                           const DriveTime& when) {
  ws.joint_energy = 0.0;
  ws.joint_power_dissipated = 0.0;
  ws.drive_power_joints = 0.0;
  for (size_t jj = 0; jj < m.joints.size(); ++jj) {
    const Joint& j = m.joints[jj];
    const bool force_drive = j.drive == Joint::Drive::Force;
    const double extra = extra_joint_force(m, static_cast<int>(jj), when);
    if (!j.flexible() && !force_drive && std::isnan(extra)) continue;
    const SE3* X_A = j.node_a >= 0 ? &X_WN[j.node_a] : nullptr;
    double q;
    Vec6 ga, gb;
    joint_coordinate(j, X_A, X_WN[j.node_b], q, ga, gb);
    if (j.type == JointType::Revolute) q = continuous_angle(q, joint_q[jj]);
    Vec12 grad;
    grad << ga, gb;
    double q_dot = 0.0;
    if (v) q_dot = (X_A ? ga.dot((*v)[j.node_a]) : 0.0) + gb.dot((*v)[j.node_b]);
    // The spring and damper act about the rest value, or about the prescribed motion of a series
    // elastic actuator; a force drive adds its tau.
    const ProfileValue drive = drive_value(m, static_cast<int>(jj), when);
    const bool sea = j.drive == Joint::Drive::Motion;
    const double q_ref = sea ? drive.value : j.rest, rate_ref = sea ? drive.rate : 0.0;
    const double spring = j.stiffness * (q - q_ref) + j.damping * (q_dot - rate_ref);
    const double tau = force_drive ? drive.value : std::isnan(extra) ? 0.0 : input_value(extra, when);
    const double gen = spring - tau;  // generalized joint force in the residual
    ws.joint_energy += 0.5 * j.stiffness * (q - q_ref) * (q - q_ref);
    ws.joint_power_dissipated += j.damping * (q_dot - rate_ref) * (q_dot - rate_ref);
    // Power into the system: the actuator moves the spring's far end at q_d' against the spring force;
    // a force drive works on the coordinate's rate.
    ws.drive_power_joints += (sea ? -spring * rate_ref : 0.0) + tau * q_dot;
    if (X_A) ws.g.segment<6>(6 * j.node_a) += gen * ga;
    ws.g.segment<6>(6 * j.node_b) += gen * gb;
    if (!tangent) continue;
    // K grad grad^T + gen d(grad)/dq + damping_factor D grad grad^T (the rate's dependence on the
    // configuration through grad is left out: a modified Newton matrix).
    Mat12 KJ = (j.stiffness + damping_factor * j.damping) * grad * grad.transpose();
    if (gen != 0.0) {
      Mat12 H;
      joint_coordinate_hessian(j, X_A, X_WN[j.node_b], H);
      KJ += gen * H;
    }
    add_joint_block(m, ws, static_cast<int>(jj), KJ);
  }
}

ResidualNorms residual_norms(const Model& m, const Workspace& ws) {
  const double inv_l = 1.0 / m.characteristic_length;
  double r2 = 0.0, f2 = 0.0, g2 = 0.0;
  for (int i = 0; i < ws.n_dof; ++i) {
    if (ws.free_index[i] < 0) continue;
    const double w = (i % 6) < 3 ? 1.0 : inv_l;
    const double r = (ws.g[i] - ws.f[i]) * w;
    r2 += r * r;
    f2 += ws.f[i] * w * ws.f[i] * w;
    g2 += ws.g[i] * w * ws.g[i] * w;
  }
  return {std::sqrt(r2), std::sqrt(std::max(f2, g2))};
}

double continuous_angle(double q, double near) {
  if (!std::isfinite(near)) return q;
  return q + 2.0 * M_PI * std::round((near - q) / (2.0 * M_PI));
}

void update_joint_coordinates(const Model& m, const std::vector<SE3>& X_WN, std::vector<double>& joint_q) {
  for (size_t jj = 0; jj < m.joints.size(); ++jj) {
    const Joint& j = m.joints[jj];
    if (!has_coordinate(j.type)) continue;
    double q;
    Vec6 ga, gb;
    joint_coordinate(j, j.node_a >= 0 ? &X_WN[j.node_a] : nullptr, X_WN[j.node_b], q, ga, gb);
    joint_q[jj] = j.type == JointType::Revolute ? continuous_angle(q, joint_q[jj]) : q;
  }
}

std::vector<JointState> compute_joint_states(const Model& m, const std::vector<SE3>& X_WN,
                                             const Eigen::VectorXd& lambda, const std::vector<Vec6>* v,
                                             const std::vector<Vec6>* vdot, const DriveTime& when,
                                             const std::vector<double>* q_near) {
  std::vector<JointState> out(m.joints.size());
  // Generalized forces on node B: the residual carries g + B^T lambda + spring, so the joint pushes on B
  // with the opposite.
  std::vector<Vec6> on_b(m.joints.size(), Vec6::Zero());
  for (size_t r = 0; r < m.constraints.size() && r < static_cast<size_t>(lambda.size()); ++r) {
    const Joint& j = m.joints[m.constraints[r].joint];
    double c;
    Vec6 ga, gb;
    constraint_row(j, m.constraints[r], j.node_a >= 0 ? &X_WN[j.node_a] : nullptr, X_WN[j.node_b], c, ga, gb);
    on_b[m.constraints[r].joint] -= lambda[r] * gb;
    if (m.constraints[r].kind == ConstraintRow::Kind::Coordinate) out[m.constraints[r].joint].drive_force = -lambda[r];
  }
  for (size_t jj = 0; jj < m.joints.size(); ++jj) {
    const Joint& j = m.joints[jj];
    const SE3* X_A = j.node_a >= 0 ? &X_WN[j.node_a] : nullptr;
    if (has_coordinate(j.type)) {
      JointState& s = out[jj];
      Vec6 ga, gb;
      joint_coordinate(j, X_A, X_WN[j.node_b], s.q, ga, gb);
      if (q_near && j.type == JointType::Revolute) s.q = continuous_angle(s.q, (*q_near)[jj]);
      const Vec6 zero = Vec6::Zero();
      const Vec6& va = v && X_A ? (*v)[j.node_a] : zero;
      if (v) s.q_dot = ga.dot(va) + gb.dot((*v)[j.node_b]);
      if (v && vdot) {
        // q'' = grad . v' + (d grad / dt) . v; the second term by a central difference of the analytic
        // gradient along the motion (one per joint and output frame).
        const Vec6& vb = (*v)[j.node_b];
        const double eps = 1e-6 / (1.0 + std::max(va.norm(), vb.norm()));
        Vec6 gap, gbp, gam, gbm;
        double qq;
        const SE3 Ap = X_A ? (*X_A) * lie::exp_se3(eps * va) : SE3(), Am = X_A ? (*X_A) * lie::exp_se3(-eps * va) : SE3();
        joint_coordinate(j, X_A ? &Ap : nullptr, X_WN[j.node_b] * lie::exp_se3(eps * vb), qq, gap, gbp);
        joint_coordinate(j, X_A ? &Am : nullptr, X_WN[j.node_b] * lie::exp_se3(-eps * vb), qq, gam, gbm);
        const Vec6& aa = X_A ? (*vdot)[j.node_a] : zero;
        s.q_ddot = ga.dot(aa) + gb.dot((*vdot)[j.node_b]) + ((gap - gam).dot(va) + (gbp - gbm).dot(vb)) / (2.0 * eps);
      }
      const double extra = extra_joint_force(m, static_cast<int>(jj), when);
      if (j.flexible() || j.drive == Joint::Drive::Force || !std::isnan(extra)) {
        const ProfileValue drive = drive_value(m, static_cast<int>(jj), when);
        const bool sea = j.drive == Joint::Drive::Motion;
        const double q_dot = std::isnan(s.q_dot) ? 0.0 : s.q_dot;
        const double spring = j.stiffness * (s.q - (sea ? drive.value : j.rest)) + j.damping * (q_dot - (sea ? drive.rate : 0.0));
        const double tau = j.drive == Joint::Drive::Force ? drive.value
                           : std::isnan(extra)            ? 0.0
                                                          : input_value(extra, when);
        on_b[jj] -= (spring - tau) * gb;
        if (sea) s.drive_force = -spring;
        if (j.drive == Joint::Drive::Force || (!sea && !std::isnan(extra))) s.drive_force = tau;
      }
    }
    // Relative pose of the joint frames and its rates.
    {
      JointState& s = out[jj];
      const SE3 G_A = X_A ? (*X_A) * j.X_NA_J : j.X_NA_J, G_B = X_WN[j.node_b] * j.X_NB_J;
      const Vec3 d = G_B.p - G_A.p;
      s.translation = G_A.R.transpose() * d;
      s.rotation = lie::log_so3(G_A.R.transpose() * G_B.R);
      if (v) {
        // Joint-origin velocities and world angular velocities from the body twists.
        auto motion = [&](const SE3& X, const Vec6& tw, const Vec3& r, Vec3& p_dot, Vec3& w) {
          w = X.R * tw.tail<3>();
          p_dot = X.R * (tw.head<3>() + tw.tail<3>().cross(r));
        };
        Vec3 pa_dot = Vec3::Zero(), wa = Vec3::Zero(), pb_dot, wb;
        if (X_A) motion(*X_A, (*v)[j.node_a], j.X_NA_J.p, pa_dot, wa);
        motion(X_WN[j.node_b], (*v)[j.node_b], j.X_NB_J.p, pb_dot, wb);
        s.translation_rate = G_A.R.transpose() * (pb_dot - pa_dot - wa.cross(d));
        s.angular_velocity = G_A.R.transpose() * (wb - wa);
      }
    }
    // Node-frame wrench to the joint frame: w_J = Ad(X_NJ)^T w_N.
    out[jj].wrench_on_b = lie::Ad(j.X_NB_J).transpose() * on_b[jj];
  }
  return out;
}

namespace {

// nodal_load_force without the derivative (for forces-only evaluations); f and mo are the body components.
void nodal_load_generalized(const NodalLoad& load, const SE3& X_WN, Vec6& gen, Vec3& f, Vec3& mo) {
  if (load.follower) {
    f = load.X_NP.R * load.force;
    mo = load.X_NP.R * load.moment;
  } else {
    f = X_WN.R.transpose() * load.force;
    mo = X_WN.R.transpose() * load.moment;
  }
  gen.head<3>() = f;
  gen.tail<3>() = load.X_NP.p.cross(f) + mo;
}

}  // namespace

void nodal_load_force(const NodalLoad& load, const SE3& X_WN, Vec6& gen, Eigen::Matrix<double, 6, 3>& d_gen_dW) {
  Vec3 f, mo;
  nodal_load_generalized(load, X_WN, gen, f, mo);
  if (load.follower) {
    d_gen_dW.setZero();
  } else {
    // Dead load: body components R^T F turn against the node: d(R^T F)/dW = hat(R^T F).
    const Mat3 F = lie::hat3(f);
    d_gen_dW.topRows<3>() = F;
    d_gen_dW.bottomRows<3>() = lie::hat3(load.X_NP.p) * F + lie::hat3(mo);
  }
}

void compute_external_forces(const Model& m, const std::vector<SE3>& X_WN, double lambda, bool tangent, Workspace& ws,
                             double time, const Inputs* inputs) {
  ws.f.setZero();
  double* Kv = ws.K.valuePtr();
  Vec6 gen;
  Eigen::Matrix<double, 6, 3> dW;
  const bool timed = !std::isnan(time);
  for (const NodalLoad& load : m.loads) {
    const double in = inputs ? input_at(inputs->load_level, load.source) : NAN;
    const double factor = !std::isnan(in)                ? lambda * in
                          : (timed && load.profile >= 0) ? lambda * m.profiles[load.profile].value(time)
                                                         : lambda;
    if (factor == 0.0) continue;
    if (!tangent) {
      Vec3 f, mo;
      nodal_load_generalized(load, X_WN[load.node], gen, f, mo);
    } else {
      nodal_load_force(load, X_WN[load.node], gen, dW);
    }
    ws.f.segment<6>(6 * load.node) += factor * gen;
    if (!tangent || load.follower) continue;
    // Residual r = g - f, so the tangent gets -factor df/dq (df/dq: rotation columns only, unless the
    // caller's tangent operator mixes the columns).
    const int* s = &ws.node_scatter[36 * load.node];
    if (ws.tangent_right) {
      const Eigen::Matrix<double, 6, 6> D = dW * (*ws.tangent_right)[load.node].bottomRows<3>();
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          if (const int pos = s[6 * i + j]; pos >= 0) Kv[pos] -= factor * D(i, j);
      continue;
    }
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 3; ++j) {
        const int pos = s[6 * i + 3 + j];
        if (pos >= 0) Kv[pos] -= factor * dW(i, j);
      }
  }
}

}  // namespace rf::solver
