// tests/test_utils/skin_checks.hpp — placing a bound skin part at node poses, and the rigid-motion check the
// skinning tests share.
#pragma once
#include <gtest/gtest.h>

#include <vector>

#include "exporter/skin.hpp"
#include "solver/lie/se3.hpp"

namespace rf::test {

/// The part's vertices with the model's nodes at poses X.
inline std::vector<Vec3> place(const solver::Model& m, const exporter::SkinPart& part, const std::vector<SE3>& X) {
  exporter::ElementFrames ef;
  exporter::compute_element_frames(m, X, ef);
  std::vector<Vec3> out;
  exporter::place_part(part, X, ef, out);
  return out;
}

/// Every node moved by one large rigid motion G (2.35 rad and a translation) moves every vertex by G.
inline void expect_rigid_motion_moves_every_vertex(const solver::Model& m, const exporter::SkinPart& p, double tol) {
  Vec6 xi;
  xi << 0.3, -1.2, 0.7, 0.9, -0.4, 2.1;
  const SE3 G = lie::exp_se3(xi);
  std::vector<SE3> X(m.node_X0.size());
  for (std::size_t n = 0; n < X.size(); ++n) X[n] = G * m.node_X0[n];
  const std::vector<Vec3> x = place(m, p, X);
  ASSERT_EQ(x.size(), p.X_ref.size());
  for (std::size_t i = 0; i < x.size(); ++i) ASSERT_LT((x[i] - G.act(p.X_ref[i])).norm(), tol) << "vertex " << i;
}

}  // namespace rf::test
