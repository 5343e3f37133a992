// solver/static_solver.cpp — Newton-Raphson with load stepping, cut-back and a secant predictor.
//
// Step control. The size of the first Newton correction of an increment measures how far the predictor
// was from the solution; the next increment is scaled so that this correction stays near a target
// (the correction grows like dlambda for the first increment and like dlambda^2 with the secant
// predictor). An increment whose first correction turns a node by more than kMaxFirstRotation is cut
// at once, before any iteration is wasted on it. Divergence, a non-finite residual or an element
// turning past the logarithm's range cuts the increment in half.
#include "solver/static_solver.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "common/format_number.hpp"
#include "solver/check_argument.hpp"
#include "solver/lie/se3.hpp"
#include "solver/rest_linearisation.hpp"

namespace rf::solver {
namespace {

constexpr double kMaxElementAngle = 3.0;     // the logarithm is smooth only below pi [rad]
constexpr double kMaxFirstRotation = 0.5;    // largest nodal rotation of a first correction [rad]
constexpr double kMaxFirstRotationUnpredicted = 0.25;  // the same without a predictor (linear response)
constexpr double kTargetFirstCorrection = 0.25;  // scaled size of the first correction we aim for
constexpr double kMaxGrowth = 4.0;               // largest increase of the increment from one to the next

struct Correction {
  double scaled_norm = 0.0;   // max over nodes of sqrt(|dU|^2 / Lc^2 + |dW|^2)
  double max_rotation = 0.0;  // largest nodal |dW| [rad]
};

// Applies H <- H exp(dh) at every node and measures the correction.
Correction apply_correction(const Model& m, const Workspace& ws, const Eigen::VectorXd& dx, std::vector<SE3>& X) {
  const double inv_l = 1.0 / m.characteristic_length;
  Correction c;
  for (int n = 0; n < m.n_nodes; ++n) {
    Vec6 dh = Vec6::Zero();
    bool any = false;
    for (int k = 0; k < 6; ++k) {
      const int fi = ws.free_index[6 * n + k];
      if (fi >= 0) dh[k] = dx[fi], any = true;
    }
    if (!any) continue;
    c.scaled_norm = std::max(c.scaled_norm, dh.head<3>().squaredNorm() * inv_l * inv_l + dh.tail<3>().squaredNorm());
    c.max_rotation = std::max(c.max_rotation, dh.tail<3>().norm());
    X[n] = X[n] * lie::exp_se3(dh);
  }
  c.scaled_norm = std::sqrt(c.scaled_norm);
  return c;
}

// A spanning forest of the node graph (edges: beam elements), rooted at supported nodes, in BFS order.
// The predictor extrapolates each edge's relative pose in its logarithm (the element's strain), which is
// exact for paths along which the strains vary linearly with the load (the roll-up), and propagates
// the prediction from the roots, so that lever arms do not amplify extrapolation errors.
struct PredictorTree {
  std::vector<int> order;   // nodes, parents before children
  std::vector<int> parent;  // (n_nodes) parent node, -1 for a root
};

PredictorTree build_predictor_tree(const Model& m) {
  PredictorTree t;
  t.parent.assign(m.n_nodes, -1);
  std::vector<std::vector<int>> adj(m.n_nodes);
  for (int e = 0; e < m.n_elements; ++e) {
    adj[m.elem_node_a[e]].push_back(m.elem_node_b[e]);
    adj[m.elem_node_b[e]].push_back(m.elem_node_a[e]);
  }
  std::vector<char> seen(m.n_nodes, 0);
  auto bfs = [&](int root) {
    seen[root] = 1;
    size_t head = t.order.size();
    t.order.push_back(root);
    while (head < t.order.size()) {
      const int n = t.order[head++];
      for (int c : adj[n])
        if (!seen[c]) seen[c] = 1, t.parent[c] = n, t.order.push_back(c);
    }
  };
  for (int n = 0; n < m.n_nodes; ++n)
    if (m.node_fixed[n] && !seen[n]) bfs(n);
  for (int n = 0; n < m.n_nodes; ++n)
    if (!seen[n]) bfs(n);
  return t;
}

// X_pred = extrapolation of (X_prev, X) by `ratio` of the last increment.
void predict(const PredictorTree& t, const std::vector<SE3>& X_prev, const std::vector<SE3>& X,
             double ratio, std::vector<SE3>& X_pred) {
  for (int n : t.order) {
    const int p = t.parent[n];
    if (p < 0) {
      X_pred[n] = X[n] * lie::exp_se3(ratio * lie::log_se3(X_prev[n].inverse() * X[n]));
      continue;
    }
    const Vec6 d = lie::log_se3(X[p].inverse() * X[n]);
    const Vec6 d_prev = lie::log_se3(X_prev[p].inverse() * X_prev[n]);
    Vec6 d_pred = d + ratio * (d - d_prev);
    if (d_pred.tail<3>().norm() > 2.5 || d.tail<3>().norm() > 2.5) d_pred = d;  // near the log's cut
    X_pred[n] = X_pred[p] * lie::exp_se3(d_pred);
  }
}

// Forces (and, when tangent, the tangent into ws.K) at poses X, multipliers lam and load factor lambda.
void evaluate(const Model& m, const std::vector<SE3>& X, const Eigen::VectorXd& lam, const std::vector<double>& joint_q,
              double lambda, bool tangent, Workspace& ws) {
  compute_internal_forces(m, X, tangent, ws, {NAN, lambda});
  compute_constraints(m, X, lam, tangent, ws, {NAN, lambda});
  compute_joint_springs(m, X, joint_q, nullptr, tangent, 0.0, ws, {NAN, lambda});
  compute_external_forces(m, X, lambda, tangent, ws);
}

// Largest constraint violation, lengths scaled by the model size.
double violation(const Model& m, const Workspace& ws) {
  double v = 0.0;
  for (int r = 0; r < ws.n_constraints; ++r)
    v = std::max(v, std::abs(ws.phi[r]) * (row_is_angular(m.joints[m.constraints[r].joint], m.constraints[r])
                                               ? 1.0 : 1.0 / m.characteristic_length));
  return v;
}

// Largest nodal rotation of the correction ws.dx [rad].
double largest_rotation(const Model& m, const Workspace& ws) {
  double max_rot = 0.0;
  for (int k = 0; k < m.n_nodes; ++k) {
    double w2 = 0.0;
    for (int j = 3; j < 6; ++j)
      if (const int fi = ws.free_index[6 * k + j]; fi >= 0) w2 += ws.dx[fi] * ws.dx[fi];
    max_rot = std::max(max_rot, w2);
  }
  return std::sqrt(max_rot);
}

struct Newton {
  bool converged = false;
  int iterations = 0;
  double first_correction = 0.0;
  double cut = 0.5;  // factor applied to dlambda when the increment fails
  bool forces_at_end = false;  // converged on a forces-only evaluation: ws holds the forces at the final iterate
  std::string failure;
};

// Newton at load factor `target` from Xs (updated in place), iterating the multipliers ws.lambda_trial.
Newton newton(const Model& m, const State& s, Workspace& ws, const StaticOptions& opt, std::vector<SE3>& Xs,
              double target, bool predicted) {
  Newton n;
  double dx_norm = INFINITY, dx_prev = INFINITY;
  int& it = n.iterations;
  for (;; ++it) {
    // After a correction below the tolerance the next check is expected to pass: forces only.
    const bool tangent = !(it > 0 && dx_norm <= opt.increment_tolerance);
    evaluate(m, Xs, ws.lambda_trial, s.joint_q, target, tangent, ws);
    const ResidualNorms nr = residual_norms(m, ws);
    if (!std::isfinite(nr.residual)) { n.failure = "the residual is not finite"; break; }
    if (ws.max_relative_angle > kMaxElementAngle) {
      n.failure = "an element turned by more than 3 rad across its length (use more elements)";
      break;
    }
    // Rounding in stiff terms sets a floor under the residual (ws.force_roundoff).
    const double r_tol = std::max(opt.residual_tolerance * nr.reference, ws.force_roundoff);
    // Converged: residual and correction below their tolerances; or the correction has reached the
    // working precision (1e-2 of its tolerance) with the residual at its rounding floor, which on
    // long stiff chains (thousands of elements, EA/EI = 1e6) sits somewhat above the estimate.
    const bool assembled = violation(m, ws) <= opt.increment_tolerance;
    const bool at_precision = it > 0 && dx_norm <= 1e-2 * opt.increment_tolerance && nr.residual <= 1e2 * r_tol;
    if (assembled && (nr.reference == 0.0 || at_precision ||
                      (nr.residual <= r_tol && it > 0 && dx_norm <= opt.increment_tolerance))) {
      n.converged = true;
      n.forces_at_end = !tangent;
      break;
    }
    if (!tangent) evaluate(m, Xs, ws.lambda_trial, s.joint_q, target, true, ws);  // the tangent is needed after all
    if (it >= opt.max_iterations) {
      n.failure = "Newton did not converge in " + std::to_string(it) + " iterations";
      break;
    }
    // Stiff beams give non-monotone but convergent sequences: only a clear blow-up counts as divergence.
    if (it >= 3 && dx_norm > 4.0 * dx_prev && dx_norm > 1.0) { n.failure = "Newton diverged"; break; }
    for (int i = 0; i < ws.n_dof; ++i)
      if (ws.free_index[i] >= 0) ws.rhs[ws.free_index[i]] = ws.f[i] - ws.g[i];
    for (int r = 0; r < ws.n_constraints; ++r) ws.rhs[ws.n_free + r] = -ws.phi[r];
    if (!ws.lu.factorize(ws.K)) {
      n.failure = "the tangent stiffness is singular";
      break;
    }
    ws.dx = ws.rhs;
    ws.lu.solve_in_place(ws.dx);
    if (it == 0) {
      // A first correction that turns a node by more than the limit is outside Newton's
      // convergence radius: shrink the increment right away in proportion.
      const double max_rot = largest_rotation(m, ws);
      if (!std::isfinite(max_rot)) { n.failure = "the Newton correction is not finite"; break; }
      const double limit = predicted ? kMaxFirstRotation : kMaxFirstRotationUnpredicted;
      if (max_rot > limit) {
        const double ratio = limit / max_rot;
        n.cut = std::clamp(0.9 * (predicted ? std::sqrt(ratio) : ratio), 0.01, 0.5);
        n.failure = "the first Newton correction turned a node by " + format_significant(max_rot, 6) + " rad";
        it = 1;
        break;
      }
    }
    dx_prev = dx_norm;
    dx_norm = apply_correction(m, ws, ws.dx, Xs).scaled_norm;
    for (int r = 0; r < ws.n_constraints; ++r) ws.lambda_trial[r] += ws.dx[ws.n_free + r];
    if (it == 0) n.first_correction = dx_norm;
    if (!std::isfinite(dx_norm)) { n.failure = "the Newton correction is not finite"; break; }
  }
  return n;
}

// After a converged increment, det K of the (nearly) converged state is known from the last
// factorisation. A sign different from the reference one means an odd number of eigenvalues crossed
// zero: the equilibrium found is unstable (a bifurcation or limit point was passed). The critical load
// is then bracketed by bisection along the followed path, and Newton restarts just past it from the
// state displaced along the critical mode (inverse iteration with the last factorisation), both ways,
// with growing amplitudes; a stable equilibrium there continues the solution.
bool try_mode_perturbations(const Model& m, const State& s, Workspace& ws, const StaticOptions& opt,
                            std::vector<SE3>& Xs, double target, IncrementReport& report) {
  Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(ws.n_free + ws.n_constraints, 1.0, 2.0);
  for (int k = 0; k < 12; ++k) {
    ws.lu.solve_in_place(v);
    v /= v.cwiseAbs().maxCoeff();
  }
  double peak = 0.0;  // largest nodal component, lengths scaled by the model size
  for (int k = 0; k < m.n_nodes; ++k)
    for (int j = 0; j < 6; ++j)
      if (const int fi = ws.free_index[6 * k + j]; fi >= 0)
        peak = std::max(peak, std::abs(v[fi]) * (j < 3 ? 1.0 / m.characteristic_length : 1.0));
  for (double amplitude : {0.02, 0.05, 0.1, 0.3}) {
    for (double sign : {1.0, -1.0}) {
      std::vector<SE3> Xp = Xs;
      const Eigen::VectorXd d = (sign * amplitude / peak) * v;
      apply_correction(m, ws, d, Xp);
      const Newton n = newton(m, s, ws, opt, Xp, target, false);
      report.newton_iterations += n.iterations;
      if (n.converged && ws.lu.determinant_sign() == s.control.reference_sign) {
        Xs = Xp;
        return true;
      }
    }
  }
  return false;
}

// Stable state X_lo at lo (the state's), unstable X_hi at hi. On success X_hi is a stable state at hi (just
// past the critical load), with hi updated.
bool switch_branch(const Model& m, const State& s, Workspace& ws, const StaticOptions& opt, std::vector<SE3>& X_hi,
                   double& hi, IncrementReport& report) {
  std::vector<SE3> X_lo = s.X_WN;
  double lo = s.load_factor;
  for (int k = 0; k < 10 && hi - lo > 1e-4 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    std::vector<SE3> Xm = X_lo;
    const Newton n = newton(m, s, ws, opt, Xm, mid, false);
    report.newton_iterations += n.iterations;
    if (!n.converged) break;
    if (ws.lu.determinant_sign() == s.control.reference_sign) lo = mid, X_lo = Xm;
    else hi = mid, X_hi = Xm;
  }
  // Refactorise at the unstable state so that the inverse iteration finds its critical mode.
  evaluate(m, X_hi, s.lambda, s.joint_q, hi, true, ws);
  if (!ws.lu.factorize(ws.K)) return false;
  return try_mode_perturbations(m, s, ws, opt, X_hi, hi, report);
}

// The sign of det K at the state, which a stable load path keeps; false when K is singular there.
bool factorize_reference(const Model& m, State& s, Workspace& ws) {
  evaluate(m, s.X_WN, s.lambda, s.joint_q, s.load_factor, true, ws);
  if (!ws.lu.factorize(ws.K)) return false;
  s.control.reference_sign = ws.lu.determinant_sign();
  return true;
}

// Makes the converged trial state (ws.X_trial, ws.lambda_trial at `target`) the state, switching to a stable
// branch first when it is unstable, and sizes the next increment.
void accept_increment(const Model& m, State& s, Workspace& ws, const StaticOptions& opt, const Newton& n,
                      double target, bool predicted, IncrementReport& report) {
  StepControl& c = s.control;
  const double lambda = s.load_factor;
  double reached = target;
  bool restart_predictor = false;
  // ws holds the forces, strains and stresses of the converged iterate as Newton's last evaluation left them,
  // unless the branch search evaluates elsewhere; joint coordinates updated below can change the turn a revolute
  // angle is counted in, so with joints they are evaluated again.
  bool ws_at_state = n.forces_at_end && m.joints.empty();
  if (ws.lu.determinant_sign() != c.reference_sign) {
    ws_at_state = false;
    std::vector<SE3> X_hi = ws.X_trial;
    double hi = target;
    if (switch_branch(m, s, ws, opt, X_hi, hi, report)) {
      report.warnings.push_back("between load factors " + format_significant(lambda, 6) + " and " +
                                format_significant(target, 6) +
                                " the followed equilibrium became unstable (critical load factor about " +
                                format_significant(hi, 6) + "); the solution continued on a stable branch");
      ws.X_trial = X_hi;
      reached = hi;
      restart_predictor = true;
    } else {
      report.warnings.push_back("at load factor " + format_significant(target, 6) +
                                " the equilibrium is unstable (the "
                                "tangent stiffness lost its definiteness) and no stable branch was found nearby");
    }
  }
  c.X_prev = s.X_WN;
  s.X_WN = ws.X_trial;
  s.lambda = ws.lambda_trial;
  const double accepted = reached - lambda;
  c.last_dlambda = restart_predictor ? 0.0 : accepted;
  s.load_factor = reached;
  update_joint_coordinates(m, s.X_WN, s.joint_q);
  if (!ws_at_state) evaluate(m, s.X_WN, s.lambda, s.joint_q, s.load_factor, false, ws);  // forces, strains, stresses
  // Next increment: aim the first correction at kTargetFirstCorrection (order 2 with a predictor).
  double grow = 2.0;
  if (n.first_correction > 0.0) {
    const double q = kTargetFirstCorrection / n.first_correction;
    grow = predicted ? std::sqrt(q) : q;
  }
  if (n.iterations > 8) grow = std::min(grow, 0.7);
  c.dlambda = accepted * std::clamp(grow, 0.5, kMaxGrowth);
  if (restart_predictor) c.dlambda = std::max(0.05 * (1.0 - s.load_factor), 1e-3);  // leave the critical point gently
}

// Models up to this many constrained dofs get the free motion of a singular unloaded stiffness named (a dense
// symmetric eigenproblem, 0.1 s at this size); larger ones get the general message.
constexpr int kMaxDiagnosedDofs = 600;

// The part a node belongs to: a beam node's name is "BEAM.i", a rigid body's node is named as the body.
std::string part_of_node(const std::string& node) {
  const auto dot = node.rfind('.');
  if (dot == std::string::npos || dot + 1 == node.size()) return node;
  for (size_t i = dot + 1; i < node.size(); ++i)
    if (node[i] < '0' || node[i] > '9') return node;
  return node.substr(0, dot);
}

std::string quoted_list(const std::vector<std::string>& names) {
  constexpr size_t kShown = 6;
  std::string out;
  for (size_t i = 0; i < names.size() && i < kShown; ++i) out += (i ? ", '" : "'") + names[i] + "'";
  if (names.size() > kShown) out += " and " + std::to_string(names.size() - kShown) + " more";
  return out;
}

// What moves freely when the unloaded stiffness is singular: the eigenvector of the constrained stiffness
// N^T K N nearest zero, named by the joints whose coordinates it turns and the parts it moves (those moving at
// least a tenth of the most, rotations and translations over the model size alike). Empty for large models.
std::string free_motion(const Model& m, const State& s) {
  const RestLinearisation lin = linearise_at_rest(m, s);
  if (lin.n_dof == 0 || lin.n_dof > kMaxDiagnosedDofs) return "";
  const bool constrained = lin.ws.n_constraints > 0;
  Eigen::MatrixXd Kr = constrained ? Eigen::MatrixXd(lin.N.transpose() * (lin.K * lin.N)) : Eigen::MatrixXd(lin.K);
  Kr = 0.5 * (Kr + Kr.transpose()).eval();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Kr);
  if (es.info() != Eigen::Success) return "";
  Eigen::Index k;
  es.eigenvalues().cwiseAbs().minCoeff(&k);
  const Eigen::VectorXd z = es.eigenvectors().col(k);
  const Eigen::VectorXd phi = constrained ? Eigen::VectorXd(lin.N * z) : z;
  const double lc = m.characteristic_length;
  std::vector<Vec6> dh(m.n_nodes, Vec6::Zero());
  std::vector<double> node_motion(m.n_nodes, 0.0);
  double largest = 0.0;
  for (int n = 0; n < m.n_nodes; ++n) {
    for (int c = 0; c < 6; ++c)
      if (const int fi = lin.ws.free_index[6 * n + c]; fi >= 0) dh[n][c] = phi[fi];
    node_motion[n] = std::hypot(dh[n].head<3>().norm() / lc, dh[n].tail<3>().norm());
    largest = std::max(largest, node_motion[n]);
  }
  if (!(largest > 0.0)) return "";
  std::vector<double> joint_motion(m.joints.size(), 0.0);
  double largest_joint = 0.0;
  for (size_t j = 0; j < m.joints.size(); ++j) {
    const Joint& joint = m.joints[j];
    if (!has_coordinate(joint.type)) continue;
    const SE3* X_A = joint.node_a >= 0 ? &s.X_WN[joint.node_a] : nullptr;
    double q;
    Vec6 ga, gb;
    joint_coordinate(joint, X_A, s.X_WN[joint.node_b], q, ga, gb);
    double rate = gb.dot(dh[joint.node_b]) + (X_A ? ga.dot(dh[joint.node_a]) : 0.0);
    if (joint.type == JointType::Prismatic) rate /= lc;
    joint_motion[j] = std::abs(rate);
    largest_joint = std::max(largest_joint, joint_motion[j]);
  }
  std::vector<std::string> joints, parts;
  for (size_t j = 0; j < m.joints.size(); ++j)
    if (joint_motion[j] >= 0.1 * std::max(largest_joint, 1e-6 * largest)) joints.push_back(m.joints[j].name);
  std::set<std::string> seen;
  for (int n = 0; n < m.n_nodes; ++n)
    if (node_motion[n] >= 0.1 * largest)
      if (const std::string part = part_of_node(m.node_name[n]); seen.insert(part).second) parts.push_back(part);
  std::string out = "a motion costs no energy in the unloaded state: ";
  if (!joints.empty())
    return out + "it turns joint" + (joints.size() > 1 ? "s " : " ") + quoted_list(joints) + " and moves " +
           quoted_list(parts) +
           " (a mechanism: give one of those joints a drive or a spring, or run a dynamic analysis)";
  return out + "it moves " + quoted_list(parts) +
         " as a rigid body (hold it by a support, directly or through joints to other parts)";
}

}  // namespace

