// solver/dynamic_solver.cpp — Lie-group generalized-alpha (Bruls, Cardona & Arnold 2012): a
// constant-acceleration predictor, Newton on
//   r = M v_dot - ad(v)^T M v + g(H) - f(H, t),   S = beta' M + gamma' C_t + K_t T(h dq),
// updates dq += dx / h, v += gamma' dx, v_dot += beta' dx; finally
// (1 - am) a_{n+1} = (1 - af) v_dot_{n+1} + af v_dot_n - am a_n.
#include "solver/dynamic_solver.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "solver/inertia.hpp"
#include "solver/lie/se3.hpp"
#include "solver/sparse_lu.hpp"

namespace rf::solver {
namespace {

std::string fmt_number(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

// Gravitational potential of the gravity loads and power of the others at the current state.
void load_energies(const Model& m, const std::vector<SE3>& X, const std::vector<Vec6>& v, double t, double& V_g,
                   double& power) {
  V_g = 0.0;
  power = 0.0;
  Vec6 gen;
  Eigen::Matrix<double, 6, 3> dW;
  for (const NodalLoad& l : m.loads) {
    const double factor = l.profile >= 0 ? m.profiles[l.profile].value(t) : 1.0;
    if (l.gravity) {
      V_g -= factor * l.force.dot((X[l.node] * l.X_NP).p);
    } else {
      nodal_load_force(l, X[l.node], gen, dW);
      power += factor * gen.dot(v[l.node]);
    }
  }
}

// Multiplies the entries coupling free dofs (not the constraint rows and columns) by s.
void scale_node_block(Workspace& ws, double s) {
  const int* outer = ws.K.outerIndexPtr();
  const int* inner = ws.K.innerIndexPtr();
  double* val = ws.K.valuePtr();
  for (int j = 0; j < ws.n_free; ++j)
    for (int p = outer[j]; p < outer[j + 1]; ++p)
      if (inner[p] < ws.n_free) val[p] *= s;
}

}  // namespace

// Names the element that turned most within itself (the helicoidal interpolation is valid below pi).
static std::string worst_element_message(const Model& m, const Workspace& ws) {
  int worst = 0;
  double angle = 0.0;
  for (int e = 0; e < m.n_elements; ++e) {
    const double a = m.elem_length[e] * ws.elem_strain[e].tail<3>().norm();
    if (a > angle) angle = a, worst = e;
  }
  const int b = m.elem_beam[worst];
  return "beam '" + m.beam_name[b] + "' element " + std::to_string(worst - m.beam_elem_adr[b]) + " bends by about " +
         fmt_number(angle) + " rad within itself: use more elements";
}

double elastic_energy(const Model& m, const Workspace& ws) {
  double W = 0.0;
  for (int e = 0; e < m.n_elements; ++e) W += 0.5 * m.elem_length[e] * ws.elem_strain[e].dot(ws.elem_stress[e]);
  return W;
}

DynamicResult solve_dynamic(const Model& m, const DynamicOptions& opt,
                            const std::function<void(const DynamicFrame&)>& on_frame,
                            const std::vector<Vec6>* initial_velocity, const std::vector<SE3>* initial_pose) {
  DynamicResult res;
  Workspace ws = make_workspace(m);
  const std::vector<Mat6>& M = m.node_mass;
  const double inv_l = 1.0 / m.characteristic_length;

  // Generalized-alpha parameters (Chung & Hulbert 1993, as used by Arnold & Bruls 2007).
  const double rho = std::clamp(opt.rho_inf, 0.0, 1.0);
  const double am = (2.0 * rho - 1.0) / (rho + 1.0), af = rho / (rho + 1.0);
  const double gamma = 0.5 + af - am, beta = 0.25 * (gamma + 0.5) * (gamma + 0.5);

  std::vector<SE3> X = initial_pose ? *initial_pose : m.node_X0, Xn;
  update_joint_coordinates(m, X, ws);
  Eigen::VectorXd lam = Eigen::VectorXd::Zero(ws.n_constraints);  // joint multipliers
  std::vector<Vec6> v(m.n_nodes, Vec6::Zero()), vd(m.n_nodes, Vec6::Zero()), a(m.n_nodes, Vec6::Zero());
  if (initial_velocity) v = *initial_velocity;
  else if (!m.node_v0.empty()) v = m.node_v0;
  // Held dofs do not move.
  for (int n = 0; n < m.n_nodes; ++n)
    for (int k = 0; k < 6; ++k)
      if (m.node_fixed[n] & (1u << k)) v[n][k] = 0.0;

  // Consistent initial accelerations: M v_dot = f - g + ad(v)^T M v on the free dofs of each node
  // (a pseudo-inverse where a node has no inertia in some direction: those accelerations start at 0);
  // with joints, the accelerations and multipliers of [[M, B^T], [B, 0]] (from rest: B v_dot = 0).
  double t = 0.0;
  compute_internal_forces(m, X, false, ws, {t});
  compute_joint_springs(m, X, &v, false, 0.0, ws, {t});
  compute_external_forces(m, X, 1.0, false, ws, t);
  bool initial_done = false;
  Eigen::VectorXd lam0 = Eigen::VectorXd::Zero(ws.n_constraints);
  if (ws.n_constraints > 0) {
    const Eigen::VectorXd g0 = ws.g, f0 = ws.f;
    std::fill(ws.K.valuePtr(), ws.K.valuePtr() + ws.K.nonZeros(), 0.0);
    compute_constraints(m, X, lam0, true, ws, {t});  // B and B^T (no stiffness at lambda = 0)
    Eigen::VectorXd b0 = Eigen::VectorXd::Zero(ws.n_free + ws.n_constraints);
    for (int n = 0; n < m.n_nodes; ++n) {
      const int* s = &ws.node_scatter[36 * n];
      for (int i = 0; i < 36; ++i)
        if (s[i] >= 0) ws.K.valuePtr()[s[i]] += M[n](i / 6, i % 6);
      const Vec6 rhs_n = f0.segment<6>(6 * n) - g0.segment<6>(6 * n) + lie::ad(v[n]).transpose() * (M[n] * v[n]);
      for (int k = 0; k < 6; ++k)
        if (const int fi = ws.free_index[6 * n + k]; fi >= 0) b0[fi] = rhs_n[k];
    }
    // Driven rows q - q_d(t): B v_dot = q_d'' (the velocity terms vanish from rest).
    for (int r = 0; r < ws.n_constraints; ++r)
      if (m.constraints[r].kind == ConstraintRow::Kind::Coordinate)
        b0[ws.n_free + r] = drive_value(m, m.joints[m.constraints[r].joint], {t}).accel;
    SparseLU lu0;
    if (lu0.analyze(ws.K) && lu0.factorize(ws.K)) {
      lu0.solve_in_place(b0);
      for (int n = 0; n < m.n_nodes; ++n)
        for (int k = 0; k < 6; ++k)
          if (const int fi = ws.free_index[6 * n + k]; fi >= 0) vd[n][k] = b0[fi];
      initial_done = std::isfinite(b0.sum());
      if (initial_done) lam = b0.tail(ws.n_constraints);
    }
    ws.g = g0;
    ws.f = f0;
  }
  for (int n = 0; n < m.n_nodes && !initial_done; ++n) {
    std::vector<int> free;
    for (int k = 0; k < 6; ++k)
      if (!(m.node_fixed[n] & (1u << k))) free.push_back(k);
    if (free.empty()) continue;
    const Vec6 rhs = ws.f.segment<6>(6 * n) - ws.g.segment<6>(6 * n) + lie::ad(v[n]).transpose() * (M[n] * v[n]);
    Eigen::MatrixXd Mf(free.size(), free.size());
    Eigen::VectorXd bf(free.size());
    for (size_t i = 0; i < free.size(); ++i) {
      bf[i] = rhs[free[i]];
      for (size_t j = 0; j < free.size(); ++j) Mf(i, j) = M[n](free[i], free[j]);
    }
    const Eigen::VectorXd x = Mf.completeOrthogonalDecomposition().solve(bf);
    for (size_t i = 0; i < free.size(); ++i) vd[n][free[i]] = x[i];
  }
  a = vd;

  double work = 0.0, V_g = 0.0, power = 0.0, dissipated = 0.0, drive_work = 0.0;
  compute_constraints(m, X, lam, false, ws, {t});
  compute_joint_springs(m, X, &v, false, 0.0, ws, {t});
  double dissipation_rate = ws.joint_power_dissipated;  // at the last accepted state
  double drive_power = ws.drive_power_rows + ws.drive_power_joints + ws.actuation_power;
  load_energies(m, X, v, t, V_g, power);
  auto emit = [&](int iterations) {
    if (!on_frame) return;
    DynamicFrame f;
    f.step = res.frames;
    f.time = t;
    f.X_WN = &X;
    f.v = &v;
    f.vdot = &vd;
    f.ws = &ws;
    f.kinetic = kinetic_energy(M, v);
    f.elastic = elastic_energy(m, ws) + ws.joint_energy;
    f.dissipated = dissipated;
    f.constraint_forces = &lam;
    f.gravitational = V_g;
    f.external_work = work;
    f.drive_work = drive_work;
    f.iterations = iterations;
    on_frame(f);
  };
  emit(0);
  ++res.frames;

  SparseLU lu;
  lu.analyze(ws.K);
  std::vector<Mat6> T(m.n_nodes, Mat6::Identity());
  std::vector<Vec6> dq(m.n_nodes), v1(m.n_nodes), vd1(m.n_nodes), a1(m.n_nodes);
  const int n_all = ws.n_free + ws.n_constraints;
  Eigen::VectorXd rhs(n_all), dx(n_all);
  // Joint multipliers; the iteration solves for mu = lambda / beta' so that the matrix
  // [[S / beta', B^T], [B T, 0]] keeps its conditioning as the step shrinks (Bottasso, Dopico &
  // Trainelli 2008).
  Eigen::VectorXd lam1 = lam;

  const double out_dt = opt.output_interval > 0.0 ? opt.output_interval : 0.0;
  double next_output = out_dt > 0.0 ? out_dt : INFINITY;
  double h_max = opt.step, h = opt.step;
  int easy_steps = 0;
  double h_factored = -1.0;  // step size of the factorization held by lu, -1 when none
  int last_iterations = 99;  // Newton iterations of the last step
  std::string failure;
  const double t_end = opt.duration;
  while (t < t_end - 1e-12 * t_end) {
    double h_try = std::min(h, t_end - t);
    bool lands_on_output = false;
    if (out_dt > 0.0 && t + h_try >= next_output - 1e-12 * out_dt) {
      h_try = next_output - t;
      lands_on_output = true;
    }
    if (t + h_try >= t_end - 1e-12 * t_end) lands_on_output = true;
    const double t1 = t + h_try;
    const double bp = (1.0 - am) / (h_try * h_try * beta * (1.0 - af)), gp = gamma / (h_try * beta);
    // Predictor: constant acceleration (v_dot_{n+1} = v_dot_n), then a, v and dq from the
    // generalized-alpha relations, all linear in v_dot_{n+1}.
    for (int n = 0; n < m.n_nodes; ++n) {
      vd1[n] = vd[n];
      a1[n] = ((1.0 - af) * vd1[n] + af * vd[n] - am * a[n]) / (1.0 - am);
      v1[n] = v[n] + h_try * (1.0 - gamma) * a[n] + h_try * gamma * a1[n];
      dq[n] = v[n] + (0.5 - beta) * h_try * a[n] + beta * h_try * a1[n];
      for (int k = 0; k < 6; ++k)
        if (m.node_fixed[n] & (1u << k)) v1[n][k] = 0.0, dq[n][k] = 0.0, vd1[n][k] = 0.0;
    }
    lam1 = lam;
    bool converged = false;
    int it = 0;
    std::string where;    // what failed, for the message
    int worst_node = -1;  // node of the largest correction of the last iteration
    // Modified Newton: the iteration matrix is reused while the corrections contract fast (by 4 at
    // least), across steps too when the step size is unchanged and the last step converged in a few
    // iterations; otherwise it is rebuilt. Reused iterations need forces only.
    bool refresh = !(h_factored == h_try && last_iterations <= 3);
    const bool reused_at_start = !refresh;
    double corr_prev = INFINITY;
    for (; it <= opt.max_iterations; ++it) {
      Xn = X;
      double motion = 0.0;
      for (int n = 0; n < m.n_nodes; ++n) {
        const Vec6 hdq = h_try * dq[n];
        Xn[n] = X[n] * lie::exp_se3(hdq);
        if (refresh) T[n] = lie::Jr_se3(hdq);
        motion = std::max(motion, std::sqrt(hdq.head<3>().squaredNorm() * inv_l * inv_l + hdq.tail<3>().squaredNorm()));
      }
      ws.tangent_right = &T;
      compute_internal_forces(m, Xn, refresh, ws, {t1});
      compute_constraints(m, Xn, lam1, refresh, ws, {t1});
      compute_joint_springs(m, Xn, &v1, refresh, gp, ws, {t1});
      compute_external_forces(m, Xn, 1.0, refresh, ws, t1);
      ws.tangent_right = nullptr;
      if (!std::isfinite(ws.g.sum()) || ws.max_relative_angle > 3.0) {
        where = ws.max_relative_angle > 3.0 ? worst_element_message(m, ws) : "non-finite forces";
        break;
      }
      // Residual and (when refreshed) iteration matrix, both divided by beta': the stiffness part of
      // the node block is scaled, then M + (gamma'/beta') C_t added; B T and B^T stay as they are.
      double* Kv = ws.K.valuePtr();
      if (refresh) scale_node_block(ws, 1.0 / bp);
      for (int n = 0; n < m.n_nodes; ++n) {
        Vec6 fin;
        Mat6 Ct;
        nodal_inertia_force(M[n], v1[n], vd1[n], fin, refresh ? &Ct : nullptr);
        for (int i = 0; i < 6; ++i)
          if (const int fi = ws.free_index[6 * n + i]; fi >= 0)
            rhs[fi] = (ws.f[6 * n + i] - ws.g[6 * n + i] - fin[i]) / bp;
        if (!refresh) continue;
        const Mat6 S = M[n] + (gp / bp) * Ct;
        const int* s = &ws.node_scatter[36 * n];
        for (int i = 0; i < 36; ++i)
          if (s[i] >= 0) Kv[s[i]] += S(i / 6, i % 6);
      }
      for (int r = 0; r < ws.n_constraints; ++r) rhs[ws.n_free + r] = -ws.phi[r];
      if (refresh) {
        h_factored = -1.0;
        ++res.factorizations;
        if (!lu.factorize(ws.K)) {
          where = "singular iteration matrix (a mechanism without inertia, or a locked drive)";
          break;
        }
        h_factored = h_try;
      }
      dx = rhs;
      lu.solve_in_place(dx);
      double corr = 0.0;
      for (int n = 0; n < m.n_nodes; ++n) {
        Vec6 d = Vec6::Zero();
        for (int k = 0; k < 6; ++k)
          if (const int fi = ws.free_index[6 * n + k]; fi >= 0) d[k] = dx[fi];
        dq[n] += d / h_try;
        v1[n] += gp * d;
        vd1[n] += bp * d;
        const double cn = std::sqrt(d.head<3>().squaredNorm() * inv_l * inv_l + d.tail<3>().squaredNorm());
        if (cn > corr) corr = cn, worst_node = n;
      }
      for (int r = 0; r < ws.n_constraints; ++r) lam1[r] += bp * dx[ws.n_free + r];
      if (!std::isfinite(corr)) break;
      // The remaining error after a correction is of the order of the next correction: at most a
      // quarter of this one while the iteration contracts as required below.
      // A matrix from an earlier step has not shown its contraction yet: one more iteration.
      if (corr <= opt.tolerance * std::max(motion, 1e-3 * h_try) + 1e-15 && !(reused_at_start && it == 0)) {
        converged = true;
        ++it;
        break;
      }
      refresh = !(corr < 0.25 * corr_prev) && it > 0;
      // After a first correction larger than a tenth of the step's motion the predictor was poor, and so
      // is the matrix built at it: rebuild it once at the corrected state.
      if (it == 0) refresh = corr > 0.1 * std::max(motion, 1e-3 * h_try);
      corr_prev = corr;
    }
    res.newton_iterations += it;
    last_iterations = it;
    if (!converged) {
      ++res.rejected_steps;
      if (where.empty() && worst_node >= 0) where = "largest correction at node '" + m.node_name[worst_node] + "'";
      failure = "Newton did not converge at t = " + fmt_number(t1) + " s with step " + fmt_number(h_try) + " s" +
                (where.empty() ? "" : " (" + where + ")");
      if (!opt.adaptive || h_try * 0.5 < opt.min_step) break;
      h = 0.5 * h_try;
      easy_steps = 0;
      continue;
    }
    for (int n = 0; n < m.n_nodes; ++n) a1[n] = ((1.0 - af) * vd1[n] + af * vd[n] - am * a[n]) / (1.0 - am);
    // Local error estimate of the step (Zienkiewicz & Xie 1991): h^2 |beta - 1/6| |a_{n+1} - a_n|.
    double error_ratio = 0.0;
    if (opt.adaptive && opt.error_tolerance > 0.0) {
      double da = 0.0;
      for (int n = 0; n < m.n_nodes; ++n) {
        const Vec6 d = a1[n] - a[n];
        da = std::max(da, std::sqrt(d.head<3>().squaredNorm() * inv_l * inv_l + d.tail<3>().squaredNorm()));
      }
      error_ratio = h_try * h_try * std::abs(beta - 1.0 / 6.0) * da / opt.error_tolerance;
      if (error_ratio > 1.0 && h_try > opt.min_step) {
        ++res.rejected_steps;
        h = std::max(opt.min_step, h_try * std::clamp(0.9 * std::cbrt(1.0 / error_ratio), 0.2, 0.9));
        easy_steps = 0;
        continue;
      }
    }
    // Accept: final configuration, pseudo-accelerations, energies.
    for (int n = 0; n < m.n_nodes; ++n) X[n] = X[n] * lie::exp_se3(h_try * dq[n]);
    const double p0 = power;
    lam = lam1;
    v = v1;
    vd = vd1;
    a = a1;
    t = t1;
    ++res.steps;
    const double d0 = dissipation_rate;
    update_joint_coordinates(m, X, ws);
    compute_internal_forces(m, X, false, ws, {t});
    compute_constraints(m, X, lam, false, ws, {t});
    compute_joint_springs(m, X, &v, false, 0.0, ws, {t});
    compute_external_forces(m, X, 1.0, false, ws, t);
    load_energies(m, X, v, t, V_g, power);
    work += 0.5 * (p0 + power) * h_try;
    const double dp0 = drive_power;
    drive_power = ws.drive_power_rows + ws.drive_power_joints + ws.actuation_power;
    drive_work += 0.5 * (dp0 + drive_power) * h_try;
    dissipation_rate = ws.joint_power_dissipated;
    dissipated += 0.5 * (d0 + dissipation_rate) * h_try;
    if (lands_on_output || out_dt == 0.0) {
      emit(it);
      ++res.frames;
      if (out_dt > 0.0) next_output = std::min(t_end, (std::floor(t / out_dt + 0.5) + 1.0) * out_dt);
    }
    if (opt.adaptive && opt.error_tolerance > 0.0) {
      // Grow (or keep) the step from the error estimate: error ~ h^3.
      if (!lands_on_output || h_try >= h)
        h = std::min(h_max, h_try * std::clamp(0.9 * std::cbrt(1.0 / std::max(error_ratio, 1e-12)), 0.5, 2.0));
      if (it > 6) h = std::min(h, h_try);  // Newton is struggling: do not grow
    } else if (opt.adaptive && h < h_max && it <= 4 && ++easy_steps >= 4) {
      h = std::min(h_max, 2.0 * h);
      easy_steps = 0;
    }
  }
  res.time = t;
  res.X_WN = X;
  res.v = v;
  res.completed = t >= t_end - 1e-12 * t_end;
  if (res.completed)
    res.message = "integrated to t = " + fmt_number(t) + " s in " + std::to_string(res.steps) + " steps, " +
                  std::to_string(res.newton_iterations) + " Newton iterations";
  else
    res.message = "dynamic solve stopped at t = " + fmt_number(t) + " s: " + failure +
                  (opt.adaptive ? " (even at the minimum step)" : "");
  return res;
}

}  // namespace rf::solver
