// solver/state.cpp — the reference state and the check of a state against its model.
#include "solver/state.hpp"

#include <cmath>

#include "solver/check_argument.hpp"

namespace rf::solver {

State make_state(const Model& m) {
  State s;
  s.X_WN = m.node_X0;
  s.v.assign(m.n_nodes, Vec6::Zero());
  s.vdot.assign(m.n_nodes, Vec6::Zero());
  s.a.assign(m.n_nodes, Vec6::Zero());
  s.lambda = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.constraints.size()));
  s.joint_q.assign(m.joints.size(), NAN);
  for (size_t j = 0; j < m.joints.size(); ++j)
    if (has_coordinate(m.joints[j].type)) s.joint_q[j] = 0.0;
  s.controllers = make_controller_memory(m);
  return s;
}

void check_state(const Model& m, const State& s) {
  const long long n = m.n_nodes;
  check_argument_size(static_cast<long long>(s.X_WN.size()), n, "state.X_WN (node poses, n_nodes)");
  check_argument_size(static_cast<long long>(s.v.size()), n, "state.v (node twists, n_nodes)");
  check_argument_size(static_cast<long long>(s.vdot.size()), n, "state.vdot (node accelerations, n_nodes)");
  check_argument_size(static_cast<long long>(s.a.size()), n, "state.a (pseudo-accelerations, n_nodes)");
  check_argument_size(s.lambda.size(), static_cast<long long>(m.constraints.size()),
                      "state.lambda (joint multipliers, n_constraints)");
  check_argument_size(static_cast<long long>(s.joint_q.size()), static_cast<long long>(m.joints.size()),
                      "state.joint_q (joint coordinates, n_joints)");
  const auto check_inputs = [](const std::vector<double>& in, size_t size, const char* what) {
    if (!in.empty()) check_argument_size(static_cast<long long>(in.size()), static_cast<long long>(size), what);
  };
  check_inputs(s.inputs.joint_force, m.joints.size(), "state.inputs.joint_force (n_joints, or empty)");
  check_inputs(s.inputs.joint_target, m.joints.size(), "state.inputs.joint_target (n_joints, or empty)");
  check_inputs(s.inputs.load_level, static_cast<size_t>(m.n_load_items),
               "state.inputs.load_level (n_load_items, or empty)");
  check_argument_size(static_cast<long long>(s.controllers.size()), static_cast<long long>(m.controllers.size()),
                      "state.controllers (controller memory, one per Model::controllers)");
  check_finite(s.X_WN, "state.X_WN");
  check_finite(s.v, "state.v");
  check_finite(s.vdot, "state.vdot");
  check_finite(s.a, "state.a");
  if (!s.lambda.allFinite()) throw std::invalid_argument("state.lambda is not finite");
  check_argument(std::isfinite(s.time), "state.time", "finite", s.time);
  check_argument(std::isfinite(s.load_factor), "state.load_factor", "finite", s.load_factor);
}

}  // namespace rf::solver
