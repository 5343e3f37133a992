// solver/rest_linearisation.cpp — K, D, M and B assembled at a state at rest, and the exact elimination of the joint
// constraints through a null-space basis of B.
#include "solver/rest_linearisation.hpp"

#include <Eigen/Dense>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseQR>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

#include "solver/assembly.hpp"
#include "solver/inertia.hpp"

namespace rf::solver {
namespace {

using SpMat = Eigen::SparseMatrix<double>;
using Triplets = std::vector<Eigen::Triplet<double>>;

// A pivot of B's rank-revealing QR below this fraction of the largest one marks a redundant constraint row. The
// rows' gradients are of order 1 (unit axes, lever arms of the model's size), and a redundant row of a closed loop
// is dependent to rounding (1e-16).
constexpr double kRankThreshold = 1e-10;

// Groups of joints on more dofs than this (a long chain of bodies) take a sparse QR: the dense one costs
// O(dofs rows^2). Smaller groups (every sample's) keep the dense QR's basis.
constexpr int kDenseGroupMaxDofs = 300;

const char* const kDofNames[6] = {"translation x", "translation y", "translation z",
                                  "rotation x",    "rotation y",    "rotation z"};

// The lumped node masses on the free dofs.
SpMat free_mass(const Model& m, const std::vector<Mat6>& M, const Workspace& ws) {
  Triplets t;
  t.reserve(36 * m.n_nodes);
  for (int n = 0; n < m.n_nodes; ++n)
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        const int r = ws.free_index[6 * n + i], c = ws.free_index[6 * n + j];
        if (r >= 0 && c >= 0 && M[n](i, j) != 0.0) t.emplace_back(r, c, M[n](i, j));
      }
  SpMat Mf(ws.n_free, ws.n_free);
  Mf.setFromTriplets(t.begin(), t.end());
  return Mf;
}

}  // namespace

RestLinearisation linearise_at_rest(const Model& m, const State& s) {
  RestLinearisation lin;
  Workspace& ws = lin.ws;
  ws = make_workspace(m);
  const int nf = ws.n_free;
  // The joint dampers' matrix: the joint-spring tangent with the damping factor 1 less the one with 0 (the same
  // code as the dynamics' iteration matrix, whose damping term is gamma' D). Both are assembled alone first.
  const DriveTime statics{NAN, s.load_factor};
  const std::vector<Vec6> at_rest(m.n_nodes, Vec6::Zero());
  ws.K.coeffs().setZero();
  ws.g.setZero();
  compute_joint_springs(m, s.X_WN, s.joint_q, &at_rest, true, 1.0, ws, statics);
  const SpMat with_damping = ws.K.block(0, 0, nf, nf);
  ws.K.coeffs().setZero();
  compute_joint_springs(m, s.X_WN, s.joint_q, &at_rest, true, 0.0, ws, statics);
  lin.D = with_damping - SpMat(ws.K.block(0, 0, nf, nf));
  lin.D.prune(0.0);
  lin.damped = lin.D.nonZeros() > 0;
  // The static solver's tangent and forces at the state.
  compute_internal_forces(m, s.X_WN, true, ws, statics);
  compute_constraints(m, s.X_WN, s.lambda, true, ws, statics);
  compute_joint_springs(m, s.X_WN, s.joint_q, nullptr, true, 0.0, ws, statics);
  compute_external_forces(m, s.X_WN, s.load_factor, true, ws);
  lin.K = ws.K.block(0, 0, nf, nf);
  lin.B = ws.K.block(nf, 0, ws.n_constraints, nf);
  lin.M = free_mass(m, m.node_mass.size() == static_cast<size_t>(m.n_nodes) ? m.node_mass : compute_node_masses(m), ws);
  if (ws.n_constraints > 0) {
    lin.N = constraint_null_space(m, ws, lin.B, lin.rank);
    lin.n_dof = static_cast<int>(lin.N.cols());
  } else {
    lin.n_dof = nf;
  }
  return lin;
}

