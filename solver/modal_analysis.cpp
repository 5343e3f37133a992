// solver/modal_analysis.cpp — the generalized symmetric eigenproblem of the model linearised about a state at rest
// (dense, or shift-invert Lanczos on a sparse factorisation), and the modes' masses and participation.
#include "solver/modal_analysis.hpp"

// GCC 12 misreads an Eigen temporary's destructor in Spectra's Hessenberg eigenvectors as a use after free.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuse-after-free"
#include <Spectra/GenEigsComplexShiftSolver.h>
#include <Spectra/GenEigsRealShiftSolver.h>
#pragma GCC diagnostic pop
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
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

// (A - sigma I)^-1 of the first-order operator A = [[0, I], [-Mr^-1 Kr, -Mr^-1 Dr]] on (z, z'), for Spectra's
// shift-invert Arnoldi, without forming A or Mr^-1: (A - sigma I) (z, v) = (x1, x2) is
// (Kr + sigma Dr + sigma^2 Mr) z = -Mr x2 - (Dr + sigma Mr) x1 and v = x1 + sigma z, one sparse factorisation of the
// quadratic pencil at the shift: LDL^T at a real shift, LU at a complex one, where Spectra's complex-shift mode takes
// the real part of the result.
class FirstOrderShiftInvert {
 public:
  using Scalar = double;
  using Complex = std::complex<double>;
  using SpMatC = Eigen::SparseMatrix<Complex>;
  FirstOrderShiftInvert(const SpMat& K, const SpMat& D, const SpMat& M) : K_(K), D_(D), M_(M) {}
  Eigen::Index rows() const { return 2 * K_.rows(); }
  Eigen::Index cols() const { return 2 * K_.rows(); }
  void set_shift(double sigma) { set_shift(sigma, 0.0); }
  void set_shift(double sigma_real, double sigma_imag) {
    sigma_ = Complex(sigma_real, sigma_imag);
    bool regular;
    if (sigma_imag == 0.0) {
      ldlt_.compute(SpMat(K_ + sigma_real * D_ + (sigma_real * sigma_real) * M_));
      regular = ldlt_.info() == Eigen::Success;
    } else {
      lu_.compute(SpMatC(K_.cast<Complex>() + sigma_ * D_.cast<Complex>() + (sigma_ * sigma_) * M_.cast<Complex>()));
      regular = lu_.info() == Eigen::Success;
    }
    if (!regular) {
      std::ostringstream os;
      os << "modal_analysis: K + s D + s^2 M is singular at the shift s = " << sigma_
         << " 1/s (a damped root lies on it)";
      throw std::runtime_error(os.str());
    }
  }
  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Index n = K_.rows();
    Eigen::Map<const Eigen::VectorXd> x1(x_in, n), x2(x_in + n, n);
    Eigen::Map<Eigen::VectorXd> z(y_out, n), v(y_out + n, n);
    if (sigma_.imag() == 0.0) {
      const double sigma = sigma_.real();
      z = ldlt_.solve(Eigen::VectorXd(-(M_ * x2) - D_ * x1 - sigma * (M_ * x1)));
      v = x1 + sigma * z;
    } else {
      const Eigen::VectorXcd rhs = (-(M_ * x2) - D_ * x1).cast<Complex>() - sigma_ * (M_ * x1).cast<Complex>();
      const Eigen::VectorXcd zc = lu_.solve(rhs);
      z = zc.real();
      v = x1 + (sigma_ * zc).real();
    }
  }

 private:
  const SpMat& K_;
  const SpMat& D_;
  const SpMat& M_;
  Complex sigma_ = 0.0;
  Eigen::SimplicialLDLT<SpMat> ldlt_;
  Eigen::SparseLU<SpMatC> lu_;
};

