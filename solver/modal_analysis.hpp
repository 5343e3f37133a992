// solver/modal_analysis.hpp — natural frequencies and mode shapes of the model linearised about a state at rest
// (the reference state, or a static equilibrium from solve_static): K phi = omega^2 M phi on the degrees of freedom
// left free by the supports and the joint constraints.
//
// K is the tangent the static solver iterates with (elements with their pre-stress, dead loads, joint springs, and
// the constraint-force stiffness of the state's multipliers); M is the dynamics' lumped node mass. Both act on
// right-trivialised node increments H <- H exp(hat(dh)) (body frames, [dU; dW]), so the modes are the small
// oscillations M dh'' + K dh = 0 of the generalized-alpha solver's equations about the state. Joint constraints
// B dh = 0 are eliminated exactly through a basis N of B's null space: K_r = N^T K N, M_r = N^T M N.
//
// With joint dampers (D != 0) the modes are also those of M_r z'' + D_r z' + K_r z = 0 (D_r = N^T D N): the roots s of
// det(s^2 M_r + s D_r + K_r) = 0, eigenvalues of the first-order operator [[0, I], [-M_r^-1 K_r, -M_r^-1 D_r]] on
// (z, z'): dense (Eigen's real Schur form) when the undamped modes are, else shift-invert Arnoldi (Spectra) on a sparse
// LDL^T of the pencil s^2 M_r + s D_r + K_r at a real shift just left of the origin (the slowest roots), and again
// near an overdamped mode's fast root when it lies beyond those found. Each undamped mode is given the
// conjugate pair s = -zeta w +- i w sqrt(1 - zeta^2) (or the two real roots of an overdamped mode) whose
// displacement vector is nearest its shape (largest modal assurance criterion); with proportional damping the
// pairing is exact and |s| is the undamped omega.
#pragma once
#include <array>
#include <cmath>
#include <complex>
#include <vector>

#include "common/types.hpp"
#include "solver/model.hpp"
#include "solver/state.hpp"