ReducedSystem reduce_at_equilibrium(const Model& m, const State& about, const RestLinearisation& lin,
                                    double equilibrium_tolerance, double symmetry_tolerance, const char* who) {
  const Workspace& ws = lin.ws;
  ReducedSystem r;
  const ResidualNorms residual = residual_norms(m, ws);
  r.residual = residual.residual;
  if (!(residual.residual <= std::max(equilibrium_tolerance * residual.reference, 1e2 * ws.force_roundoff))) {
    std::ostringstream os;
    os << who << ": the state is not an equilibrium at its load factor " << about.load_factor << " (residual "
       << residual.residual << " N is " << residual.residual / residual.reference
       << " of the forces, above options.equilibrium_tolerance " << equilibrium_tolerance
       << "); take it from solve_static";
    throw std::invalid_argument(os.str());
  }
  if (lin.N.size() > 0) {
    const SpMat Nt = lin.N.transpose();
    r.K = Nt * (lin.K * lin.N);
    r.M = Nt * (lin.M * lin.N);
    r.D = Nt * (lin.D * lin.N);
  } else {
    r.K = lin.K;
    r.M = lin.M;
    r.D = lin.D;
  }
  // What is left of the asymmetry at an equilibrium is rounding and the residual's tolerance, removed here.
  const SpMat Kt = r.K.transpose();
  const double norm = r.K.norm();
  r.asymmetry = norm > 0.0 ? SpMat(r.K - Kt).norm() / norm : 0.0;
  if (!(r.asymmetry <= symmetry_tolerance)) {
    std::ostringstream os;
    os << who << ": the tangent stiffness is not symmetric (relative asymmetry " << r.asymmetry
       << " > options.symmetry_tolerance " << symmetry_tolerance << "): the state is not an equilibrium at its load "
       << "factor " << about.load_factor << " (take it from solve_static)";
    throw std::invalid_argument(os.str());
  }
  r.K = 0.5 * (r.K + Kt);
  const SpMat Mt = r.M.transpose(), Dt = r.D.transpose();
  r.M = 0.5 * (r.M + Mt);
  r.D = 0.5 * (r.D + Dt);
  check_inertia(m, ws, lin.N, r.M, who);
  return r;
}

void check_inertia(const Model& m, const Workspace& ws, const SpMat& N, const SpMat& Mr, const char* who) {
  for (Eigen::Index i = 0; i < Mr.rows(); ++i) {
    if (Mr.coeff(i, i) > 0.0) continue;
    Eigen::Index free = i;
    bool tied = false;
    if (N.size() > 0) {
      double largest = -1.0;
      int entries = 0;
      for (SpMat::InnerIterator it(N, i); it; ++it, ++entries)
        if (std::abs(it.value()) > largest) largest = std::abs(it.value()), free = it.row();
      tied = entries > 1;
    }
    const auto dof =
        std::find(ws.free_index.begin(), ws.free_index.end(), static_cast<int>(free)) - ws.free_index.begin();
    const std::string node = m.node_name[dof / 6], what = kDofNames[dof % 6];
    throw std::invalid_argument(
        std::string(who) + ": " +
        (tied ? "a motion the joints allow at node '" + node + "' (mostly its " + what + ") has no inertia"
              : "node '" + node + "' has no inertia in its " + what) +
        " (a free dof without mass: give its beams mass_per_length and rotary_inertia, its bodies mass and inertia)");
  }
}