void check_static_options(const StaticOptions& o) {
  check_argument(o.load_steps >= 1, "StaticOptions::load_steps", "at least 1", o.load_steps);
  check_argument(o.max_load_steps >= 1, "StaticOptions::max_load_steps", "at least 1", o.max_load_steps);
  check_argument(o.min_step > 0.0 && o.min_step <= 1.0, "StaticOptions::min_step", "in (0, 1]", o.min_step);
  check_argument(o.max_iterations >= 1, "StaticOptions::max_iterations", "at least 1", o.max_iterations);
  check_argument(o.residual_tolerance > 0.0 && std::isfinite(o.residual_tolerance),
                 "StaticOptions::residual_tolerance", "positive and finite", o.residual_tolerance);
  check_argument(o.increment_tolerance > 0.0 && std::isfinite(o.increment_tolerance),
                 "StaticOptions::increment_tolerance", "positive and finite", o.increment_tolerance);
}

IncrementReport step_static(const Model& m, State& s, Workspace& ws, const StaticOptions& opt) {
  check_static_options(opt);
  check_state(m, s);
  check_argument_size(ws.n_dof, 6LL * m.n_nodes, "ws.n_dof (a workspace from make_workspace(model))");
  check_argument(s.load_factor < 1.0, "state.load_factor", "below 1 (the loads are fully applied)", s.load_factor);
  IncrementReport report;
  StepControl& c = s.control;
  if (c.reference_sign == 0 && !factorize_reference(m, s, ws)) {
    report.failure = "the stiffness matrix is singular";
    return report;
  }
  if (c.dlambda <= 0.0) c.dlambda = 1.0 / std::max(1, opt.load_steps);
  const double lambda = s.load_factor;
  for (;;) {
    if (c.attempts++ >= opt.max_load_steps) {
      report.failure = "the limit of " + std::to_string(opt.max_load_steps) + " load increments was reached";
      return report;
    }
    c.dlambda = std::min(c.dlambda, 1.0 - lambda);
    const double target = (1.0 - lambda - c.dlambda < 1e-12) ? 1.0 : lambda + c.dlambda;
    const bool predicted = c.last_dlambda > 0.0 && c.X_prev.size() == s.X_WN.size();
    // Secant predictor in strain space (see predict()).
    ws.X_trial = s.X_WN;
    ws.lambda_trial = s.lambda;
    if (predicted) predict(build_predictor_tree(m), c.X_prev, s.X_WN, (target - lambda) / c.last_dlambda, ws.X_trial);

    const Newton n = newton(m, s, ws, opt, ws.X_trial, target, predicted);
    report.newton_iterations += n.iterations;
    if (n.converged) {
      accept_increment(m, s, ws, opt, n, target, predicted, report);
      report.converged = true;
      report.iterations = n.iterations;
      return report;
    }
    ++report.rejected;
    report.failure = n.failure;
    c.dlambda *= n.cut;
    if (c.dlambda < opt.min_step) {
      report.failure = n.failure + "; the load increment fell below min_step = " + format_significant(opt.min_step, 6);
      return report;
    }
  }
}

