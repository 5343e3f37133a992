// solver/state_space.cpp — the minimal linear model about a state at rest: the rest linearisation reduced onto the
// constraints' null space, the inputs' generalized forces and the outputs' analytic Jacobians.
#include "solver/state_space.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "solver/assembly.hpp"
#include "solver/check_argument.hpp"
#include "solver/lie/se3.hpp"
#include "solver/rest_linearisation.hpp"

namespace rf::solver {
namespace {

using SpMat = Eigen::SparseMatrix<double>;
using Triplets = std::vector<Eigen::Triplet<double>>;

const char* const kStrainNames[6] = {"axial", "shear_y", "shear_z", "torsion", "bending_y", "bending_z"};
const char* const kAxisNames[3] = {"x", "y", "z"};

bool joint_with_coordinate(const Model& m, int j) {
  return j >= 0 && j < static_cast<int>(m.joints.size()) && has_coordinate(m.joints[j].type);
}

// Adds the 6 columns of node n's increment of `rows` (6 wide) into J's free-dof columns.
void add_node_block(const Workspace& ws, int node, const Eigen::MatrixXd& rows, Eigen::Index row0, Eigen::MatrixXd& J) {
  if (node < 0) return;
  for (int k = 0; k < 6; ++k)
    if (const int fi = ws.free_index[6 * node + k]; fi >= 0) J.block(row0, fi, rows.rows(), 1) += rows.col(k);
}

// The output's Jacobian with respect to the node increments (or, for a rate, the node twists) on the free dofs.
void output_jacobian(const Model& m, const State& s, const Workspace& ws, const LinearOutput& o, Eigen::Index row0,
                     Eigen::MatrixXd& J) {
  switch (o.kind) {
    case LinearOutput::Kind::PointPosition:
    case LinearOutput::Kind::PointRotation: {
      // H_n exp(dh): the point moves by R_n (dU - r x dW), its frame turns by R_n dW in world axes.
      const NamedPoint& p = m.points[o.index];
      const Mat3& R = s.X_WN[p.node].R;
      Eigen::Matrix<double, 3, 6> rows = Eigen::Matrix<double, 3, 6>::Zero();
      if (o.kind == LinearOutput::Kind::PointPosition) {
        rows.leftCols<3>() = R;
        rows.rightCols<3>() = -R * lie::hat3(p.X_NP.p);
      } else {
        rows.rightCols<3>() = R;
      }
      add_node_block(ws, p.node, rows, row0, J);
      break;
    }
    case LinearOutput::Kind::JointCoordinate:
    case LinearOutput::Kind::JointRate: {
      // q_dot = grad_a . v_a + grad_b . v_b: the same gradient on the twists.
      const Joint& j = m.joints[o.index];
      double q;
      Vec6 ga, gb;
      joint_coordinate(j, j.node_a >= 0 ? &s.X_WN[j.node_a] : nullptr, s.X_WN[j.node_b], q, ga, gb);
      add_node_block(ws, j.node_a, ga.transpose(), row0, J);
      add_node_block(ws, j.node_b, gb.transpose(), row0, J);
      break;
    }
    case LinearOutput::Kind::ElementStrain: {
      // eps = log(G) / L with G = X_A^-1 X_B, X_A = H_a X_NA: H_a exp(dh_a) X_NA = X_A exp(Ad(X_NA^-1) dh_a), so
      // G <- G exp(-Ad(G^-1) Ad(X_NA^-1) dh_a) exp(Ad(X_NB^-1) dh_b) and d log(G) = Jr^-1(log G) (...).
      const int e = o.index, a = m.elem_node_a[e], b = m.elem_node_b[e];
      const SE3 X_A = s.X_WN[a] * m.elem_X_NA[e], X_B = s.X_WN[b] * m.elem_X_NB[e];
      const SE3 G = X_A.inverse() * X_B;
      const Mat6 Jinv = lie::Jr_inv_se3(lie::log_se3(G)) / m.elem_length[e];
      const Mat6 rows_a = -Jinv * lie::Ad(G.inverse()) * lie::Ad(m.elem_X_NA[e].inverse());
      const Mat6 rows_b = Jinv * lie::Ad(m.elem_X_NB[e].inverse());
      add_node_block(ws, a, rows_a, row0, J);
      add_node_block(ws, b, rows_b, row0, J);
      break;
    }
  }
}

void check_input(const Model& m, const LinearInput& in) {
  const std::string who = "linearise: input '" + in.name + "'";
  switch (in.kind) {
    case LinearInput::Kind::JointForce:
      if (!joint_with_coordinate(m, in.index))
        throw std::invalid_argument(who + ": a joint force needs a revolute or prismatic joint (joint index " +
                                    std::to_string(in.index) + ")");
      if (m.joints[in.index].driven_rigidly())
        throw std::invalid_argument(who + ": joint '" + m.joints[in.index].name +
                                    "' is rigidly driven: its coordinate is prescribed and a force on it does no work");
      break;
    case LinearInput::Kind::Load:
      if (in.loads.empty()) throw std::invalid_argument(who + ": no nodal loads");
      for (int l : in.loads)
        if (l < 0 || l >= static_cast<int>(m.loads.size()))
          throw std::invalid_argument(who + ": load index " + std::to_string(l) + " out of range");
      break;
    case LinearInput::Kind::Actuation:
      if (in.index < 0 || in.index >= static_cast<int>(m.actuations.size()))
        throw std::invalid_argument(who + ": actuation index " + std::to_string(in.index) + " out of range");
      break;
  }
}

void check_output(const Model& m, const LinearOutput& o) {
  const std::string who = "linearise: output '" + o.name + "'";
  switch (o.kind) {
    case LinearOutput::Kind::PointPosition:
    case LinearOutput::Kind::PointRotation:
      if (o.index < 0 || o.index >= static_cast<int>(m.points.size()))
        throw std::invalid_argument(who + ": point index " + std::to_string(o.index) + " out of range");
      break;
    case LinearOutput::Kind::JointCoordinate:
    case LinearOutput::Kind::JointRate:
      if (!joint_with_coordinate(m, o.index))
        throw std::invalid_argument(who + ": a joint coordinate needs a revolute or prismatic joint (joint index " +
                                    std::to_string(o.index) + ")");
      break;
    case LinearOutput::Kind::ElementStrain:
      if (o.index < 0 || o.index >= m.n_elements)
        throw std::invalid_argument(who + ": element index " + std::to_string(o.index) + " out of range");
      break;
  }
}

// The input's generalized force on the free dofs at the state. ws: the linearisation's workspace (its g is used as
// scratch for actuations).
Eigen::VectorXd input_force(const Model& m, const State& s, Workspace& ws, const LinearInput& in) {
  Eigen::VectorXd full = Eigen::VectorXd::Zero(ws.n_dof);
  switch (in.kind) {
    case LinearInput::Kind::JointForce: {
      const Joint& j = m.joints[in.index];
      double q;
      Vec6 ga, gb;
      joint_coordinate(j, j.node_a >= 0 ? &s.X_WN[j.node_a] : nullptr, s.X_WN[j.node_b], q, ga, gb);
      if (j.node_a >= 0) full.segment<6>(6 * j.node_a) += ga;
      full.segment<6>(6 * j.node_b) += gb;
      break;
    }
    case LinearInput::Kind::Load:
      for (int l : in.loads) {
        const NodalLoad& load = m.loads[l];
        Vec6 gen;
        Eigen::Matrix<double, 6, 3> d_gen;
        nodal_load_force(load, s.X_WN[load.node], gen, d_gen);
        full.segment<6>(6 * load.node) += gen;
      }
      break;
    case LinearInput::Kind::Actuation: {
      // The actuation alone at level 1 and at 0: the element force is affine in its rest strain, so the difference
      // is exactly the internal force per unit level (an internal force: on the right-hand side with a minus).
      Model one = m;
      one.actuations = {m.actuations[in.index]};
      one.actuations[0].profile = -1;
      compute_internal_forces(one, s.X_WN, false, ws, DriveTime{NAN, 1.0});
      full = -ws.g;
      compute_internal_forces(one, s.X_WN, false, ws, DriveTime{NAN, 0.0});
      full += ws.g;
      break;
    }
  }
  Eigen::VectorXd f(ws.n_free);
  for (int i = 0; i < ws.n_dof; ++i)
    if (ws.free_index[i] >= 0) f[ws.free_index[i]] = full[i];
  return f;
}

SpMat sparse_of(const Eigen::MatrixXd& X) {
  SpMat S = X.sparseView();
  S.makeCompressed();
  return S;
}

}  // namespace

int output_rows(const LinearOutput& o) {
  switch (o.kind) {
    case LinearOutput::Kind::PointPosition:
    case LinearOutput::Kind::PointRotation:
      return 3;
    case LinearOutput::Kind::JointCoordinate:
    case LinearOutput::Kind::JointRate:
      return 1;
    case LinearOutput::Kind::ElementStrain:
      return 6;
  }
  return 0;
}

std::string output_component(const LinearOutput& o, int row) {
  switch (o.kind) {
    case LinearOutput::Kind::PointPosition:
    case LinearOutput::Kind::PointRotation:
      return kAxisNames[row];
    case LinearOutput::Kind::JointCoordinate:
      return "q";
    case LinearOutput::Kind::JointRate:
      return "q_dot";
    case LinearOutput::Kind::ElementStrain:
      return kStrainNames[row];
  }
  return "?";
}

std::string output_unit(const Model& m, const LinearOutput& o, int row) {
  const bool angle = (o.kind == LinearOutput::Kind::JointCoordinate || o.kind == LinearOutput::Kind::JointRate) &&
                     m.joints[o.index].type == JointType::Revolute;
  switch (o.kind) {
    case LinearOutput::Kind::PointPosition:
      return "m";
    case LinearOutput::Kind::PointRotation:
      return "rad";
    case LinearOutput::Kind::JointCoordinate:
      return angle ? "rad" : "m";
    case LinearOutput::Kind::JointRate:
      return angle ? "rad/s" : "m/s";
    case LinearOutput::Kind::ElementStrain:
      return row < 3 ? "1" : "1/m";
  }
  return "?";
}

std::string input_unit(const Model& m, const LinearInput& in) {
  if (in.kind == LinearInput::Kind::JointForce) return m.joints[in.index].type == JointType::Revolute ? "N m" : "N";
  return "1";
}

void check_state_space_options(const StateSpaceOptions& o) {
  check_argument(o.equilibrium_tolerance > 0.0 && std::isfinite(o.equilibrium_tolerance),
                 "options.equilibrium_tolerance", "finite and > 0", o.equilibrium_tolerance);
  check_argument(o.symmetry_tolerance > 0.0 && std::isfinite(o.symmetry_tolerance), "options.symmetry_tolerance",
                 "finite and > 0", o.symmetry_tolerance);
  check_argument(o.first_order_max_dofs >= 0, "options.first_order_max_dofs", ">= 0", o.first_order_max_dofs);
}

Eigen::VectorXd output_increment(const Model& m, const State& about, const LinearOutput& o, const std::vector<SE3>& X,
                                 const std::vector<Vec6>* v) {
  check_output(m, o);
  switch (o.kind) {
    case LinearOutput::Kind::PointPosition: {
      const NamedPoint& p = m.points[o.index];
      return point_pose(m, X, p).p - point_pose(m, about.X_WN, p).p;
    }
    case LinearOutput::Kind::PointRotation: {
      const NamedPoint& p = m.points[o.index];
      return lie::log_so3(point_pose(m, X, p).R * point_pose(m, about.X_WN, p).R.transpose());
    }
    case LinearOutput::Kind::JointCoordinate:
    case LinearOutput::Kind::JointRate: {
      const Joint& j = m.joints[o.index];
      double q, q0;
      Vec6 ga, gb;
      joint_coordinate(j, j.node_a >= 0 ? &about.X_WN[j.node_a] : nullptr, about.X_WN[j.node_b], q0, ga, gb);
      joint_coordinate(j, j.node_a >= 0 ? &X[j.node_a] : nullptr, X[j.node_b], q, ga, gb);
      Eigen::VectorXd y(1);
      if (o.kind == LinearOutput::Kind::JointCoordinate) {
        y[0] = j.type == JointType::Revolute ? continuous_angle(q, q0) - q0 : q - q0;
      } else {
        y[0] = v ? (j.node_a >= 0 ? ga.dot((*v)[j.node_a]) : 0.0) + gb.dot((*v)[j.node_b]) : 0.0;
      }
      return y;
    }
    case LinearOutput::Kind::ElementStrain: {
      const int e = o.index, a = m.elem_node_a[e], b = m.elem_node_b[e];
      auto strain = [&](const std::vector<SE3>& H) {
        return Vec6(lie::log_se3((H[a] * m.elem_X_NA[e]).inverse() * (H[b] * m.elem_X_NB[e])) / m.elem_length[e]);
      };
      return strain(X) - strain(about.X_WN);
    }
  }
  return {};
}

StateSpaceModel linearise(const Model& m, const State& about, const std::vector<LinearInput>& inputs,
                          const std::vector<LinearOutput>& outputs, const StateSpaceOptions& options) {
  check_state_space_options(options);
  check_state(m, about);
  if (inputs.empty()) throw std::invalid_argument("linearise: no inputs (a linear model maps inputs to outputs)");
  if (outputs.empty()) throw std::invalid_argument("linearise: no outputs (a linear model maps inputs to outputs)");
  for (const LinearInput& in : inputs) check_input(m, in);
  for (const LinearOutput& o : outputs) check_output(m, o);
  if (about.load_factor != 0.0)
    for (const NodalLoad& load : m.loads)
      if (load.follower && (load.force.squaredNorm() > 0.0 || load.moment.squaredNorm() > 0.0))
        throw std::invalid_argument("linearise: a follower load (at node '" + m.node_name[load.node] +
                                    "') is active at the state: it is not conservative and its stiffness is not "
                                    "symmetric; linearisation supports dead loads in the equilibrium");

  RestLinearisation lin = linearise_at_rest(m, about);
  Workspace& ws = lin.ws;
  StateSpaceModel res;
  res.n_free = ws.n_free;
  res.n_dof = lin.n_dof;
  res.rank = lin.rank;
  res.free_dof.assign(ws.n_free, -1);
  for (int i = 0; i < ws.n_dof; ++i)
    if (ws.free_index[i] >= 0) res.free_dof[ws.free_index[i]] = i;
  ReducedSystem reduced =
      reduce_at_equilibrium(m, about, lin, options.equilibrium_tolerance, options.symmetry_tolerance, "linearise");
  res.residual = reduced.residual;
  res.asymmetry = reduced.asymmetry;
  res.K = std::move(reduced.K);
  res.D = std::move(reduced.D);
  res.M = std::move(reduced.M);
  if (lin.N.size() == 0) {
    res.N.resize(ws.n_free, ws.n_free);
    res.N.setIdentity();
  } else {
    res.N = lin.N;
  }
  const SpMat& N = res.N;
  const SpMat Nt = N.transpose();

  // Inputs (ws.g is scratch from here on).
  const int n_in = static_cast<int>(inputs.size());
  res.Fu.resize(ws.n_free, n_in);
  for (int k = 0; k < n_in; ++k) res.Fu.col(k) = input_force(m, about, ws, inputs[k]);
  res.Bu = sparse_of(Eigen::MatrixXd(Nt * res.Fu));
  // Outputs.
  int n_out = 0;
  for (const LinearOutput& o : outputs) n_out += output_rows(o);
  res.Jy = Eigen::MatrixXd::Zero(n_out, ws.n_free);
  Eigen::MatrixXd Jz = Eigen::MatrixXd::Zero(n_out, ws.n_free), Jv = Jz;
  Eigen::Index row = 0;
  for (const LinearOutput& o : outputs) {
    output_jacobian(m, about, ws, o, row, o.kind == LinearOutput::Kind::JointRate ? Jv : Jz);
    row += output_rows(o);
  }
  res.Jy = Jz + Jv;
  res.Cz = sparse_of(Eigen::MatrixXd(Jz * N));
  res.Cv = sparse_of(Eigen::MatrixXd(Jv * N));
  res.Dyu.resize(n_out, n_in);
  // First-order form.
  const int n = res.n_dof;
  {
    Triplets t;
    for (int c = 0; c < n; ++c) {
      for (SpMat::InnerIterator it(res.Cz, c); it; ++it) t.emplace_back(it.row(), c, it.value());
      for (SpMat::InnerIterator it(res.Cv, c); it; ++it) t.emplace_back(it.row(), n + c, it.value());
    }
    res.C.resize(n_out, 2 * n);
    res.C.setFromTriplets(t.begin(), t.end());
    res.Dff = res.Dyu;
  }
  if (n > options.first_order_max_dofs) {
    std::ostringstream os;
    os << "the first-order A and B (dense, " << 2 * n << " states) are formed up to " << options.first_order_max_dofs
       << " generalised coordinates and the model has " << n << "; use the sparse second-order form M, D, K, B_u";
    res.first_order_note = os.str();
    return res;
  }
  const Eigen::LLT<Eigen::MatrixXd> mass(Eigen::MatrixXd(res.M));
  if (mass.info() != Eigen::Success)
    throw std::invalid_argument("linearise: the mass matrix is not positive definite on the generalised coordinates");
  res.A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  res.A.topRightCorner(n, n).setIdentity();
  res.A.bottomLeftCorner(n, n) = -mass.solve(Eigen::MatrixXd(res.K));
  res.A.bottomRightCorner(n, n) = -mass.solve(Eigen::MatrixXd(res.D));
  res.B = Eigen::MatrixXd::Zero(2 * n, n_in);
  res.B.bottomRows(n) = mass.solve(Eigen::MatrixXd(res.Bu));
  res.first_order = true;
  return res;
}

}  // namespace rf::solver