namespace rf::solver {

/// Regular: omega^2 above the zero tolerance. Rigid: |omega^2| within the zero tolerance (a rigid-body motion or a
/// mechanism, reported with frequency 0). Unstable: omega^2 below minus the tolerance (the state is not a stable
/// equilibrium: the mode grows like exp(growth_rate t)).
enum class ModeKind { Regular, Rigid, Unstable };

/// "regular", "rigid", "unstable".
const char* mode_kind_name(ModeKind kind);

struct ModalOptions {
  int n_modes = 10;  // the lowest modes wanted, >= 1 and at most the constrained model's degrees of freedom
  // Dense: the full generalized eigenproblem (Eigen), every mode at O(n^3). ShiftInvert: the n_modes eigenvalues
  // nearest the shift, by Lanczos iterations (Spectra) on a sparse LDL^T factorisation of K_r - shift M_r.
  // Automatic: dense up to dense_max_dofs constrained dofs, or when more than half of the modes are asked for.
  // For 10 modes of a beam shift-invert is already faster at 60 dofs (0.36 ms against 0.49 ms; 1.6 ms against
  // 56 ms at 360 dofs, docs/benchmarks.md).
  enum class Method { Automatic, Dense, ShiftInvert } method = Method::Automatic;
  int dense_max_dofs = 30;
  // A mode is rigid when |omega^2| <= zero_tolerance * its stiffness scale phi^T |K| phi / phi^T M phi (|K|: the
  // entries' magnitudes), the size of the terms whose cancellation gives omega^2: a rigid mode's omega^2 is their
  // rounding error (1e-16 to 1e-13 of it, the dense solver's the larger), while the lowest bending mode of a beam of n
  // elements is about 9 (r / L)^2 / n^2 of it (2e-10 for 2000 elements and L/r = 100). A scale of the whole model
  // (the largest eigenvalue) would be set by stiff dofs of small inertia.
  double zero_tolerance = 1e-11;
  // Largest accepted residual of the state, ||g + B^T lambda - f|| on the free dofs over max(||f||, ||g||) (moments
  // over the characteristic length, as the static solver measures it): modes are oscillations about an equilibrium.
  // A residual within 100 times the rounding floor of the stiff terms (Workspace::force_roundoff) always passes.
  double equilibrium_tolerance = 1e-6;
  // Largest accepted ||K_r - K_r^T||_F / ||K_r||_F. The tangent is symmetric at an equilibrium of a conservative
  // system (its antisymmetric part is half the co-adjoint of the residual); a larger asymmetry means the state is
  // not an equilibrium.
  double symmetry_tolerance = 1e-8;
  // [rad^2/s^2] the shift-invert shift; NaN: -1e-12 max_i K_r(i,i) / M_r(i,i) (of the order of the largest
  // eigenvalue), below the rigid modes and large enough for K_r - shift M_r to be regular. Stiff dofs of small inertia
  // can put it beyond the lowest eigenvalues, which then converge in more iterations: a shift near the wanted
  // eigenvalues converges fastest.
  double shift = NAN;
  int max_iterations = 1000;            // shift-invert restarts
  double eigen_tolerance = 1e-12;       // shift-invert: relative accuracy of the converged Ritz values
  Vec3 reference_point = Vec3::Zero();  // [m] rotations of the effective masses are about world axes through it
};

struct Mode {
  ModeKind kind = ModeKind::Regular;
  double eigenvalue = 0.0;         // omega^2 [rad^2/s^2] as computed (a rigid mode's is rounding noise)
  double stiffness_scale = 0.0;    // [rad^2/s^2] phi^T |K| phi / phi^T M phi, the scale of the zero tolerance
  double angular_frequency = 0.0;  // [rad/s] sqrt(eigenvalue) for a regular mode, 0 otherwise
  double frequency = 0.0;          // [Hz] angular_frequency / 2 pi
  double growth_rate = 0.0;        // [1/s] sqrt(-eigenvalue) for an unstable mode (with dampers: its positive root),
                                   // 0 otherwise
  // With joint dampers (ModalResult::damped), from the mode's roots s of the first-order system; 0 (and roots 0)
  // without. Underdamped: roots s and conj(s), Im(s) > 0. Overdamped: two real negative roots, damping_ratio >= 1 and
  // damped frequencies 0. Rigid and unstable modes keep their roots, with damping ratio and frequencies 0.
  std::array<std::complex<double>, 2> roots{};
  double damping_ratio = 0.0;              // -Re(s) / |s| (overdamped: -(s1 + s2) / (2 sqrt(s1 s2)))
  double damped_angular_frequency = 0.0;   // [rad/s] Im(s)
  double damped_frequency = 0.0;           // [Hz] Im(s) / 2 pi
  double natural_angular_frequency = 0.0;  // [rad/s] |s| (overdamped: sqrt(s1 s2)); angular_frequency without dampers
  bool overdamped = false;                 // two real roots
  // (n_nodes) node increments [dU; dW] in node body frames, mass-normalised (sum phi^T M phi = 1), 0 on held dofs;
  // the sign makes the largest entry positive
  std::vector<Vec6> shape;
  // Generalized mass phi^T M phi of the shape scaled to a largest nodal translation of 1 m [kg], and to a largest
  // nodal rotation of 1 rad [kg m^2]; 0 when the mode has no translation (rotation).
  double modal_mass = 0.0;
  double modal_inertia = 0.0;
  // For world directions d = translations along x, y, z and rotations about x, y, z through the reference point:
  // participation Gamma_d = phi^T M r_d, with r_d the nodes' rigid unit motion along d (body frames), and effective
  // mass Gamma_d^2 [kg; kg m^2] (summed over all modes: ModalResult::rigid_mass when no dof is held or constrained).
  Vec6 participation = Vec6::Zero();
  Vec6 effective_mass = Vec6::Zero();
};

struct ModalResult {
  std::vector<Mode> modes;        // n_modes, by increasing eigenvalue
  int n_free = 0;                 // dofs not held by supports
  int n_dof = 0;                  // dofs left by the joint constraints too (null-space dimension of B)
  int redundant_constraints = 0;  // constraint rows dependent on others at the state (rank deficiency of B)
  double shift = NAN;             // [rad^2/s^2] the shift-invert shift used (NaN when dense)
  // Shift-invert: how many eigenvalues lie below the shift (negative pivots of the factorisation), all in `modes` when
  // n_modes is large enough: more than `modes` holds below it means unstable modes farther from the shift than the
  // ones found. -1 when dense.
  int below_shift = -1;
  double residual = 0.0;           // [N] the state's residual ||g + B^T lambda - f||, moments over the model size
  double asymmetry = 0.0;          // ||K_r - K_r^T||_F / ||K_r||_F before symmetrisation
  bool dense = false;              // the method used
  bool damped = false;             // the model has joint dampers: the modes carry their damped roots
  int iterations = 0;              // shift-invert restarts (0 when dense)
  Vec6 rigid_mass = Vec6::Zero();  // r_d^T M r_d per direction d [kg; kg m^2]
};

/// Throws std::invalid_argument naming the option out of range (n_modes >= 1, dense_max_dofs >= 0,
/// zero_tolerance >= 0, equilibrium_tolerance > 0, symmetry_tolerance > 0, shift NaN or finite, max_iterations >= 1,
/// eigen_tolerance > 0, reference_point finite).
void check_modal_options(const ModalOptions& options);

/// The options.n_modes lowest modes (shift-invert: nearest the shift) of the model about `about` (poses, multipliers,
/// joint coordinates and load factor; twists are ignored: the state is taken at rest). Uses model.node_mass
/// (compute_node_masses() when it is empty). Throws std::invalid_argument for bad options, a state that does not fit
/// the model (check_state), more modes than the constrained model has dofs, active follower loads (not conservative:
/// the tangent is not symmetric and the modes would be complex), a state off equilibrium (its residual above
/// options.equilibrium_tolerance, or a tangent more asymmetric than options.symmetry_tolerance), or a mass matrix that
/// is not positive definite on the constrained dofs (a dof without inertia; the message names its node). Throws
/// std::runtime_error when the shift-invert iterations do not converge.
ModalResult modal_analysis(const Model& model, const State& about, const ModalOptions& options = {});

}  // namespace rf::solver