StaticResult solve_static(const Model& m, const StaticOptions& opt,
                          const std::function<void(const StaticStep&)>& on_step) {
  check_static_options(opt);
  StaticResult res;
  Workspace ws = make_workspace(m);
  State s = make_state(m);
  auto report_step = [&](int step, int iterations) {
    if (on_step) on_step({step, s.load_factor, iterations, &s.X_WN, &ws, &s.lambda, &s.joint_q, &s});
  };

  // The unloaded reference state is step 0.
  evaluate(m, s.X_WN, s.lambda, s.joint_q, 0.0, false, ws);
  report_step(0, 0);

  if (ws.n_free == 0 && ws.n_constraints == 0) {
    evaluate(m, s.X_WN, s.lambda, s.joint_q, 1.0, false, ws);
    s.load_factor = 1.0;
    res.converged = true;
    res.message = "every degree of freedom is held by supports; nothing to solve";
    res.load_factor = 1.0;
    res.steps = 1;
    res.X_WN = s.X_WN;
    res.reactions = ws.g - ws.f;
    report_step(1, 0);
    return res;
  }

  // The sign of det K in the unloaded state: a stable equilibrium keeps it (see the stability check).
  if (!factorize_reference(m, s, ws)) {
    const std::string motion = free_motion(m, s);
    res.message = "static solve failed at load factor 0: the stiffness matrix is singular" +
                  (motion.empty() ? std::string(" (is every part held by a support, directly or through other parts?)")
                                  : ": " + motion);
    res.X_WN = s.X_WN;
    res.reactions = Eigen::VectorXd::Zero(ws.n_dof);
    return res;
  }

  std::string last_failure;
  bool ws_at_state = false;  // ws holds the forces at s (after a converged increment)
  while (s.load_factor < 1.0) {
    IncrementReport inc = step_static(m, s, ws, opt);
    ws_at_state = inc.converged;
    res.newton_iterations += inc.newton_iterations;
    res.rejected_steps += inc.rejected;
    for (std::string& w : inc.warnings) res.warnings.push_back(std::move(w));
    if (!inc.converged) {
      last_failure = inc.failure;
      break;
    }
    ++res.steps;
    report_step(res.steps, inc.iterations);
    if (opt.stop && opt.stop->load() && s.load_factor < 1.0) {
      res.interrupted = true;
      break;
    }
  }
  res.load_factor = s.load_factor;
  res.X_WN = s.X_WN;
  if (!ws_at_state) evaluate(m, s.X_WN, s.lambda, s.joint_q, s.load_factor, false, ws);
  res.reactions = ws.g - ws.f;
  res.constraint_forces = s.lambda;
  res.converged = s.load_factor >= 1.0;
  if (res.converged)
    res.message = "converged in " + std::to_string(res.steps) + " load increments, " +
                  std::to_string(res.newton_iterations) + " Newton iterations";
  else if (res.interrupted)
    res.message = "interrupted at load factor " + format_significant(s.load_factor, 6) + " after " +
                  std::to_string(res.steps) + " load increments";
  else
    res.message = "static solve failed at load factor " + format_significant(s.load_factor, 6) + ": " + last_failure;
  return res;
}

}  // namespace rf::solver