// A basis N (n_free x n_dof, orthonormal columns) of the null space of B: identity columns for the dofs that no
// constraint row touches and, for each group of joints linked through shared nodes, the null space of the group's
// rows: the trailing columns of Q in a rank-revealing QR of the group's block of B^T. Dense for a small group (a
// joint touches 12 dofs at most, so the cost is linear in the model size); sparse beyond kDenseGroupMaxDofs (Eigen's
// SparseQR in the joints' order), the trailing columns being the Householder reflections applied to unit vectors:
// O(null dofs x the reflections' entries), which fill in along a chain (3.5-5 s for 600 bodies, against 60 s dense).
SpMat constraint_null_space(const Model& m, const Workspace& ws, const SpMat& B, int& rank) {
  const int nf = ws.n_free, nc = ws.n_constraints;
  rank = 0;
  std::vector<int> root(m.n_nodes);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int x) {
    while (root[x] != x) x = root[x] = root[root[x]];
    return x;
  };
  for (const ConstraintRow& row : m.constraints) {
    const Joint& j = m.joints[row.joint];
    if (j.node_a >= 0) root[find(j.node_a)] = find(j.node_b);
  }
  std::vector<int> group_of_root(m.n_nodes, -1);
  std::vector<std::vector<int>> group_rows;
  for (int r = 0; r < nc; ++r) {
    const int g0 = find(m.joints[m.constraints[r].joint].node_b);
    if (group_of_root[g0] < 0) group_of_root[g0] = static_cast<int>(group_rows.size()), group_rows.emplace_back();
    group_rows[group_of_root[g0]].push_back(r);
  }
  const int n_groups = static_cast<int>(group_rows.size());
  std::vector<std::vector<int>> group_dofs(n_groups);
  std::vector<int> group_of_dof(nf, -1);
  for (int n = 0; n < m.n_nodes; ++n) {
    const int g = group_of_root[find(n)];
    if (g < 0) continue;
    for (int k = 0; k < 6; ++k)
      if (const int fi = ws.free_index[6 * n + k]; fi >= 0) group_dofs[g].push_back(fi), group_of_dof[fi] = g;
  }
  // Null-space columns of each group, in its dofs' order.
  std::vector<Eigen::MatrixXd> group_null(n_groups);
  std::vector<int> local_row(nc, -1);
  for (int g = 0; g < n_groups; ++g) {
    const std::vector<int>& rows = group_rows[g];
    const std::vector<int>& dofs = group_dofs[g];
    for (size_t i = 0; i < rows.size(); ++i) local_row[rows[i]] = static_cast<int>(i);
    if (static_cast<int>(dofs.size()) > kDenseGroupMaxDofs) {
      Triplets bt;
      for (size_t c = 0; c < dofs.size(); ++c)
        for (SpMat::InnerIterator it(B, dofs[c]); it; ++it)
          bt.emplace_back(static_cast<int>(c), local_row[it.row()], it.value());
      SpMat Bt(static_cast<Eigen::Index>(dofs.size()), static_cast<Eigen::Index>(rows.size()));
      Bt.setFromTriplets(bt.begin(), bt.end());
      Bt.makeCompressed();
      Eigen::SparseQR<SpMat, Eigen::NaturalOrdering<int>> qr;
      // SparseQR's threshold is absolute: the rows' gradients are of order 1 (see kRankThreshold).
      qr.setPivotThreshold(kRankThreshold);
      qr.compute(Bt);
      if (qr.info() != Eigen::Success) throw std::runtime_error("the sparse QR of the joints' constraint rows failed");
      const int r = static_cast<int>(qr.rank());
      rank += r;
      const Eigen::Index d = Bt.rows();
      Eigen::MatrixXd E = Eigen::MatrixXd::Zero(d, d - r);
      E.bottomRows(d - r).setIdentity();
      group_null[g] = qr.matrixQ() * E;
      continue;
    }
    Eigen::MatrixXd Bt =
        Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(dofs.size()), static_cast<Eigen::Index>(rows.size()));
    for (size_t c = 0; c < dofs.size(); ++c)
      for (SpMat::InnerIterator it(B, dofs[c]); it; ++it)
        Bt(static_cast<Eigen::Index>(c), local_row[it.row()]) = it.value();
    if (dofs.empty()) continue;
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Bt);
    qr.setThreshold(kRankThreshold);
    const int r = static_cast<int>(qr.rank());
    rank += r;
    const Eigen::MatrixXd Q = qr.householderQ();
    group_null[g] = Q.rightCols(Q.cols() - r);
  }
  Triplets t;
  t.reserve(nf);
  int col = 0;
  std::vector<char> emitted(n_groups, 0);
  for (int i = 0; i < nf; ++i) {
    const int g = group_of_dof[i];
    if (g < 0) {
      t.emplace_back(i, col++, 1.0);
      continue;
    }
    if (emitted[g]) continue;
    emitted[g] = 1;
    const Eigen::MatrixXd& Z = group_null[g];
    for (Eigen::Index k = 0; k < Z.cols(); ++k, ++col)
      for (Eigen::Index l = 0; l < Z.rows(); ++l)
        if (Z(l, k) != 0.0) t.emplace_back(group_dofs[g][l], col, Z(l, k));
  }
  SpMat N(nf, col);
  N.setFromTriplets(t.begin(), t.end());
  return N;
}

}  // namespace rf::solver
