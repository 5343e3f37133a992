// solver/model.hpp — the compiled model: flat, integer-indexed and immutable after compile_model().
// Nodes carry SE(3) frames; beam elements, rigid bodies, loads and named points refer to nodes by
// index, each with a constant offset frame X_NP (the element end / body / point frame in the node frame).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "common/diagnostics.hpp"
#include "common/types.hpp"
#include "solver/controllers.hpp"
#include "solver/joints.hpp"
#include "solver/time_profile.hpp"

namespace rf::solver {

/// A load at a node, applied at the offset frame X_NP (point P in node N) and scaled by the load factor.
struct NodalLoad {
  int node = -1;
  SE3 X_NP;                   // application point in the node frame
  Vec3 force = Vec3::Zero();  // [N]: world components (dead) or components in P's frame (follower)
  Vec3 moment = Vec3::Zero(); // [N m]: same convention
  bool follower = false;
  bool gravity = false;       // from a gravity load: its work is reported as gravitational potential
  int profile = -1;           // index in Model::profiles (dynamics), -1 = constant
  int source = -1;            // index of the model file's load (`loads:`) it comes from, -1: none
};

/// Active stress in beam elements (a pneumatic chamber's pressure, an embedded muscle or cable): the section
/// carries sigma = C (eps - eps0) - level sigma_a, sigma_a constant in the section frame. Kept as the shift of the
/// rest strain it amounts to, C^-1 sigma_a per element, so that the element and its tangent are unchanged. Being an
/// internal stress it is self-equilibrated in every configuration, unlike end loads standing in for it.
struct BeamActuation {
  std::vector<int> elements;
  std::vector<Vec6> rest_strain_shift;  // (elements.size()) C_e^-1 sigma_a at level 1
  int profile = -1;                     // index in Model::profiles (dynamics), -1 = constant
  int source = -1;                      // index of the model file's load (`loads:`) it comes from, -1: none
};

/// A named frame for loads, supports and outputs ("arm.end", "hub").
struct NamedPoint {
  std::string name;
  int node = -1;
  SE3 X_NP;  // the point's frame in its node's frame
};

struct Model {
  // ---- nodes (n_nodes)
  int n_nodes = 0;
  std::vector<SE3> node_X0;             // reference pose of each node in world
  std::vector<std::uint8_t> node_fixed; // bit k set: dof k held (0-2 translations, 3-5 rotations, body frame)
  std::vector<std::string> node_name;   // for messages and tables

  // ---- beam elements (n_elements): two-node helicoidal elements of Sonneville et al. (2014)
  int n_elements = 0;
  std::vector<int> elem_node_a, elem_node_b;   // end nodes
  std::vector<SE3> elem_X_NA, elem_X_NB;       // section frames at the ends in their node frames
  std::vector<std::uint8_t> elem_offsets;      // 0 when both offsets are identity (fast path)
  std::vector<double> elem_length;             // reference arc length L [m]
  std::vector<Vec6> elem_strain0;              // reference strain log(X_A0^-1 X_B0) / L
  std::vector<Mat6> elem_stiffness;            // section stiffness C [axial, shear y, shear z, torsion, bend y, bend z]
  std::vector<Vec6> elem_mass;                 // section mass per length diag [rA, rA, rA, rJ, rI2, rI3]
  std::vector<int> elem_beam;                  // owning beam
  // For the outputs only (elements.csv's fibre strains and stresses), where the section's shape is known: its
  // outermost points (y, z) in the element's section frame, a round section's outer radius, and the modulus.
  std::vector<int> elem_fibre_adr, elem_fibre_num;  // (n_elements) into fibre_yz; num 0: no corners
  std::vector<Vec2> fibre_yz;
  std::vector<double> elem_fibre_radius;  // (n_elements) round section (circle, tube): outer radius [m], else 0
  std::vector<double> elem_modulus;       // (n_elements) Young's modulus [Pa]; NaN: not known

  // ---- beams (n_beams), for messages and outputs
  std::vector<std::string> beam_name;
  std::vector<SourceLoc> beam_src;
  std::vector<int> beam_elem_adr, beam_elem_num;

  // ---- rigid bodies (n_bodies): a node and the body's frame (at its centre of gravity) in it
  std::vector<std::string> body_name;
  std::vector<int> body_node;
  std::vector<SE3> body_X_NB;
  std::vector<double> body_mass;
  std::vector<Mat3> body_inertia;  // about the centre of gravity, in body axes

  // ---- dynamics: lumped nodal mass matrices in node frames (n_nodes), from compute_node_masses()
  std::vector<Mat6> node_mass;
  std::vector<Vec6> node_v0;            // initial node body twists (n_nodes), or empty: at rest

  // ---- joints and their scalar constraint rows (n_constraints = constraints.size())
  std::vector<Joint> joints;
  std::vector<ConstraintRow> constraints;
  std::vector<SourceLoc> joint_src;

  // ---- loads (at load factor 1), their time profiles, and named points
  std::vector<NodalLoad> loads;
  std::vector<TimeProfile> profiles;
  std::vector<NamedPoint> points;
  std::vector<BeamActuation> actuations;  // scaled by the load factor and their profile, as loads are
  int n_load_items = 0;                   // loads of the model file (NodalLoad::source, BeamActuation::source)

  // ---- feedback controllers of the dynamics (solver/controllers.hpp), each writing one input
  std::vector<Controller> controllers;

  double characteristic_length = 1.0;  // [m], scales moments and rotations in convergence norms
  std::string title;
};

/// Pose in world of a named point for node poses X_WN.
inline SE3 point_pose(const Model& /*model*/, const std::vector<SE3>& X_WN, const NamedPoint& p) {
  return X_WN[p.node] * p.X_NP;
}

}  // namespace rf::solver
