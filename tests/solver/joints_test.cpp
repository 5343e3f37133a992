// tests/solver/joints_test.cpp — joint constraint rows: value zero at the assembled reference state and
// analytic gradients against central finite differences on the group, for every joint type.
#include <gtest/gtest.h>

#include <random>

#include "solver/joints.hpp"
#include "solver/lie/se3.hpp"

using namespace rf;
using namespace rf::solver;

namespace {
Vec6 rnd(std::mt19937& g, double s) {
  std::normal_distribution<double> n(0, s);
  Vec6 v;
  for (int i = 0; i < 6; ++i) v[i] = n(g);
  return v;
}
}  // namespace

TEST(Joints, RowsVanishWhenAssembledAndGradientsMatchFiniteDifferences) {
  std::mt19937 g(1);
  for (JointType type : {JointType::Fixed, JointType::Revolute, JointType::Prismatic, JointType::Cylindrical,
                         JointType::Spherical, JointType::Universal, JointType::Planar}) {
    for (bool ground : {false, true}) {
      // Assembled: both joint frames coincide at G.
      const SE3 G = lie::exp_se3(rnd(g, 1.0));
      const SE3 XA = lie::exp_se3(rnd(g, 1.0)), XB = lie::exp_se3(rnd(g, 1.0));
      Joint j;
      j.type = type;
      j.node_a = ground ? -1 : 0;
      j.X_NA_J = ground ? G : XA.inverse() * G;
      j.X_NB_J = XB.inverse() * G;
      const auto rows = joint_rows(type, 0);
      for (const auto& row : rows) {
        double c;
        Vec6 ga, gb;
        constraint_row(j, row, ground ? nullptr : &XA, XB, c, ga, gb);
        EXPECT_NEAR(c, 0.0, 1e-12) << joint_type_name(type) << " " << row.direction;
        // Gradients at a displaced (unassembled) state.
        const SE3 YA = XA * lie::exp_se3(rnd(g, 0.3)), YB = XB * lie::exp_se3(rnd(g, 0.3));
        constraint_row(j, row, ground ? nullptr : &YA, YB, c, ga, gb);
        for (int k = 0; k < 12; ++k) {
          if (ground && k < 6) continue;
          Vec6 d = Vec6::Zero();
          d[k % 6] = 1e-6;
          double cp, cm;
          Vec6 t1, t2;
          const SE3 Ap = k < 6 ? YA * lie::exp_se3(d) : YA, Am = k < 6 ? YA * lie::exp_se3(-d) : YA;
          const SE3 Bp = k >= 6 ? YB * lie::exp_se3(d) : YB, Bm = k >= 6 ? YB * lie::exp_se3(-d) : YB;
          constraint_row(j, row, ground ? nullptr : &Ap, Bp, cp, t1, t2);
          constraint_row(j, row, ground ? nullptr : &Am, Bm, cm, t1, t2);
          const double fd = (cp - cm) / 2e-6, an = k < 6 ? ga[k] : gb[k - 6];
          EXPECT_NEAR(fd, an, 1e-8) << joint_type_name(type) << " " << row.direction << " dof " << k;
        }
      }
    }
  }
}

TEST(Joints, RowCountsMatchTheDegreesOfFreedom) {
  EXPECT_EQ(joint_rows(JointType::Fixed, 0).size(), 6u);
  EXPECT_EQ(joint_rows(JointType::Revolute, 0).size(), 5u);
  EXPECT_EQ(joint_rows(JointType::Prismatic, 0).size(), 5u);
  EXPECT_EQ(joint_rows(JointType::Cylindrical, 0).size(), 4u);
  EXPECT_EQ(joint_rows(JointType::Spherical, 0).size(), 3u);
  EXPECT_EQ(joint_rows(JointType::Universal, 0).size(), 4u);
  EXPECT_EQ(joint_rows(JointType::Planar, 0).size(), 3u);
}

TEST(Joints, RowHessiansMatchFiniteDifferencesOfTheGradients) {
  // The constraint-force stiffness lambda H of every row kind (and of the joint coordinates) against
  // central differences of the analytic gradients, at displaced (unassembled) states.
  std::mt19937 g(7);
  for (JointType type : {JointType::Fixed, JointType::Revolute, JointType::Prismatic, JointType::Cylindrical,
                         JointType::Universal, JointType::Planar}) {
    for (bool ground : {false, true}) {
      const SE3 XA = lie::exp_se3(rnd(g, 1.0)), XB = lie::exp_se3(rnd(g, 1.0));
      Joint j;
      j.type = type;
      j.node_a = ground ? -1 : 0;
      j.X_NA_J = lie::exp_se3(rnd(g, 0.5));
      j.X_NB_J = lie::exp_se3(rnd(g, 0.5));
      auto rows = joint_rows(type, 0);
      if (has_coordinate(type)) rows.push_back(coordinate_row(type, 0));
      const SE3 YA = XA * lie::exp_se3(rnd(g, 0.3)), YB = XB * lie::exp_se3(rnd(g, 0.3));
      for (const auto& row : rows) {
        Mat12 H;
        constraint_row_hessian(j, row, ground ? nullptr : &YA, YB, H);
        Mat12 fd = Mat12::Zero();
        for (int k = 0; k < 12; ++k) {
          if (ground && k < 6) continue;
          Vec6 d = Vec6::Zero();
          d[k % 6] = 1e-6;
          const SE3 Ap = k < 6 ? YA * lie::exp_se3(d) : YA, Am = k < 6 ? YA * lie::exp_se3(-d) : YA;
          const SE3 Bp = k >= 6 ? YB * lie::exp_se3(d) : YB, Bm = k >= 6 ? YB * lie::exp_se3(-d) : YB;
          double c;
          Vec6 ap, bp, am, bm;
          constraint_row(j, row, ground ? nullptr : &Ap, Bp, c, ap, bp);
          constraint_row(j, row, ground ? nullptr : &Am, Bm, c, am, bm);
          fd.col(k).head<6>() = (ap - am) / 2e-6;
          fd.col(k).tail<6>() = (bp - bm) / 2e-6;
        }
        EXPECT_LT((H - fd).cwiseAbs().maxCoeff(), 1e-7 * (1.0 + fd.cwiseAbs().maxCoeff()))
            << joint_type_name(type) << (ground ? " (ground) " : " ") << row.direction << "\nH\n" << H << "\nfd\n" << fd;
      }
    }
  }
}
