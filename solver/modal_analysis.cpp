// solver/modal_analysis.cpp — the generalized symmetric eigenproblem of the model linearised about a state at rest
// (dense, or shift-invert Lanczos on a sparse factorisation), and the modes' masses and participation.
#include "solver/modal_analysis.hpp"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <complex>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

#include "solver/assembly.hpp"
#include "solver/check_argument.hpp"
#include "solver/rest_linearisation.hpp"
#include "solver/workspace.hpp"

namespace rf::solver {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

// The automatic shift as a fraction of the largest diagonal ratio K_r(i,i) / M_r(i,i) (of the order of the largest
// eigenvalue): K_r - shift M_r stays regular with rigid modes. A stiff dof of small inertia can put it beyond the
// lowest eigenvalues, which are then still the nearest to it but take more iterations.
constexpr double kShiftFraction = 1e-12;

// (K - sigma M)^-1 x for Spectra's shift-invert mode. Spectra's own SymShiftInvert factorises a sparse matrix with
// a general LU (SparseLU); K - sigma M is symmetric, so an LDL^T does it in half the work and memory.
class ShiftInvertOperator {
 public:
  using Scalar = double;
  ShiftInvertOperator(const SpMat& K, const SpMat& M) : K_(K), M_(M) {}
  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  void set_shift(double sigma) {
    ldlt_.compute(SpMat(K_ - sigma * M_));
    if (ldlt_.info() != Eigen::Success) {
      std::ostringstream os;
      os << "modal_analysis: K - shift M is singular at the shift " << sigma << " rad^2/s^2 (choose another shift)";
      throw std::runtime_error(os.str());
    }
  }
  // Eigenvalues of (K, M) below the shift: the negative pivots of K - sigma M = L D L^T (Sylvester's law of inertia,
  // M being positive definite).
  int negative_pivots() const { return static_cast<int>((ldlt_.vectorD().array() < 0.0).count()); }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    y = ldlt_.solve(x);
  }

 private:
  const SpMat& K_;
  const SpMat& M_;
  Eigen::SimplicialLDLT<SpMat> ldlt_;
};

// Rigid unit motions r_d (n_free x 6) in node body increments: translations along the world axes, rotations about
// the world axes through c (the node moves by e x (p - c) and turns by e).
Eigen::MatrixXd rigid_motions(const Model& m, const State& s, const Workspace& ws, const Vec3& c) {
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(ws.n_free, 6);
  for (int n = 0; n < m.n_nodes; ++n) {
    const Mat3 Rt = s.X_WN[n].R.transpose();
    for (int d = 0; d < 3; ++d) {
      const Vec3 e = Vec3::Unit(d);
      Vec6 translation, rotation;
      translation << Rt * e, Vec3::Zero();
      rotation << Rt * e.cross(s.X_WN[n].p - c), Rt * e;
      for (int k = 0; k < 6; ++k)
        if (const int fi = ws.free_index[6 * n + k]; fi >= 0) r(fi, d) = translation[k], r(fi, 3 + d) = rotation[k];
    }
  }
  return r;
}

// Eigenvalues (2n) and displacement parts (n x 2n) of the eigenvectors of the first-order operator of
// Mr z'' + Dr z' + Kr z = 0 on (z, z').
void first_order_roots(const Eigen::MatrixXd& Kr, const Eigen::MatrixXd& Dr, const Eigen::MatrixXd& Mr,
                       Eigen::VectorXcd& roots, Eigen::MatrixXcd& shapes) {
  const Eigen::Index n = Kr.rows();
  const Eigen::LLT<Eigen::MatrixXd> llt(Mr);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -llt.solve(Kr);
  A.bottomRightCorner(n, n) = -llt.solve(Dr);
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A, true);
  if (es.info() != Eigen::Success)
    throw std::runtime_error("modal_analysis: the damped first-order eigenproblem did not converge");
  roots = es.eigenvalues();
  shapes = es.eigenvectors().topRows(n);
}

