// tests/topology/separate_bodies_test.cpp — a part's shells grouped into bodies: apart they are bodies of their
// own, largest first; a cavity, an overlap or faces in contact keep them one body.
#include "topology/separate_bodies.hpp"

#include <gtest/gtest.h>

#include "importer/primitive_meshes.hpp"
#include "importer/repair_mesh.hpp"

namespace {

using rf::Vec3;
using rf::importer::TriMesh;

TriMesh moved(TriMesh m, const Vec3& by) {
  m.V.rowwise() += by.transpose();
  return m;
}

TriMesh inward(TriMesh m) {
  m.F.col(1).swap(m.F.col(2));
  return m;
}

// One part holding the meshes given (their vertices kept apart: no shared edge).
rf::importer::Part part_of(const std::vector<TriMesh>& meshes) {
  rf::importer::Part p;
  p.name = "fingers";
  p.source_file = "fingers.obj";
  int nv = 0, nf = 0;
  for (const auto& m : meshes) nv += m.n_vertices(), nf += m.n_faces();
  p.mesh.V.resize(nv, 3);
  p.mesh.F.resize(nf, 3);
  int v = 0, f = 0;
  for (const auto& m : meshes) {
    p.mesh.V.middleRows(v, m.n_vertices()) = m.V;
    p.mesh.F.middleRows(f, m.n_faces()) = m.F.array() + v;
    v += m.n_vertices();
    f += m.n_faces();
  }
  p.repair = rf::importer::repair_mesh(p.mesh);
  return p;
}

TEST(SeparateBodies, BarsApartAreBodiesOfTheirOwnLargestFirst) {
  const TriMesh thin = rf::importer::make_box(Vec3(0.2, 0.01, 0.01));
  const TriMesh thick = rf::importer::make_box(Vec3(0.2, 0.02, 0.02));
  const auto p = part_of({moved(thin, Vec3(0, -0.02, 0)), moved(thick, Vec3(0, 0.02, 0))});
  const auto bodies = rf::topology::separate_bodies(p);
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[0].name, "fingers/body_1");
  EXPECT_EQ(bodies[1].name, "fingers/body_2");
  // The thick bar first, each closed with its own 12 triangles, at its own place.
  for (const auto& b : bodies) {
    EXPECT_TRUE(b.repair.closed());
    EXPECT_EQ(b.mesh.n_faces(), 12);
    EXPECT_EQ(b.source_file, "fingers.obj");
    EXPECT_FALSE(b.mass.has_value());
  }
  EXPECT_DOUBLE_EQ(bodies[0].mesh.V.col(1).mean(), 0.02);
  EXPECT_DOUBLE_EQ(bodies[1].mesh.V.col(1).mean(), -0.02);
  EXPECT_NEAR(bodies[0].mesh.V.col(2).maxCoeff(), 0.01, 1e-15);
}

TEST(SeparateBodies, ACavityAnOverlapOrFacesInContactKeepOneBody) {
  const TriMesh box = rf::importer::make_box(Vec3(0.2, 0.04, 0.04));
  // A hollow bar: the cavity is a shell inside the solid.
  const auto hollow = part_of({box, inward(rf::importer::make_box(Vec3(0.18, 0.02, 0.02)))});
  ASSERT_EQ(hollow.repair.shells.size(), 2u);
  EXPECT_EQ(rf::topology::separate_bodies(hollow).size(), 1u);
  EXPECT_EQ(rf::topology::separate_bodies(hollow)[0].name, "fingers");
  // Two bars crossing each other.
  const auto crossing = part_of({box, moved(rf::importer::make_box(Vec3(0.04, 0.2, 0.02)), Vec3(0.05, 0, 0))});
  EXPECT_EQ(rf::topology::separate_bodies(crossing).size(), 1u);
  // A pad glued onto a bar: faces in contact, meshed apart (its corners lie on the bar's top face).
  const auto glued = part_of({box, moved(rf::importer::make_box(Vec3(0.05, 0.02, 0.01)), Vec3(0, 0, 0.025))});
  EXPECT_EQ(rf::topology::separate_bodies(glued).size(), 1u);
}

TEST(SeparateBodies, ABodyInAnotherOnesHollowIsApartWhenItDoesNotTouch) {
  // A tube of square section (outer shell, inner wall as an open-ended cavity would be: here a closed void)
  // holding a thin rod in its cavity, clear of the walls: the rod is a body of its own.
  const TriMesh outer = rf::importer::make_box(Vec3(0.2, 0.06, 0.06));
  const TriMesh cavity = inward(rf::importer::make_box(Vec3(0.18, 0.04, 0.04)));
  const TriMesh rod = rf::importer::make_box(Vec3(0.1, 0.01, 0.01));
  const auto p = part_of({outer, cavity, rod});
  const auto bodies = rf::topology::separate_bodies(p);
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[0].repair.shells.size(), 2u);  // the hollow box keeps its cavity
  EXPECT_EQ(bodies[1].mesh.n_faces(), 12);
}

TEST(SeparateBodies, AnOpenShellTouchingASolidBelongsToIt) {
  // A flap: two triangles lying on the bar's top face.
  const TriMesh box = rf::importer::make_box(Vec3(0.2, 0.04, 0.04));
  TriMesh flap;
  flap.V.resize(4, 3);
  flap.V << -0.05, -0.01, 0.02, 0.05, -0.01, 0.02, 0.05, 0.01, 0.03, -0.05, 0.01, 0.03;
  flap.F.resize(2, 3);
  flap.F << 0, 1, 2, 0, 2, 3;
  EXPECT_EQ(rf::topology::separate_bodies(part_of({box, flap})).size(), 1u);
  // Lifted clear of it, the flap is apart.
  const auto apart = rf::topology::separate_bodies(part_of({box, moved(flap, Vec3(0, 0, 0.01))}));
  ASSERT_EQ(apart.size(), 2u);
  EXPECT_FALSE(apart[1].repair.closed());  // the open flap last: it has no volume
}

}  // namespace
