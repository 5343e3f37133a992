// tests/importer/union_mass_properties_test.cpp — the union of overlapping closed shells against closed forms:
// two overlapping boxes (inclusion-exclusion of boxes, exact) and two overlapping spheres (the lens volume).
#include <gtest/gtest.h>

#include <cmath>

#include "importer/mass_properties.hpp"
#include "importer/primitive_meshes.hpp"
#include "importer/repair_mesh.hpp"

namespace rf::importer {
namespace {

// Integrals over an axis-aligned box [lo, hi] of 1, x and x x^T (about the origin).
struct BoxMoments {
  double V = 0;
  Vec3 S1 = Vec3::Zero();
  Mat3 S2 = Mat3::Zero();
};

BoxMoments box_moments(const Vec3& lo, const Vec3& hi) {
  BoxMoments m;
  const Vec3 d = (hi - lo).cwiseMax(0.0);
  m.V = d.prod();
  if (m.V == 0) return m;
  const Vec3 c = 0.5 * (lo + hi);
  m.S1 = m.V * c;
  m.S2 = m.V * c * c.transpose();
  for (int k = 0; k < 3; ++k) m.S2(k, k) += m.V * d[k] * d[k] / 12.0;
  return m;
}

TriMesh box_between(const Vec3& lo, const Vec3& hi) {
  TriMesh m = make_box(hi - lo);
  m.V.rowwise() += (0.5 * (lo + hi)).transpose();
  return m;
}

TriMesh concatenate(const TriMesh& a, const TriMesh& b) {
  TriMesh m;
  m.V.resize(a.n_vertices() + b.n_vertices(), 3);
  m.V << a.V, b.V;
  m.F.resize(a.n_faces() + b.n_faces(), 3);
  m.F << a.F, (b.F.array() + a.n_vertices()).matrix();
  return m;
}

MassProperties union_of(const TriMesh& m, double density, bool* exact = nullptr, int max_slabs = 100000) {
  int n_shells = 0;
  const std::vector<int> shell = face_shells(m, &n_shells);
  std::vector<int> group(n_shells);
  for (int s = 0; s < n_shells; ++s) group[s] = s;
  return compute_union_mass_properties(m, shell, group, density, max_slabs, exact);
}

TEST(UnionMassProperties, TwoOverlappingBoxesAreExact) {
  // Inclusion-exclusion: every integral over A u B is the one over A plus over B minus over A n B (a box).
  const Vec3 alo(0, 0, 0), ahi(1, 1, 1), blo(0.5, 0.3, -0.2), bhi(1.7, 0.9, 0.6);
  const BoxMoments a = box_moments(alo, ahi), b = box_moments(blo, bhi),
                   ab = box_moments(alo.cwiseMax(blo), ahi.cwiseMin(bhi));
  const double rho = 7.0, V = a.V + b.V - ab.V;
  const Vec3 com = (a.S1 + b.S1 - ab.S1) / V;
  const Mat3 C = rho * (a.S2 + b.S2 - ab.S2 - V * com * com.transpose());
  const Mat3 I = C.trace() * Mat3::Identity() - C;
  bool exact = false;
  const MassProperties mp = union_of(concatenate(box_between(alo, ahi), box_between(blo, bhi)), rho, &exact);
  EXPECT_TRUE(exact);
  EXPECT_NEAR(mp.volume, V, 1e-14);
  EXPECT_NEAR(mp.mass, rho * V, 1e-13);
  EXPECT_LE((mp.com_W - com).norm(), 1e-14);
  EXPECT_LE((mp.I_com_W - I).cwiseAbs().maxCoeff(), 1e-13) << mp.I_com_W << "\nexpected\n" << I;
}

// Turned so that no face is parallel to an axis: the curve where the boxes cross then has vertices at
// heights no box vertex has, which the slab levels must include for the result to stay exact.
TEST(UnionMassProperties, TurnedOverlappingBoxesAreExact) {
  const Vec3 alo(0, 0, 0), ahi(1, 1, 1), blo(0.5, 0.3, -0.2), bhi(1.7, 0.9, 0.6);
  const BoxMoments a = box_moments(alo, ahi), b = box_moments(blo, bhi),
                   ab = box_moments(alo.cwiseMax(blo), ahi.cwiseMin(bhi));
  const double V = a.V + b.V - ab.V;
  const Vec3 com = (a.S1 + b.S1 - ab.S1) / V;
  const Mat3 C = a.S2 + b.S2 - ab.S2 - V * com * com.transpose();
  const Mat3 I = C.trace() * Mat3::Identity() - C;
  const Mat3 R = Eigen::AngleAxisd(0.9, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
  const Vec3 t(0.3, -2.0, 5.0);
  TriMesh m = concatenate(box_between(alo, ahi), box_between(blo, bhi));
  for (int v = 0; v < m.n_vertices(); ++v) m.V.row(v) = (R * m.V.row(v).transpose() + t).transpose();
  const MassProperties mp = union_of(m, 1.0);
  EXPECT_NEAR(mp.volume, V, 1e-13);
  EXPECT_LE((mp.com_W - (R * com + t)).norm(), 1e-13);
  EXPECT_LE((mp.I_com_W - R * I * R.transpose()).cwiseAbs().maxCoeff(), 1e-13);
}

TEST(UnionMassProperties, BoxInsideABoxCountsOnce) {
  const MassProperties mp = union_of(concatenate(box_between(Vec3::Zero(), Vec3::Ones()),
                                                 box_between(Vec3::Constant(0.25), Vec3::Constant(0.5))),
                                     1.0);
  EXPECT_NEAR(mp.volume, 1.0, 1e-14);
  EXPECT_LE((mp.com_W - Vec3::Constant(0.5)).norm(), 1e-14);
}

// Lens (intersection) of two balls of radius R whose centres are d apart: pi (4R + d)(2R - d)^2 / 12
// (e.g. Weisstein, "Sphere-Sphere Intersection", MathWorld).
double lens_volume(double R, double d) { return M_PI * (4 * R + d) * (2 * R - d) * (2 * R - d) / 12.0; }

TEST(UnionMassProperties, TwoOverlappingSpheresConvergeToTheLensFormula) {
  // The UV spheres are inscribed (vertices on the sphere, convex), so their union lies inside the balls'
  // union and misses at most what each polyhedron misses of its ball:
  //   0 <= V(balls' union) - V(polyhedra's union) <= 2 (4/3 pi R^3 - V(polyhedron)).
  // The bound shrinks like 1/n^2 with the segment count n, and so must the error.
  const double R = 0.05, d = 0.06;
  const double V_ball = 4.0 / 3.0 * M_PI * R * R * R, V_true = 2 * V_ball - lens_volume(R, d);
  double previous_error = INFINITY;
  for (int n : {16, 32, 64}) {
    const TriMesh a = make_sphere(R, n);
    const double V_poly = compute_polyhedron_mass_properties(a, 1.0).volume;
    MassProperties along[2];
    for (int axis : {0, 1}) {
      TriMesh b = a;
      b.V.col(axis).array() += d;
      along[axis] = union_of(concatenate(a, b), 1.0);
      // By symmetry the centre of gravity of the polyhedra's union is midway between the centres.
      EXPECT_LE((along[axis].com_W - 0.5 * d * Vec3::Unit(axis)).norm(), 1e-14) << "n = " << n;
    }
    // A UV sphere with n divisible by 4 is unchanged by a quarter turn about z, so the union is the same
    // shifted along x (crossing curve across the integration lines) or along y (across the slabs):
    // agreement to rounding (about 1e6 summed terms) is what says the integration is exact for the polyhedra
    // (before the crossing levels were added it differed by 3e-8).
    EXPECT_NEAR(along[0].volume, along[1].volume, 1e-13 * V_true) << "n = " << n;
    EXPECT_NEAR(along[0].I_com_W(2, 2), along[1].I_com_W(2, 2), 1e-13 * along[0].I_com_W(2, 2)) << "n = " << n;
    const double error = V_true - along[0].volume, bound = 2 * (V_ball - V_poly);
    EXPECT_GE(error, 0.0) << "n = " << n;
    EXPECT_LE(error, bound) << "n = " << n;
    EXPECT_LT(error, 0.3 * previous_error) << "n = " << n << ": not converging (second order gives 0.25)";
    previous_error = error;
  }
}

TEST(UnionMassProperties, MergedSlabsAreSaidAndStayClose) {
  // Past max_slabs the levels are merged and the overlap's share is no longer integrated exactly: faces
  // start and end inside merged slabs, where the cross-section has kinks. Only the overcount is affected
  // (the sum of the groups stays exact). Measured here (the relative volume error): 1.1e-4 at 16 slabs,
  // 1.8e-5 at 32, 3.9e-7 at 64, 8.7e-7 at 128 and 256: not monotone, so no convergence order is claimed;
  // the importer says the result is approximate, and 64 slabs or more keep this pair within 2e-6.
  TriMesh a = make_sphere(0.05, 32), b = a;
  b.V.col(0).array() += 0.06;
  const TriMesh m = concatenate(a, b);
  bool exact = false;
  const double V_exact = union_of(m, 1.0, &exact).volume;
  ASSERT_TRUE(exact);
  for (int slabs : {64, 128, 256}) {
    const double V = union_of(m, 1.0, &exact, slabs).volume;
    EXPECT_FALSE(exact);
    EXPECT_NEAR(V, V_exact, 2e-6 * V_exact) << slabs << " slabs";
  }
}

TEST(UnionMassProperties, DisjointShellsAddUp) {
  // Far apart, the union is the sum, and the polyhedron formula gives it exactly.
  const TriMesh a = make_sphere(0.1, 24);
  TriMesh b = make_cylinder(0.05, 0.3, 20);
  b.V.rowwise() += Vec3(0.5, 0.2, -0.1).transpose();
  const TriMesh both = concatenate(a, b);
  const MassProperties exact = compute_polyhedron_mass_properties(both, 3.0);
  const MassProperties mp = union_of(both, 3.0);
  EXPECT_NEAR(mp.volume, exact.volume, 1e-14);
  EXPECT_LE((mp.com_W - exact.com_W).norm(), 1e-13);
  EXPECT_LE((mp.I_com_W - exact.I_com_W).cwiseAbs().maxCoeff(), 1e-13 * exact.I_com_W.norm());
}

}  // namespace
}  // namespace rf::importer
