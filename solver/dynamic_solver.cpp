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

#include "common/format_number.hpp"
#include "solver/check_argument.hpp"
#include "solver/controllers.hpp"
#include "solver/inertia.hpp"
#include "solver/input_names.hpp"
#include "solver/lie/se3.hpp"
#include "solver/sparse_lu.hpp"

namespace rf::solver {
namespace {

// The state's inputs for the assembly: null when none is set, so that the model alone is evaluated.
const Inputs* inputs_of(const State& s) {
  const Inputs& in = s.inputs;
  return in.joint_force.empty() && in.joint_target.empty() && in.load_level.empty() ? nullptr : &in;
}

// Gravitational potential of the gravity loads and power of the others at the current state.
void load_energies(const Model& m, const std::vector<SE3>& X, const std::vector<Vec6>& v, double t,
                   const Inputs* inputs, double& V_g, double& power) {
  V_g = 0.0;
  power = 0.0;
  Vec6 gen;
  Eigen::Matrix<double, 6, 3> dW;
  for (const NodalLoad& l : m.loads) {
    const double in = inputs ? input_at(inputs->load_level, l.source) : NAN;
    const double factor = !std::isnan(in) ? in : l.profile >= 0 ? m.profiles[l.profile].value(t) : 1.0;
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

// Names the element that turned most within itself (the helicoidal interpolation is valid below pi).
std::string worst_element_message(const Model& m, const Workspace& ws) {
  int worst = 0;
  double angle = 0.0;
  for (int e = 0; e < m.n_elements; ++e) {
    const double a = m.elem_length[e] * ws.elem_strain[e].tail<3>().norm();
    if (a > angle) angle = a, worst = e;
  }
  const int b = m.elem_beam[worst];
  return "beam '" + m.beam_name[b] + "' element " + std::to_string(worst - m.beam_elem_adr[b]) + " bends by about " +
         format_significant(angle, 6) + " rad within itself: use more elements";
}

// Generalized-alpha parameters (Chung & Hulbert 1993, as used by Arnold & Bruls 2007).
struct GeneralizedAlpha {
  double am, af, gamma, beta;
};

GeneralizedAlpha generalized_alpha(double rho_inf) {
  const double rho = std::clamp(rho_inf, 0.0, 1.0);
  GeneralizedAlpha p;
  p.am = (2.0 * rho - 1.0) / (rho + 1.0);
  p.af = rho / (rho + 1.0);
  p.gamma = 0.5 + p.af - p.am;
  p.beta = 0.25 * (p.gamma + 0.5) * (p.gamma + 0.5);
  return p;
}

// Sizes in model units: sqrt(|translation|^2 / Lc^2 + |rotation|^2).
double scaled_norm(const Vec6& d, double inv_l) {
  return std::sqrt(d.head<3>().squaredNorm() * inv_l * inv_l + d.tail<3>().squaredNorm());
}

// Solves [[M, B^T], [B, 0]] [v_dot; lambda] = [node_rhs; row_rhs] at the state's poses: M the node masses, B the
// joints' constraint rows, node_rhs (6 n_nodes) the forces on the nodes (the free dofs' entries are read),
// row_rhs (n_constraints) the rows' acceleration terms. Writes the free dofs of v_dot and lambda; false (and
// nothing written) when the system is singular. ws.g and ws.f are kept; ws.K is left holding the matrix. Allocates
// nothing once ws.mass_lu has been analysed.
bool solve_with_constraints(const Model& m, const State& s, Workspace& ws, const Eigen::VectorXd& node_rhs,
                            const Eigen::VectorXd& row_rhs, std::vector<Vec6>& vdot, Eigen::VectorXd& lambda) {
  const std::vector<Mat6>& M = m.node_mass;
  ws.g_kept = ws.g;
  ws.f_kept = ws.f;
  ws.mass_lambda0.setZero(ws.n_constraints);
  std::fill(ws.K.valuePtr(), ws.K.valuePtr() + ws.K.nonZeros(), 0.0);
  const DriveTime at{s.time, 1.0, inputs_of(s)};
  compute_constraints(m, s.X_WN, ws.mass_lambda0, true, ws, at);  // B and B^T (no stiffness at lambda = 0)
  Eigen::VectorXd& b = ws.mass_rhs;
  b.setZero(ws.n_free + ws.n_constraints);
  for (int n = 0; n < m.n_nodes; ++n) {
    const int* sc = &ws.node_scatter[36 * n];
    for (int i = 0; i < 36; ++i)
      if (sc[i] >= 0) ws.K.valuePtr()[sc[i]] += M[n](i / 6, i % 6);
    for (int k = 0; k < 6; ++k)
      if (const int fi = ws.free_index[6 * n + k]; fi >= 0) b[fi] = node_rhs[6 * n + k];
  }
  b.tail(ws.n_constraints) = row_rhs;
  if (!ws.mass_lu_analyzed) ws.mass_lu_analyzed = ws.mass_lu.analyze(ws.K);
  bool done = false;
  if (ws.mass_lu_analyzed && ws.mass_lu.factorize(ws.K)) {
    ws.mass_lu.solve_in_place(b);
    done = std::isfinite(b.sum());
    if (done) {
      for (int n = 0; n < m.n_nodes; ++n)
        for (int k = 0; k < 6; ++k)
          if (const int fi = ws.free_index[6 * n + k]; fi >= 0) vdot[n][k] = b[fi];
      lambda = b.tail(ws.n_constraints);
    }
  }
  ws.g = ws.g_kept;
  ws.f = ws.f_kept;
  return done;
}

// f - g + ad(v)^T M v per node into r (6 n_nodes): the forces that accelerate the nodes, with ws.g and ws.f at the
// state.
void accelerating_forces(const Model& m, const State& s, const Workspace& ws, Eigen::VectorXd& r) {
  r.resize(6 * m.n_nodes);
  for (int n = 0; n < m.n_nodes; ++n)
    r.segment<6>(6 * n) =
        ws.f.segment<6>(6 * n) - ws.g.segment<6>(6 * n) + lie::ad(s.v[n]).transpose() * (m.node_mass[n] * s.v[n]);
}

// Consistent initial accelerations and multipliers with joints: [[M, B^T], [B, 0]] (from rest: B v_dot = q_d'', the
// velocity terms vanish). ws.g and ws.f hold the internal and external forces at the state; false when the system is
// singular.
bool constrained_initial_accelerations(const Model& m, State& s, Workspace& ws) {
  const DriveTime at{s.time, 1.0, inputs_of(s)};
  Eigen::VectorXd rows = Eigen::VectorXd::Zero(ws.n_constraints);
  for (int r = 0; r < ws.n_constraints; ++r)
    if (m.constraints[r].kind == ConstraintRow::Kind::Coordinate)
      rows[r] = drive_value(m, m.constraints[r].joint, at).accel;
  Eigen::VectorXd forces;
  accelerating_forces(m, s, ws, forces);
  return solve_with_constraints(m, s, ws, forces, rows, s.vdot, s.lambda);
}

// M v_dot = node_rhs on the free dofs of each node, node by node (a pseudo-inverse where a node has no inertia in
// some direction: those accelerations are 0). Fixed-size matrices: nothing allocated.
void nodal_accelerations(const Model& m, const Eigen::VectorXd& node_rhs, std::vector<Vec6>& vdot) {
  using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  using SmallVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
  const std::vector<Mat6>& M = m.node_mass;
  for (int n = 0; n < m.n_nodes; ++n) {
    int free[6], count = 0;
    for (int k = 0; k < 6; ++k)
      if (!(m.node_fixed[n] & (1u << k))) free[count++] = k;
    if (count == 0) continue;
    Small Mf(count, count);
    SmallVec bf(count);
    for (int i = 0; i < count; ++i) {
      bf[i] = node_rhs[6 * n + free[i]];
      for (int j = 0; j < count; ++j) Mf(i, j) = M[n](free[i], free[j]);
    }
    const SmallVec x = Eigen::CompleteOrthogonalDecomposition<Small>(Mf).solve(bf);
    for (int i = 0; i < count; ++i) vdot[n][free[i]] = x[i];
  }
}

// Whether two sets of inputs hold the same values (NaN, the model's own, equal to NaN; a missing vector all NaN).
bool same_inputs(const Inputs& a, const Inputs& b) {
  auto same = [](const std::vector<double>& x, const std::vector<double>& y) {
    const size_t n = std::max(x.size(), y.size());
    for (size_t i = 0; i < n; ++i) {
      const double u = i < x.size() ? x[i] : NAN, w = i < y.size() ? y[i] : NAN;
      if (!(u == w || (std::isnan(u) && std::isnan(w)))) return false;
    }
    return true;
  };
  return same(a.joint_force, b.joint_force) && same(a.joint_target, b.joint_target) && same(a.load_level, b.load_level);
}

// f - g + ad(v)^T M v into r at the state with `inputs` in place of its own.
void accelerating_forces_with(const Model& m, const State& s, Workspace& ws, const Inputs& inputs, Eigen::VectorXd& r) {
  const DriveTime at{s.time, 1.0, &inputs};
  compute_internal_forces(m, s.X_WN, false, ws, at);
  compute_joint_springs(m, s.X_WN, s.joint_q, &s.v, false, 0.0, ws, at);
  compute_external_forces(m, s.X_WN, 1.0, false, ws, s.time, &inputs);
  accelerating_forces(m, s, ws, r);
}

// A held input that changed since the last step (a sampled controller's new command, a set_input) changes the forces
// at t_n by df at the same poses and twists, so the accelerations jump by the solution of
// [[M, B^T], [B, 0]] [dv_dot; dlambda] = [df; 0] (the velocity terms are the same on both sides of the jump). Added to
// v_dot, to the pseudo-accelerations a and to lambda, the next step starts from the state just after the jump; left
// out, the jump enters generalized-alpha's accelerations over the following steps, an O(h) error per jump: sampled
// control would be first order in the step. The commands of controllers that sample at every step are left out:
// they change by O(h) at every step, their zero-order hold is first order in h whatever the integrator does, and
// correcting them would cost a solve per step. A rigid motion drive's target that jumps moves the joint (a position
// constraint), which no acceleration corrects. The energy's powers at t_n are taken after the jump. Allocates nothing
// once the workspace has seen a first jump.
void correct_for_input_jump(const Model& m, State& s, Workspace& ws) {
  if (same_inputs(s.inputs, s.stepped_inputs)) return;
  Inputs& before = ws.inputs_before;
  before = s.stepped_inputs;
  auto keep_command = [&](const InputSlot& slot) {
    set_input_value(m, before, slot, input_at(input_values(s.inputs, slot.kind), slot.index));
  };
  for (const Controller& c : m.controllers) {
    if (c.sample_period > 0.0) continue;
    if (c.law == Controller::Law::Pid)
      keep_command(c.command);
    else
      for (const InputSlot& slot : c.commands) keep_command(slot);
  }
  if (same_inputs(s.inputs, before)) return;
  accelerating_forces_with(m, s, ws, before, ws.forces_before);
  accelerating_forces_with(m, s, ws, s.inputs, ws.force_jump);
  ws.force_jump -= ws.forces_before;
  ws.vdot_jump.assign(m.n_nodes, Vec6::Zero());
  bool constrained = false;
  if (ws.n_constraints > 0) {
    ws.lambda_trial.setZero(ws.n_constraints);  // the multipliers' jump (the Newton iterate is set again by the step)
    ws.mass_lambda0.setZero(ws.n_constraints);
    constrained = solve_with_constraints(m, s, ws, ws.force_jump, ws.mass_lambda0, ws.vdot_jump, ws.lambda_trial);
  }
  if (!constrained) nodal_accelerations(m, ws.force_jump, ws.vdot_jump);
  for (int n = 0; n < m.n_nodes; ++n) {
    s.vdot[n] += ws.vdot_jump[n];
    s.a[n] += ws.vdot_jump[n];
  }
  if (constrained) s.lambda += ws.lambda_trial;
  // The powers at t_n after the jump, for the trapezoidal rule of the next step (accept_step's energy balance).
  const DriveTime at{s.time, 1.0, &s.inputs};
  compute_internal_forces(m, s.X_WN, false, ws, at);
  compute_constraints(m, s.X_WN, s.lambda, false, ws, at);
  compute_joint_springs(m, s.X_WN, s.joint_q, &s.v, false, 0.0, ws, at);
  compute_external_forces(m, s.X_WN, 1.0, false, ws, s.time, &s.inputs);
  double gravitational = 0.0;
  load_energies(m, s.X_WN, s.v, s.time, &s.inputs, gravitational, s.energy.load_power);
  s.energy.drive_power = ws.drive_power_rows + ws.drive_power_joints + ws.actuation_power;
  s.energy.dissipation_rate = ws.joint_power_dissipated;
  s.stepped_inputs = s.inputs;
}

// Predictor of a step h: constant acceleration (v_dot_{n+1} = v_dot_n), then a, v and dq from the
// generalized-alpha relations, all linear in v_dot_{n+1}.
void predict_step(const Model& m, const State& s, Workspace& ws, const GeneralizedAlpha& ga, double h) {
  for (int n = 0; n < m.n_nodes; ++n) {
    ws.vdot1[n] = s.vdot[n];
    ws.a1[n] = ((1.0 - ga.af) * ws.vdot1[n] + ga.af * s.vdot[n] - ga.am * s.a[n]) / (1.0 - ga.am);
    ws.v1[n] = s.v[n] + h * (1.0 - ga.gamma) * s.a[n] + h * ga.gamma * ws.a1[n];
    ws.dq[n] = s.v[n] + (0.5 - ga.beta) * h * s.a[n] + ga.beta * h * ws.a1[n];
    for (int k = 0; k < 6; ++k)
      if (m.node_fixed[n] & (1u << k)) ws.v1[n][k] = 0.0, ws.dq[n][k] = 0.0, ws.vdot1[n][k] = 0.0;
  }
  ws.lambda_trial = s.lambda;
}

struct NewtonOutcome {
  bool converged = false;
  int iterations = 0;
  int factorizations = 0;
  std::string where;    // what failed, for the message
  int worst_node = -1;  // node of the largest correction of the last iteration
};

// Residual ws.rhs and, when refreshed, the iteration matrix in ws.K, both divided by beta': the stiffness part
// of the node block is scaled, then M + (gamma'/beta') C_t added; B T and B^T stay as they are.
void assemble_iteration(const Model& m, Workspace& ws, bool refresh, double bp, double gp) {
  const std::vector<Mat6>& M = m.node_mass;
  double* Kv = ws.K.valuePtr();
  if (refresh) scale_node_block(ws, 1.0 / bp);
  for (int n = 0; n < m.n_nodes; ++n) {
    Vec6 fin;
    Mat6 Ct;
    nodal_inertia_force(M[n], ws.v1[n], ws.vdot1[n], fin, refresh ? &Ct : nullptr);
    for (int i = 0; i < 6; ++i)
      if (const int fi = ws.free_index[6 * n + i]; fi >= 0)
        ws.rhs[fi] = (ws.f[6 * n + i] - ws.g[6 * n + i] - fin[i]) / bp;
    if (!refresh) continue;
    const Mat6 S = M[n] + (gp / bp) * Ct;
    const int* sc = &ws.node_scatter[36 * n];
    for (int i = 0; i < 36; ++i)
      if (sc[i] >= 0) Kv[sc[i]] += S(i / 6, i % 6);
  }
  for (int r = 0; r < ws.n_constraints; ++r) ws.rhs[ws.n_free + r] = -ws.phi[r];
}

// Applies the correction ws.dx: dq += dx / h, v += gamma' dx, v_dot += beta' dx, mu += beta' dx. Returns its
// scaled size and the node where it is largest.
double apply_correction(const Model& m, Workspace& ws, double h, double bp, double gp, int& worst_node) {
  const double inv_l = 1.0 / m.characteristic_length;
  double corr = 0.0;
  for (int n = 0; n < m.n_nodes; ++n) {
    Vec6 d = Vec6::Zero();
    for (int k = 0; k < 6; ++k)
      if (const int fi = ws.free_index[6 * n + k]; fi >= 0) d[k] = ws.dx[fi];
    ws.dq[n] += d / h;
    ws.v1[n] += gp * d;
    ws.vdot1[n] += bp * d;
    const double cn = scaled_norm(d, inv_l);
    if (cn > corr) corr = cn, worst_node = n;
  }
  for (int r = 0; r < ws.n_constraints; ++r) ws.lambda_trial[r] += bp * ws.dx[ws.n_free + r];
  return corr;
}

// Newton iterations of a step h ending at t1, from the predictor in ws. Joint multipliers are iterated as
// mu = lambda / beta' so that the matrix [[S / beta', B^T], [B T, 0]] keeps its conditioning as the step
// shrinks (Bottasso, Dopico & Trainelli 2008).
// Modified Newton: the iteration matrix is reused while the corrections contract fast (by 4 at least),
// across steps too when the step size is unchanged and the last step converged in a few iterations;
// otherwise it is rebuilt. Reused iterations need forces only.
NewtonOutcome iterate_step(const Model& m, const State& s, Workspace& ws, const DynamicOptions& opt,
                           const GeneralizedAlpha& ga, double h, double t1) {
  NewtonOutcome out;
  const double inv_l = 1.0 / m.characteristic_length;
  const double bp = (1.0 - ga.am) / (h * h * ga.beta * (1.0 - ga.af)), gp = ga.gamma / (h * ga.beta);
  bool refresh = !(ws.lu_step == h && ws.lu_step_iterations <= 3);
  const bool reused_at_start = !refresh;
  double corr_prev = INFINITY;
  int& it = out.iterations;
  for (; it <= opt.max_iterations; ++it) {
    double motion = 0.0;
    for (int n = 0; n < m.n_nodes; ++n) {
      const Vec6 hdq = h * ws.dq[n];
      ws.X_trial[n] = s.X_WN[n] * lie::exp_se3(hdq);
      if (refresh) ws.T[n] = lie::Jr_se3(hdq);
      motion = std::max(motion, scaled_norm(hdq, inv_l));
    }
    ws.tangent_right = &ws.T;
    const DriveTime at{t1, 1.0, inputs_of(s)};
    compute_internal_forces(m, ws.X_trial, refresh, ws, at);
    compute_constraints(m, ws.X_trial, ws.lambda_trial, refresh, ws, at);
    compute_joint_springs(m, ws.X_trial, s.joint_q, &ws.v1, refresh, gp, ws, at);
    compute_external_forces(m, ws.X_trial, 1.0, refresh, ws, t1, at.inputs);
    ws.tangent_right = nullptr;
    if (!std::isfinite(ws.g.sum()) || ws.max_relative_angle > 3.0) {
      out.where = ws.max_relative_angle > 3.0 ? worst_element_message(m, ws) : "non-finite forces";
      break;
    }
    assemble_iteration(m, ws, refresh, bp, gp);
    if (refresh) {
      ws.lu_step = -1.0;
      ++out.factorizations;
      if (!ws.lu.factorize(ws.K)) {
        out.where = "singular iteration matrix (a mechanism without inertia, or a locked drive)";
        break;
      }
      ws.lu_step = h;
    }
    ws.dx = ws.rhs;
    ws.lu.solve_in_place(ws.dx);
    const double corr = apply_correction(m, ws, h, bp, gp, out.worst_node);
    if (!std::isfinite(corr)) break;
    // The remaining error after a correction is of the order of the next correction: at most a
    // quarter of this one while the iteration contracts as required below.
    // A matrix from an earlier step has not shown its contraction yet: one more iteration.
    if (corr <= opt.tolerance * std::max(motion, 1e-3 * h) + 1e-15 && !(reused_at_start && it == 0)) {
      out.converged = true;
      ++it;
      break;
    }
    refresh = !(corr < 0.25 * corr_prev) && it > 0;
    // After a first correction larger than a tenth of the step's motion the predictor was poor, and so
    // is the matrix built at it: rebuild it once at the corrected state.
    if (it == 0) refresh = corr > 0.1 * std::max(motion, 1e-3 * h);
    corr_prev = corr;
  }
  ws.lu_step_iterations = it;
  return out;
}

// Local error estimate of a converged step h relative to options.error_tolerance (Zienkiewicz & Xie 1991):
// h^2 |beta - 1/6| |a_{n+1} - a_n|; 0 without error control.
double local_error_ratio(const Model& m, const State& s, const Workspace& ws, const DynamicOptions& opt,
                         const GeneralizedAlpha& ga, double h) {
  if (!(opt.adaptive && opt.error_tolerance > 0.0)) return 0.0;
  const double inv_l = 1.0 / m.characteristic_length;
  double da = 0.0;
  for (int n = 0; n < m.n_nodes; ++n) da = std::max(da, scaled_norm(ws.a1[n] - s.a[n], inv_l));
  return h * h * std::abs(ga.beta - 1.0 / 6.0) * da / opt.error_tolerance;
}

// Makes the converged step h the state: final configuration, pseudo-accelerations, joint coordinates, the
// forces at the new state in ws, and the energy balance (trapezoidal rule on the powers).
void accept_step(const Model& m, State& s, Workspace& ws, double h) {
  for (int n = 0; n < m.n_nodes; ++n) s.X_WN[n] = s.X_WN[n] * lie::exp_se3(h * ws.dq[n]);
  s.stepped_inputs = s.inputs;  // what the step's accelerations and powers are made with
  EnergyBalance& e = s.energy;
  const double p0 = e.load_power;
  s.lambda = ws.lambda_trial;
  s.v = ws.v1;
  s.vdot = ws.vdot1;
  s.a = ws.a1;
  s.time = s.time + h;
  const double t = s.time;
  const double d0 = e.dissipation_rate;
  update_joint_coordinates(m, s.X_WN, s.joint_q);
  const DriveTime at{t, 1.0, inputs_of(s)};
  compute_internal_forces(m, s.X_WN, false, ws, at);
  compute_constraints(m, s.X_WN, s.lambda, false, ws, at);
  compute_joint_springs(m, s.X_WN, s.joint_q, &s.v, false, 0.0, ws, at);
  compute_external_forces(m, s.X_WN, 1.0, false, ws, t, at.inputs);
  load_energies(m, s.X_WN, s.v, t, at.inputs, e.gravitational, e.load_power);
  e.external_work += 0.5 * (p0 + e.load_power) * h;
  const double dp0 = e.drive_power;
  e.drive_power = ws.drive_power_rows + ws.drive_power_joints + ws.actuation_power;
  e.drive_work += 0.5 * (dp0 + e.drive_power) * h;
  e.dissipation_rate = ws.joint_power_dissipated;
  e.dissipated += 0.5 * (d0 + e.dissipation_rate) * h;
}

// The step to try after an accepted step h_try (which ended on an output time when on_output).
void size_next_step(StepControl& c, const DynamicOptions& opt, double h_try, bool on_output, int iterations,
                    double error_ratio) {
  const double h_max = opt.step;
  double& h = c.h;
  if (opt.adaptive && opt.error_tolerance > 0.0) {
    // Grow (or keep) the step from the error estimate: error ~ h^3.
    if (!on_output || h_try >= h)
      h = std::min(h_max, h_try * std::clamp(0.9 * std::cbrt(1.0 / std::max(error_ratio, 1e-12)), 0.5, 2.0));
    if (iterations > 6) h = std::min(h, h_try);  // Newton is struggling: do not grow
  } else if (opt.adaptive && h < h_max && iterations <= 4 && ++c.easy_steps >= 4) {
    h = std::min(h_max, 2.0 * h);
    c.easy_steps = 0;
  }
}

}  // namespace

double elastic_energy(const Model& m, const Workspace& ws) {
  double W = 0.0;
  // (L/2) (eps - eps_rest)^T C (eps - eps_rest): measured from the rest strain, actuation shifts included.
  const bool actuated = !ws.elem_rest_strain.empty();
  for (int e = 0; e < m.n_elements; ++e) {
    const Vec6 elastic =
        actuated ? Vec6(ws.elem_strain[e] - (ws.elem_rest_strain[e] - m.elem_strain0[e])) : ws.elem_strain[e];
    W += 0.5 * m.elem_length[e] * elastic.dot(ws.elem_stress[e]);
  }
  return W;
}


void check_dynamic_options(const DynamicOptions& o) {
  const auto finite = [](double x) { return std::isfinite(x); };
  check_argument(finite(o.duration) && o.duration >= 0.0, "DynamicOptions::duration", "finite and >= 0", o.duration);
  check_argument(finite(o.step) && o.step > 0.0, "DynamicOptions::step", "finite and > 0", o.step);
  check_argument(finite(o.output_interval) && o.output_interval >= 0.0, "DynamicOptions::output_interval",
                 "finite and >= 0", o.output_interval);
  check_argument(o.rho_inf >= 0.0 && o.rho_inf <= 1.0, "DynamicOptions::rho_inf", "in [0, 1]", o.rho_inf);
  check_argument(o.max_iterations >= 1, "DynamicOptions::max_iterations", "at least 1", o.max_iterations);
  check_argument(finite(o.tolerance) && o.tolerance > 0.0, "DynamicOptions::tolerance", "finite and > 0",
                 o.tolerance);
  check_argument(finite(o.min_step) && o.min_step > 0.0, "DynamicOptions::min_step", "finite and > 0", o.min_step);
  check_argument(finite(o.error_tolerance) && o.error_tolerance >= 0.0, "DynamicOptions::error_tolerance",
                 "finite and >= 0", o.error_tolerance);
}

State initial_dynamic_state(const Model& m, Workspace& ws, const std::vector<Vec6>* initial_velocity,
                            const std::vector<SE3>* initial_pose, const Inputs* inputs) {
  if (initial_pose) {
    check_argument_size(static_cast<long long>(initial_pose->size()), m.n_nodes, "initial_pose (node poses, n_nodes)");
    check_finite(*initial_pose, "initial_pose");
  }
  if (initial_velocity) {
    check_argument_size(static_cast<long long>(initial_velocity->size()), m.n_nodes,
                        "initial_velocity (node body twists, n_nodes)");
    check_finite(*initial_velocity, "initial_velocity");
  }
  check_argument_size(ws.n_dof, 6LL * m.n_nodes, "ws.n_dof (a workspace from make_workspace(model))");
  State s = make_state(m);
  s.load_factor = 1.0;
  if (inputs) {
    s.inputs = *inputs;
    check_state(m, s);  // the inputs' sizes
  }
  if (initial_pose) s.X_WN = *initial_pose;
  update_joint_coordinates(m, s.X_WN, s.joint_q);
  if (initial_velocity) s.v = *initial_velocity;
  else if (!m.node_v0.empty()) s.v = m.node_v0;
  // Held dofs do not move.
  for (int n = 0; n < m.n_nodes; ++n)
    for (int k = 0; k < 6; ++k)
      if (m.node_fixed[n] & (1u << k)) s.v[n][k] = 0.0;
  // The controllers' first sample, so that their commands are in the initial accelerations.
  if (!m.controllers.empty()) update_controllers(m, s);

  // Consistent initial accelerations (and multipliers, with joints).
  const double t = s.time;
  const DriveTime at{t, 1.0, inputs_of(s)};
  compute_internal_forces(m, s.X_WN, false, ws, at);
  compute_joint_springs(m, s.X_WN, s.joint_q, &s.v, false, 0.0, ws, at);
  compute_external_forces(m, s.X_WN, 1.0, false, ws, t, at.inputs);
  const bool constrained_done = ws.n_constraints > 0 && constrained_initial_accelerations(m, s, ws);
  if (!constrained_done) {
    Eigen::VectorXd forces;
    accelerating_forces(m, s, ws, forces);
    nodal_accelerations(m, forces, s.vdot);
  }
  s.a = s.vdot;

  compute_constraints(m, s.X_WN, s.lambda, false, ws, at);
  compute_joint_springs(m, s.X_WN, s.joint_q, &s.v, false, 0.0, ws, at);
  s.energy.dissipation_rate = ws.joint_power_dissipated;
  s.energy.drive_power = ws.drive_power_rows + ws.drive_power_joints + ws.actuation_power;
  load_energies(m, s.X_WN, s.v, t, at.inputs, s.energy.gravitational, s.energy.load_power);
  s.stepped_inputs = s.inputs;
  // correct_for_input_jump's buffers, so that a first jump allocates nothing either.
  ws.inputs_before = s.inputs;
  ws.forces_before.resize(ws.n_dof);
  ws.force_jump.resize(ws.n_dof);
  ws.g_kept.resize(ws.n_dof);
  ws.f_kept.resize(ws.n_dof);
  ws.vdot_jump.assign(m.n_nodes, Vec6::Zero());
  return s;
}

StepReport step_dynamic(const Model& m, State& s, Workspace& ws, const DynamicOptions& opt, double t_output) {
  check_dynamic_options(opt);
  check_state(m, s);
  check_argument_size(ws.n_dof, 6LL * m.n_nodes, "ws.n_dof (a workspace from make_workspace(model))");
  check_argument_size(ws.n_constraints, static_cast<long long>(m.constraints.size()),
                      "ws.n_constraints (a workspace from make_workspace(model))");
  const double t_end = opt.duration;
  if (!(s.time < t_end - 1e-12 * t_end))
    throw std::invalid_argument("state.time = " + format_significant(s.time, 6) +
                                " s has reached DynamicOptions::duration = " + format_significant(t_end, 6) +
                                " s: nothing left to integrate");
  if (t_output <= s.time || std::isnan(t_output))
    throw std::invalid_argument("t_output = " + format_significant(t_output, 6) +
                                " s must be after state.time = " + format_significant(s.time, 6) + " s");
  const GeneralizedAlpha ga = generalized_alpha(opt.rho_inf);
  const double out_dt = opt.output_interval > 0.0 ? opt.output_interval : 0.0;
  StepControl& c = s.control;
  if (c.h <= 0.0) c.h = opt.step;
  StepReport report;
  correct_for_input_jump(m, s, ws);
  const double t_sample = m.controllers.empty() ? INFINITY : next_sampling_time(m, s);
  for (;;) {
    double h_try = std::min(c.h, t_end - s.time);
    bool on_output = false, on_sample = false;
    const double tol = 1e-12 * (out_dt > 0.0 ? out_dt : opt.step);
    // A controller's sampling instant before the output time ends the step there (no output).
    if (s.time + h_try >= t_sample - tol && t_sample < t_output - tol) {
      h_try = t_sample - s.time;
      on_sample = true;
    } else if (std::isfinite(t_output) && s.time + h_try >= t_output - tol) {
      h_try = t_output - s.time;
      on_output = true;
    }
    if (s.time + h_try >= t_end - 1e-12 * t_end) on_output = true;
    const double t1 = s.time + h_try;
    predict_step(m, s, ws, ga, h_try);
    const NewtonOutcome n = iterate_step(m, s, ws, opt, ga, h_try, t1);
    report.newton_iterations += n.iterations;
    report.factorizations += n.factorizations;
    if (!n.converged) {
      ++report.rejected;
      std::string where = n.where;
      if (where.empty() && n.worst_node >= 0) where = "largest correction at node '" + m.node_name[n.worst_node] + "'";
      report.failure = "Newton did not converge at t = " + format_significant(t1, 6) + " s with step " +
                       format_significant(h_try, 6) + " s" + (where.empty() ? "" : " (" + where + ")");
      if (!opt.adaptive || h_try * 0.5 < opt.min_step) return report;
      c.h = 0.5 * h_try;
      c.easy_steps = 0;
      continue;
    }
    for (int k = 0; k < m.n_nodes; ++k)
      ws.a1[k] = ((1.0 - ga.af) * ws.vdot1[k] + ga.af * s.vdot[k] - ga.am * s.a[k]) / (1.0 - ga.am);
    const double error_ratio = local_error_ratio(m, s, ws, opt, ga, h_try);
    if (error_ratio > 1.0 && h_try > opt.min_step) {
      ++report.rejected;
      c.h = std::max(opt.min_step, h_try * std::clamp(0.9 * std::cbrt(1.0 / error_ratio), 0.2, 0.9));
      c.easy_steps = 0;
      continue;
    }
    accept_step(m, s, ws, h_try);
    size_next_step(c, opt, h_try, on_output || on_sample, n.iterations, error_ratio);
    if (!m.controllers.empty()) {
      try {
        update_controllers(m, s);
      } catch (const ControllerError& e) {
        report.controller_failure = e.what();
      }
    }
    report.accepted = true;
    report.h = h_try;
    report.iterations = n.iterations;
    report.on_output = on_output;
    report.failure.clear();
    return report;
  }
}

DynamicResult solve_dynamic(const Model& m, const DynamicOptions& opt,
                            const std::function<void(const DynamicFrame&)>& on_frame,
                            const std::vector<Vec6>* initial_velocity, const std::vector<SE3>* initial_pose) {
  check_dynamic_options(opt);
  DynamicResult res;
  Workspace ws = make_workspace(m);
  State s;
  try {
    s = initial_dynamic_state(m, ws, initial_velocity, initial_pose, opt.inputs);
  } catch (const ControllerError& e) {  // the first sample, at t = 0
    res.X_WN = initial_pose ? *initial_pose : m.node_X0;
    res.v = initial_velocity ? *initial_velocity : std::vector<Vec6>(m.n_nodes, Vec6::Zero());
    res.message = std::string("dynamic solve stopped at t = 0 s: ") + e.what();
    return res;
  }
  auto emit = [&](int iterations) {
    if (on_frame) {
      DynamicFrame f;
      f.step = res.frames;
      f.time = s.time;
      f.X_WN = &s.X_WN;
      f.v = &s.v;
      f.vdot = &s.vdot;
      f.ws = &ws;
      f.kinetic = kinetic_energy(m.node_mass, s.v);
      f.elastic = elastic_energy(m, ws) + ws.joint_energy;
      f.dissipated = s.energy.dissipated;
      f.constraint_forces = &s.lambda;
      f.gravitational = s.energy.gravitational;
      f.external_work = s.energy.external_work;
      f.drive_work = s.energy.drive_work;
      f.iterations = iterations;
      f.joint_q = &s.joint_q;
      f.state = &s;
      on_frame(f);
    }
    ++res.frames;
  };
  emit(0);
  if (opt.control) opt.control(s, ws);

  const double out_dt = opt.output_interval > 0.0 ? opt.output_interval : 0.0;
  double next_output = out_dt > 0.0 ? out_dt : INFINITY;
  const double t_end = opt.duration;
  std::string failure;
  bool controller_stopped = false;
  while (s.time < t_end - 1e-12 * t_end) {
    const StepReport step = step_dynamic(m, s, ws, opt, next_output);
    res.newton_iterations += step.newton_iterations;
    res.rejected_steps += step.rejected;
    res.factorizations += step.factorizations;
    if (!step.accepted) {
      failure = step.failure;
      break;
    }
    ++res.steps;
    if (step.on_output || out_dt == 0.0 || !step.controller_failure.empty()) {
      emit(step.iterations);
      if (out_dt > 0.0) next_output = std::min(t_end, (std::floor(s.time / out_dt + 0.5) + 1.0) * out_dt);
    }
    if (!step.controller_failure.empty()) {
      failure = step.controller_failure;
      controller_stopped = true;
      break;
    }
    if (opt.control) opt.control(s, ws);
    if (opt.stop && opt.stop->load() && s.time < t_end - 1e-12 * t_end) {
      res.interrupted = true;
      break;
    }
  }
  res.time = s.time;
  res.X_WN = s.X_WN;
  res.v = s.v;
  res.completed = !controller_stopped && s.time >= t_end - 1e-12 * t_end;
  if (res.completed)
    res.message = "integrated to t = " + format_significant(s.time, 6) + " s in " + std::to_string(res.steps) +
                  " steps, " + std::to_string(res.newton_iterations) + " Newton iterations";
  else if (res.interrupted)
    res.message = "interrupted at t = " + format_significant(s.time, 6) + " s after " + std::to_string(res.steps) +
                  " steps";
  else
    res.message = "dynamic solve stopped at t = " + format_significant(s.time, 6) + " s: " + failure +
                  (opt.adaptive && !controller_stopped ? " (even at the minimum step)" : "");
  return res;
}

}  // namespace rf::solver
