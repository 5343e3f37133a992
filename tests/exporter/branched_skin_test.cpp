// tests/exporter/branched_skin_test.cpp — one CAD surface skinned onto the several beams a branched soft part
// became (bind_beams_part): a Y of three welded beams carrying one mitred Y-tube mesh reproduces its input at
// rest, follows a rigid motion exactly, and bends under a load without a tear at the weld.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "exporter/skin.hpp"
#include "solver/lie/se3.hpp"
#include "solver/static_solver.hpp"
#include "model/analysis_options.hpp"
#include "model/compile_model.hpp"
#include "model/spec.hpp"
#include "topology/swept_mesh.hpp"
#include "tests/test_utils/compile_yaml.hpp"
#include "tests/test_utils/skin_checks.hpp"

using namespace rf;
using exporter::SkinPart;

namespace {

constexpr double kRadius = 0.02, kLength = 0.3;  // tube radius and branch length [m]
constexpr int kAround = 32, kAlong = 30;

Vec3 branch_direction(int k) { return Vec3(std::cos(2 * EIGEN_PI * k / 3), std::sin(2 * EIGEN_PI * k / 3), 0.0); }

// Three beams y_1..y_3 from the junction at the origin along the Y-tube's branches, welded there by fixed
// joints as a branched part's beams are (tagging/resolve_project), the first clamped at its far end. `load`:
// a force on each free tip, normal to the Y's plane.
std::string y_model(double load) {
  std::ostringstream y;
  y << std::setprecision(17) << "beams:\n";
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = kLength * branch_direction(k);
    y << "  - {name: y_" << k + 1 << ", start: [0, 0, 0], end: [" << e.x() << ", " << e.y() << ", " << e.z()
      << "], elements: 6, section: {EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 0.8, EI2: 1.0, EI3: 1.0}}\n";
  }
  y << "joints:\n"
       "  - {name: y_1_weld_1, type: fixed, a: y_1.start, b: y_2.start}\n"
       "  - {name: y_1_weld_2, type: fixed, a: y_1.start, b: y_3.start}\n"
       "supports:\n  - {point: y_1.end, type: clamp}\n";
  if (load != 0.0)
    y << "loads:\n  - {type: force, point: y_2.end, value: [0, 0, " << load << "]}\n"
      << "  - {type: force, point: y_3.end, value: [0, 0, " << load << "]}\n";
  y << "analysis:\n  type: static\n";
  return y.str();
}

using YModel = test::Compiled;
YModel compile(double load) { return test::compile_yaml(y_model(load), "y.yaml"); }

SkinPart bind_y(const solver::Model& m) {
  const importer::TriMesh t = topology::make_y_tube(kRadius, kLength, kAround, kAlong);
  std::vector<Vec3> V(t.n_vertices());
  for (int v = 0; v < t.n_vertices(); ++v) V[v] = t.V.row(v).transpose();
  std::vector<std::array<std::uint32_t, 3>> F(t.n_faces());
  for (int f = 0; f < t.n_faces(); ++f)
    for (int k = 0; k < 3; ++k) F[f][k] = static_cast<std::uint32_t>(t.F(f, k));
  return exporter::bind_beams_part(m, {0, 1, 2}, "y", V, F);
}

using test::place;

// The branch a vertex of the Y-tube was generated on: the axis it is nearest to (the junction region is
// ambiguous and left out: -1).
int branch_of(const Vec3& x) {
  int best = -1;
  double best_d = 1e300;
  for (int k = 0; k < 3; ++k) {
    const double t = x.dot(branch_direction(k));
    const double d = t > 0 ? (x - t * branch_direction(k)).norm() : x.norm();
    if (d < best_d) best_d = d, best = k;
  }
  return x.norm() > 2 * kRadius ? best : -1;
}

}  // namespace