// Gives each mode (phi: its Mr-normalised reduced shape, a column) the roots whose displacement vector is nearest its
// shape, by the modal assurance criterion |phi^T Mr v|^2 / (v^H Mr v): an underdamped mode the pair s, conj(s)
// (Im(s) > 0), an overdamped one its two real roots. Roots are taken once, modes in increasing order of omega.
void assign_damped_roots(const Eigen::MatrixXd& phi, const Eigen::MatrixXd& Mr, const Eigen::VectorXcd& roots,
                         const Eigen::MatrixXcd& shapes, std::vector<Mode>& modes) {
  const Eigen::Index n_roots = roots.size();
  std::vector<bool> used(n_roots, false);
  Eigen::VectorXd scale(n_roots);
  const Eigen::MatrixXcd Mv = Mr.cast<std::complex<double>>() * shapes;
  for (Eigen::Index j = 0; j < n_roots; ++j) scale[j] = std::real(shapes.col(j).dot(Mv.col(j)));
  // A root is real when its imaginary part is rounding next to its magnitude.
  auto is_real = [&](Eigen::Index j) { return std::abs(roots[j].imag()) <= 1e-10 * std::abs(roots[j]); };
  for (size_t k = 0; k < modes.size(); ++k) {
    const Eigen::VectorXcd Mphi = Mr * phi.col(static_cast<Eigen::Index>(k));
    auto mac = [&](Eigen::Index j) { return std::norm(shapes.col(j).dot(Mphi)) / scale[j]; };
    Eigen::Index best = -1;
    for (Eigen::Index j = 0; j < n_roots; ++j)
      if (!used[j] && (is_real(j) || roots[j].imag() > 0.0) && (best < 0 || mac(j) > mac(best))) best = j;
    if (best < 0) break;
    used[best] = true;
    Mode& mode = modes[k];
    if (!is_real(best)) {
      // Its conjugate is the root nearest conj(s) among the others.
      Eigen::Index partner = -1;
      for (Eigen::Index j = 0; j < n_roots; ++j)
        if (!used[j] && (partner < 0 || std::abs(roots[j] - std::conj(roots[best])) <
                                            std::abs(roots[partner] - std::conj(roots[best]))))
          partner = j;
      if (partner >= 0) used[partner] = true;
      const std::complex<double> s = roots[best];
      mode.roots = {s, std::conj(s)};
      if (mode.kind == ModeKind::Regular) {
        mode.natural_angular_frequency = std::abs(s);
        mode.damping_ratio = -s.real() / std::abs(s);
        mode.damped_angular_frequency = s.imag();
        mode.damped_frequency = s.imag() / (2.0 * M_PI);
      }
      continue;
    }
    Eigen::Index second = -1;
    for (Eigen::Index j = 0; j < n_roots; ++j)
      if (!used[j] && is_real(j) && (second < 0 || mac(j) > mac(second))) second = j;
    const double s1 = roots[best].real(), s2 = second >= 0 ? roots[second].real() : 0.0;
    if (second >= 0) used[second] = true;
    mode.roots = {std::min(s1, s2), std::max(s1, s2)};
    if (mode.kind == ModeKind::Unstable) mode.growth_rate = std::max(s1, s2);
    if (mode.kind == ModeKind::Regular && s1 * s2 > 0.0) {
      mode.overdamped = true;
      mode.natural_angular_frequency = std::sqrt(s1 * s2);
      mode.damping_ratio = -(s1 + s2) / (2.0 * mode.natural_angular_frequency);
    }
  }
}

}  // namespace

const char* mode_kind_name(ModeKind kind) {
  switch (kind) {
    case ModeKind::Regular:
      return "regular";
    case ModeKind::Rigid:
      return "rigid";
    case ModeKind::Unstable:
      return "unstable";
  }
  return "?";
}

void check_modal_options(const ModalOptions& o) {
  check_argument(o.n_modes >= 1, "options.n_modes", ">= 1", o.n_modes);
  check_argument(o.dense_max_dofs >= 0, "options.dense_max_dofs", ">= 0", o.dense_max_dofs);
  check_argument(o.zero_tolerance >= 0.0 && std::isfinite(o.zero_tolerance), "options.zero_tolerance",
                 "finite and >= 0", o.zero_tolerance);
  check_argument(o.equilibrium_tolerance > 0.0 && std::isfinite(o.equilibrium_tolerance),
                 "options.equilibrium_tolerance", "finite and > 0", o.equilibrium_tolerance);
  check_argument(o.symmetry_tolerance > 0.0 && std::isfinite(o.symmetry_tolerance), "options.symmetry_tolerance",
                 "finite and > 0", o.symmetry_tolerance);
  check_argument(std::isnan(o.shift) || std::isfinite(o.shift), "options.shift", "NaN (automatic) or finite", o.shift);
  check_argument(o.max_iterations >= 1, "options.max_iterations", ">= 1", o.max_iterations);
  check_argument(o.eigen_tolerance > 0.0 && std::isfinite(o.eigen_tolerance), "options.eigen_tolerance",
                 "finite and > 0", o.eigen_tolerance);
  check_argument(o.damped_max_dofs >= 0, "options.damped_max_dofs", ">= 0", o.damped_max_dofs);
  if (!o.reference_point.allFinite()) throw std::invalid_argument("options.reference_point is not finite");
}