// The `count` roots of det(s^2 Mr + s Dr + Kr) nearest the shift sigma (real or complex), with the displacement parts
// of their eigenvectors, appended to roots and shapes (roots already there to 1e-9 of their size are not repeated).
void first_order_roots_near(const SpMat& Kr, const SpMat& Dr, const SpMat& Mr, std::complex<double> sigma, int count,
                            const ModalOptions& options, Eigen::VectorXcd& roots, Eigen::MatrixXcd& shapes) {
  const Eigen::Index n = Kr.rows();
  count = static_cast<int>(std::min<Eigen::Index>(count, 2 * n - 2));
  const Eigen::Index ncv = std::min<Eigen::Index>(2 * n, std::max(2 * count + 1, 20));
  FirstOrderShiftInvert op(Kr, Dr, Mr);
  Eigen::VectorXcd found;
  Eigen::MatrixXcd vectors;
  auto run = [&](auto& eigs) {
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestMagn, options.max_iterations, options.eigen_tolerance);
    if (eigs.info() != Spectra::CompInfo::Successful) {
      std::ostringstream os;
      os << "modal_analysis: the damped shift-invert iterations did not converge to " << count
         << " roots near s = " << sigma << " 1/s in " << options.max_iterations
         << " restarts (raise options.max_iterations)";
      throw std::runtime_error(os.str());
    }
    found = eigs.eigenvalues();
    vectors = eigs.eigenvectors();
  };
  if (sigma.imag() == 0.0) {
    Spectra::GenEigsRealShiftSolver<FirstOrderShiftInvert> eigs(op, count, ncv, sigma.real());
    run(eigs);
  } else {
    Spectra::GenEigsComplexShiftSolver<FirstOrderShiftInvert> eigs(op, count, ncv, sigma.real(), sigma.imag());
    run(eigs);
  }
  for (Eigen::Index j = 0; j < found.size(); ++j) {
    bool known = false;
    for (Eigen::Index i = 0; i < roots.size() && !known; ++i)
      known = std::abs(roots[i] - found[j]) <= 1e-9 * std::max(std::abs(found[j]), std::abs(roots[i]));
    if (known) continue;
    roots.conservativeResize(roots.size() + 1);
    roots[roots.size() - 1] = found[j];
    shapes.conservativeResize(n, shapes.cols() + 1);
    shapes.col(shapes.cols() - 1) = vectors.col(j).head(n);
  }
}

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
// Returns the modes whose roots are missing or match their shape by less than half (MAC < 0.5): shift-invert finds
// only the roots nearest its shift, and a mode's may lie beyond them.
std::vector<int> assign_damped_roots(const Eigen::MatrixXd& phi, const SpMat& Mr, const Eigen::VectorXcd& roots,
                                     const Eigen::MatrixXcd& shapes, std::vector<Mode>& modes) {
  std::vector<int> unmatched;
  const Eigen::Index n_roots = roots.size();
  std::vector<bool> used(n_roots, false);
  Eigen::VectorXd scale(n_roots);
  const Eigen::MatrixXcd Mv = Mr.cast<std::complex<double>>() * shapes;
  for (Eigen::Index j = 0; j < n_roots; ++j) scale[j] = std::real(shapes.col(j).dot(Mv.col(j)));
  // A root is real when its imaginary part is rounding next to its magnitude.
  auto is_real = [&](Eigen::Index j) { return std::abs(roots[j].imag()) <= 1e-10 * std::abs(roots[j]); };
  for (Mode& mode : modes) {
    mode.roots = {};
    mode.damping_ratio = mode.damped_angular_frequency = mode.damped_frequency = 0.0;
    mode.natural_angular_frequency = 0.0;
    mode.overdamped = false;
  }
  for (size_t k = 0; k < modes.size(); ++k) {
    Mode& mode = modes[k];
    const Eigen::VectorXcd Mphi =
        Eigen::VectorXd(Mr * phi.col(static_cast<Eigen::Index>(k))).cast<std::complex<double>>();
    auto mac = [&](Eigen::Index j) { return std::norm(shapes.col(j).dot(Mphi)) / scale[j]; };
    Eigen::Index best = -1;
    for (Eigen::Index j = 0; j < n_roots; ++j)
      if (!used[j] && (is_real(j) || roots[j].imag() > 0.0) && (best < 0 || mac(j) > mac(best))) best = j;
    if (best < 0) break;
    used[best] = true;
    const bool matched = mac(best) >= 0.5;
    if (!is_real(best)) {
      // Its conjugate is the root nearest conj(s) among the others.
      Eigen::Index partner = -1;
      for (Eigen::Index j = 0; j < n_roots; ++j)
        if (!used[j] && (partner < 0 || std::abs(roots[j] - std::conj(roots[best])) <
                                            std::abs(roots[partner] - std::conj(roots[best]))))
          partner = j;
      if (partner >= 0) used[partner] = true;
      if (!matched) unmatched.push_back(static_cast<int>(k));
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
    if (!matched || second < 0 || mac(second) < 0.5) unmatched.push_back(static_cast<int>(k));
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
  return unmatched;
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
    const SpMat& Dr = reduced.D;
    // The reduced shapes Mr-normalised (the dense solver's are; Spectra's are too, up to rounding).
    for (int i = 0; i < nev; ++i) phi_sorted.col(i) /= std::sqrt(phi_sorted.col(i).dot(Mr * phi_sorted.col(i)));
    Eigen::VectorXcd roots;
    Eigen::MatrixXcd shapes;
    if (res.dense) {
      first_order_roots(Eigen::MatrixXd(Kr), Eigen::MatrixXd(Dr), Eigen::MatrixXd(Mr), roots, shapes);
      assign_damped_roots(phi_sorted, Mr, roots, shapes, res.modes);
      return res;
    }
    // The 2 n_modes + 2 roots nearest a shift just left of the origin are the slowest ones: a pair per underdamped
    // mode, an overdamped mode's slow root. The shift is 1e-3 of the lowest regular frequency (a rigid mode's roots
    // sit at the origin, where the pencil is singular).
    double w_low = 0.0;
    for (const Mode& mode : res.modes)
      if (mode.kind == ModeKind::Regular && (w_low == 0.0 || mode.angular_frequency < w_low))
        w_low = mode.angular_frequency;
    if (w_low == 0.0) w_low = std::sqrt(std::abs(res.shift)) * 1e3;
    first_order_roots_near(Kr, Dr, Mr, -1e-3 * w_low, 2 * nev + 2, options, roots, shapes);
    const std::vector<int> unmatched = assign_damped_roots(phi_sorted, Mr, roots, shapes, res.modes);
    if (unmatched.empty()) return res;
    // The roots of a mode left unmatched (an overdamped mode's fast root; an underdamped mode beyond the slow roots of
    // overdamped ones) are looked for near the roots of its own scalar equation s^2 + (phi^T Dr phi) s + omega^2 = 0,
    // exact with proportional damping (the shift is moved by 1e-6 of it so that it is not a root: the slow roots of
    // overdamped modes crowd within fractions of a per cent), then all paired again.
    for (const int k : unmatched) {
      const double d = phi_sorted.col(k).dot(Dr * phi_sorted.col(k)), lambda = res.modes[k].eigenvalue;
      const std::complex<double> root = std::sqrt(std::complex<double>(d * d - 4.0 * lambda));
      for (const std::complex<double> estimate : {0.5 * (-d + root), 0.5 * (-d - root)})
        // Roots within 1e-2 w_low of the origin are nearest the first shift already (a damped rigid mode's slow one).
        if (std::abs(estimate) > 1e-2 * w_low && estimate.imag() >= 0.0)
          first_order_roots_near(Kr, Dr, Mr, (1.0 + 1e-6) * estimate, 2, options, roots, shapes);
    }
    assign_damped_roots(phi_sorted, Mr, roots, shapes, res.modes);
  }
  return res;
}

}  // namespace rf::solver