// At rest the part is its input, bit for bit; away from the junction each vertex is bound to its own
// branch's beam, in a section plane; the junction's vertices are blended with the weld.
TEST(BranchedSkin, UnloadedReproducesTheBranchedSurfaceAndBindsEachBranchToItsBeam) {
  const YModel y = compile(0.0);
  const solver::Model& m = y.model;
  const SkinPart p = bind_y(m);
  EXPECT_EQ(place(m, p, m.node_X0), p.X_ref);
  ASSERT_FALSE(p.v_blend_node.empty());
  int n_checked = 0, n_blended = 0;
  for (std::size_t i = 0; i < p.X_ref.size(); ++i) {
    if (p.v_blend_node[i] >= 0) ++n_blended;
    const int k = branch_of(p.X_ref[i]);
    if (k < 0) continue;
    const int e = p.v_target[i];
    EXPECT_GE(e, m.beam_elem_adr[k]) << "vertex " << i << " of branch " << k;
    EXPECT_LT(e, m.beam_elem_adr[k] + m.beam_elem_num[k]) << "vertex " << i << " of branch " << k;
    ++n_checked;
  }
  EXPECT_GT(n_checked, static_cast<int>(p.X_ref.size()) * 3 / 4);
  EXPECT_GT(n_blended, 3 * kAround);  // at least the junction ring of every branch
}

// A rigid motion of the whole Y (every node pose moved by G) moves every vertex by G.
TEST(BranchedSkin, RigidMotionMovesEveryVertexByThatMotion) {
  const YModel y = compile(0.0);
  const solver::Model& m = y.model;
  const SkinPart p = bind_y(m);
  test::expect_rigid_motion_moves_every_vertex(m, p, 1e-12);
}

// Bent by tip forces normal to its plane, the Y's surface stretches as the beams say and nowhere more: a
// fibre at distance r from a centreline of curvature kappa changes length by the factor 1 +- kappa r
// (Euler-Bernoulli kinematics), plus the axial strain. Every deformed mesh edge, the ones across the
// welded junction included, stays within that factor with the largest curvature and axial strain of the
// solution: a vertex that jumped (a tear, a vertex bound to the wrong branch) would stretch its edges by far
// more. Measured: worst |ratio - 1| = 0.05928 against kappa r + strain = 0.05970 (kappa r = 0.0593).
TEST(BranchedSkin, BentByALoadTheSurfaceDoesNotTearAtTheWeld) {
  const YModel y = compile(-4.0);
  const solver::Model& m = y.model;
  const solver::StaticResult r = solver::solve_static(m, model::static_options(y.spec.analysis.statics));
  ASSERT_TRUE(r.converged) << r.message;
  const SkinPart p = bind_y(m);
  exporter::ElementFrames ef;
  exporter::compute_element_frames(m, r.X_WN, ef);
  double kappa = 0.0, strain = 0.0;
  for (int e = 0; e < m.n_elements; ++e) {
    kappa = std::max(kappa, ef.d[e].tail<3>().norm() / m.elem_length[e]);
    strain = std::max(strain, std::abs(ef.d[e].head<3>().norm() / m.elem_length[e] - 1.0));
  }
  ASSERT_GT(kappa * kRadius, 0.01);  // bent enough for the bound to mean something
  const std::vector<Vec3> x = place(m, p, r.X_WN);
  // The tips moved (out of plane, with the load).
  EXPECT_LT((r.X_WN[m.elem_node_b[m.beam_elem_adr[1] + m.beam_elem_num[1] - 1]].p).z(), -0.02);
  const double allowed = kappa * kRadius + strain;
  double worst = 0.0;
  for (const auto& t : p.F)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      const double ratio = (x[a] - x[b]).norm() / (p.X_ref[a] - p.X_ref[b]).norm();
      worst = std::max(worst, std::abs(ratio - 1.0));
      EXPECT_LE(std::abs(ratio - 1.0), allowed) << "edge " << a << "-" << b;
    }
  std::cout << "kappa r = " << kappa * kRadius << ", axial strain " << strain << ", worst edge |ratio - 1| = " << worst
            << " (allowed " << allowed << ")\n";
}