ModalResult modal_analysis(const Model& m, const State& about, const ModalOptions& options) {
  check_modal_options(options);
  check_state(m, about);
  // A follower load's work depends on the path: its stiffness is not symmetric and the modes would be complex.
  if (about.load_factor != 0.0)
    for (const NodalLoad& load : m.loads)
      if (load.follower && (load.force.squaredNorm() > 0.0 || load.moment.squaredNorm() > 0.0))
        throw std::invalid_argument("modal_analysis: a follower load (at node '" + m.node_name[load.node] +
                                    "') is not conservative: its stiffness is not symmetric and the modes would be "
                                    "complex; modal analysis supports dead loads only");

  RestLinearisation lin = linearise_at_rest(m, about);
  const Workspace& ws = lin.ws;
  const SpMat &M = lin.M, &N = lin.N;

  ModalResult res;
  res.n_free = ws.n_free;
  const int rank = lin.rank;
  const bool constrained = ws.n_constraints > 0;
  res.redundant_constraints = ws.n_constraints - rank;
  res.n_dof = lin.n_dof;
  const ReducedSystem reduced =
      reduce_at_equilibrium(m, about, lin, options.equilibrium_tolerance, options.symmetry_tolerance, "modal_analysis");
  res.residual = reduced.residual;
  res.asymmetry = reduced.asymmetry;
  if (options.n_modes > res.n_dof) {
    std::ostringstream os;
    os << "modal_analysis: options.n_modes = " << options.n_modes << " is more than the " << res.n_dof
       << " degrees of freedom the model has once its supports (" << ws.n_dof - ws.n_free << " held dofs) and joint "
       << "constraints (" << rank << " independent rows) are removed";
    throw std::invalid_argument(os.str());
  }
  const SpMat &Kr = reduced.K, &Mr = reduced.M;
  const int n = res.n_dof, nev = options.n_modes;
  res.damped = lin.damped;
  if (res.damped && n > options.damped_max_dofs) {
    std::ostringstream os;
    os << "modal_analysis: the model has joint dampers and " << n << " constrained dofs, more than "
       << "options.damped_max_dofs = " << options.damped_max_dofs << " for the dense first-order eigenproblem of its "
       << "damped modes (" << 2 * n << " x " << 2 * n << "); raise the limit, or remove the dampers for undamped modes";
    throw std::invalid_argument(os.str());
  }
  res.dense = options.method == ModalOptions::Method::Dense ||
              (options.method == ModalOptions::Method::Automatic && (n <= options.dense_max_dofs || 2 * nev > n));
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  const char* const no_mass =
      "modal_analysis: the mass matrix is not positive definite on the constrained dofs "
      "(a motion the joints allow carries no inertia)";
  if (res.dense) {
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(Kr), Eigen::MatrixXd(Mr),
                                                                 Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
    if (es.info() != Eigen::Success) throw std::invalid_argument(no_mass);
    values = es.eigenvalues().head(nev);
    vectors = es.eigenvectors().leftCols(nev);
  } else {
    if (nev >= n)
      throw std::invalid_argument("modal_analysis: the shift-invert method needs options.n_modes below the " +
                                  std::to_string(n) + " constrained dofs (use Method::Dense)");
    if (Eigen::SimplicialLLT<SpMat>(Mr).info() != Eigen::Success) throw std::invalid_argument(no_mass);
    double diagonal_ratio = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) diagonal_ratio = std::max(diagonal_ratio, Kr.coeff(i, i) / Mr.coeff(i, i));
    const double shift =
        std::isnan(options.shift) ? -kShiftFraction * (diagonal_ratio > 0.0 ? diagonal_ratio : 1.0) : options.shift;
    res.shift = shift;
    ShiftInvertOperator op(Kr, Mr);
    Spectra::SparseSymMatProd<double> mass_op(Mr);
    const int ncv = std::min(n, std::max(2 * nev + 1, 20));
    Spectra::SymGEigsShiftSolver<ShiftInvertOperator, Spectra::SparseSymMatProd<double>,
                                 Spectra::GEigsMode::ShiftInvert>
        eigs(op, mass_op, nev, ncv, shift);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestMagn, options.max_iterations, options.eigen_tolerance,
                 Spectra::SortRule::SmallestAlge);
    if (eigs.info() != Spectra::CompInfo::Successful) {
      std::ostringstream os;
      os << "modal_analysis: the shift-invert iterations did not converge to " << nev << " modes in "
         << options.max_iterations << " restarts (raise options.max_iterations or options.eigen_tolerance)";
      throw std::runtime_error(os.str());
    }
    res.iterations = static_cast<int>(eigs.num_iterations());
    res.below_shift = op.negative_pivots();
    values = eigs.eigenvalues();
    vectors = eigs.eigenvectors();
  }
  std::vector<int> order(nev);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });

  const Eigen::MatrixXd r = rigid_motions(m, about, ws, options.reference_point);
  const Eigen::MatrixXd Mr_d = M * r;
  res.rigid_mass = (r.transpose() * Mr_d).diagonal();
  const SpMat Kr_abs = Kr.cwiseAbs();
  const double lc = m.characteristic_length;
  Eigen::MatrixXd phi_sorted(n, nev);
  for (int i = 0; i < nev; ++i) phi_sorted.col(i) = vectors.col(order[i]);
  for (int k : order) {
    Mode mode;
    mode.eigenvalue = values[k];
    const Eigen::VectorXd phi_r = vectors.col(k);
    mode.stiffness_scale = phi_r.dot(Kr_abs * phi_r) / phi_r.dot(Mr * phi_r);
    if (std::abs(mode.eigenvalue) <= options.zero_tolerance * mode.stiffness_scale) {
      mode.kind = ModeKind::Rigid;
    } else if (mode.eigenvalue < 0.0) {
      mode.kind = ModeKind::Unstable;
      mode.growth_rate = std::sqrt(-mode.eigenvalue);
    } else {
      mode.angular_frequency = std::sqrt(mode.eigenvalue);
      mode.frequency = mode.angular_frequency / (2.0 * M_PI);
    }
    Eigen::VectorXd phi = constrained ? Eigen::VectorXd(N * phi_r) : phi_r;
    phi /= std::sqrt(phi.dot(M * phi));
    Eigen::Index imax;
    phi.cwiseAbs().maxCoeff(&imax);
    if (phi[imax] < 0.0) phi = -phi;
    mode.shape.assign(m.n_nodes, Vec6::Zero());
    double u_max = 0.0, w_max = 0.0;
    for (int nd = 0; nd < m.n_nodes; ++nd) {
      for (int c = 0; c < 6; ++c)
        if (const int fi = ws.free_index[6 * nd + c]; fi >= 0) mode.shape[nd][c] = phi[fi];
      u_max = std::max(u_max, mode.shape[nd].head<3>().norm());
      w_max = std::max(w_max, mode.shape[nd].tail<3>().norm());
    }
    // A part of the shape below 1e-9 of the other (rotations times the model size) is rounding, not motion.
    if (u_max > 1e-9 * w_max * lc) mode.modal_mass = 1.0 / (u_max * u_max);
    if (w_max * lc > 1e-9 * u_max) mode.modal_inertia = 1.0 / (w_max * w_max);
    mode.participation = (phi.transpose() * Mr_d).transpose();
    mode.effective_mass = mode.participation.cwiseAbs2();
    mode.natural_angular_frequency = mode.angular_frequency;
    res.modes.push_back(std::move(mode));
  }
  if (res.damped) {
    const Eigen::MatrixXd Mr_dense(Mr);
    const Eigen::MatrixXd Dr(reduced.D);
    // The reduced shapes Mr-normalised (the dense solver's are; Spectra's are too, up to rounding).
    for (int i = 0; i < nev; ++i) phi_sorted.col(i) /= std::sqrt(phi_sorted.col(i).dot(Mr_dense * phi_sorted.col(i)));
    Eigen::VectorXcd roots;
    Eigen::MatrixXcd shapes;
    first_order_roots(Eigen::MatrixXd(Kr), Dr, Mr_dense, roots, shapes);
    for (Mode& mode : res.modes) mode.natural_angular_frequency = 0.0;
    assign_damped_roots(phi_sorted, Mr_dense, roots, shapes, res.modes);
  }
  return res;
}

}  // namespace rf::solver
