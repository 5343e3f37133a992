// tests/topology/skeleton_centerline_test.cpp — skeleton centerlines: the graph reduction on hand-made
// graphs, generated solids with known centerlines (cylinder axis, torus arc, a Y of capsules, a bar with a
// through hole), bad input, and the real soft parts of ../shared/data/real (skipped when absent).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "importer/import_assembly.hpp"
#include "importer/primitive_meshes.hpp"
#include "importer/repair_mesh.hpp"
#include "tests/topology/implicit_mesh.hpp"
#include "topology/centerline_polyline.hpp"
#include "topology/inside_surface.hpp"
#include "topology/skeleton_centerline.hpp"
#include "topology/skeleton_graph.hpp"
#include "tests/test_utils/paths.hpp"

namespace rf::topology {
namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using importer::TriMesh;

// ---------------------------------------------------------------------------------------------------
// Polylines

TEST(CenterlinePolyline, ResamplesToEqualArcLength) {
  const std::vector<Vec3> l{{0, 0, 0}, {1, 0, 0}, {1, 3, 0}};  // length 4
  const auto r = resample_polyline(l, 5);
  ASSERT_EQ(r.size(), 5u);
  for (size_t i = 1; i < r.size(); ++i) EXPECT_NEAR((r[i] - r[i - 1]).norm(), 1.0, 1e-12);
  EXPECT_TRUE(r[1].isApprox(Vec3(1, 0, 0)));
  EXPECT_TRUE(r[2].isApprox(Vec3(1, 1, 0)));
  EXPECT_TRUE(r[4].isApprox(Vec3(1, 3, 0)));
  EXPECT_NEAR(polyline_length(l), 4.0, 1e-15);
}

TEST(CenterlinePolyline, TaubinSmoothingKeepsAStraightLineAndItsEnds) {
  std::vector<Vec3> l;
  for (int i = 0; i <= 10; ++i) l.emplace_back(0.1 * i, (i % 2 ? 0.01 : -0.01) * (i > 0 && i < 10), 0);
  taubin_smooth(l, 20);
  EXPECT_TRUE(l.front().isApprox(Vec3(0, 0, 0)));
  EXPECT_TRUE(l.back().isApprox(Vec3(1, 0, 0)));
  for (const Vec3& p : l) EXPECT_LT(std::abs(p.y()), 0.002);  // the zigzag is damped
}

TEST(CenterlinePolyline, EndTangentAveragesOverTheWindow) {
  const std::vector<Vec3> l{{0, 0, 0}, {1, 0, 0}, {2, 0.1, 0}, {3, 0, 0}};
  EXPECT_TRUE(end_tangent(l, 2.5).isApprox(Vec3(1, 0, 0)));
}

// ---------------------------------------------------------------------------------------------------
// Skeleton graph to branches

/// A polyline chain of `n` edges from a to b appended to g; returns the indices of its end vertices.
std::pair<int, int> add_chain(SkeletonGraph& g, const Vec3& a, const Vec3& b, int n, double size, int from = -1) {
  int prev = from;
  int first = from;
  for (int i = from < 0 ? 0 : 1; i <= n; ++i) {
    g.points.push_back(a + (b - a) * double(i) / n);
    g.section_size.push_back(size);
    const int v = static_cast<int>(g.points.size()) - 1;
    if (prev >= 0) g.edges.push_back({prev, v});
    if (first < 0) first = v;
    prev = v;
  }
  return {first, prev};
}

TEST(SkeletonGraph, ChainIsOneBranchStartingAtItsThickerEnd) {
  SkeletonGraph g;
  add_chain(g, {0, 0, 0}, {1, 0, 0}, 10, 0.05);
  for (int i = 6; i <= 10; ++i) g.section_size[i] = 0.1;  // thicker towards x = 1
  DiagnosticSink sink;
  const auto b = skeleton_branches(g, 1.0, sink, "rod");
  ASSERT_EQ(b.branches.size(), 1u);
  EXPECT_TRUE(b.branches[0].points.front().isApprox(Vec3(1, 0, 0)));
  EXPECT_EQ(b.branches[0].points.size(), 11u);
  EXPECT_TRUE(b.junctions.empty());
  EXPECT_TRUE(sink.diagnostics().empty());
}

TEST(SkeletonGraph, ShortSideBranchIsPrunedAndLongArmsKept) {
  SkeletonGraph g;
  const auto [a0, hub] = add_chain(g, {-1, 0, 0}, {0, 0, 0}, 10, 0.1);
  add_chain(g, {0, 0, 0}, {1, 0, 0}, 10, 0.1, hub);
  add_chain(g, {0, 0, 0}, {0, 1, 0}, 10, 0.1, hub);
  add_chain(g, {0, 0, 0}, {0, 0, 0.05}, 2, 0.1, hub);  // a ridge: shorter than the section size 0.1
  DiagnosticSink sink;
  const auto b = skeleton_branches(g, 1.0, sink, "y");
  EXPECT_EQ(b.n_pruned, 1);
  ASSERT_EQ(b.branches.size(), 3u);
  ASSERT_EQ(b.junctions.size(), 1u);
  EXPECT_TRUE(b.junctions[0].isZero());
  EXPECT_EQ(b.branches[0].start_junction, -1);  // the first branch starts at its free end
  EXPECT_EQ(b.branches[0].end_junction, 0);
  for (size_t i = 1; i < 3; ++i) {
    EXPECT_EQ(b.branches[i].start_junction, 0);  // the others start at the junction they share with it
    EXPECT_EQ(b.branches[i].end_junction, -1);
    EXPECT_TRUE(b.branches[i].points.front().isZero());
  }
}

TEST(SkeletonGraph, PruningNeverRemovesTheLastBranchesOfAJunction) {
  SkeletonGraph g;  // three stubs all shorter than the section size: a compact blob
  const auto [a, hub] = add_chain(g, {0.01, 0, 0}, {0, 0, 0}, 1, 1.0);
  add_chain(g, {0, 0, 0}, {0, 0.01, 0}, 1, 1.0, hub);
  add_chain(g, {0, 0, 0}, {0, 0, 0.02}, 1, 1.0, hub);
  DiagnosticSink sink;
  const auto b = skeleton_branches(g, 1.0, sink, "blob");
  EXPECT_EQ(b.n_pruned, 1);
  ASSERT_EQ(b.branches.size(), 1u);  // the two left merge through the former junction
  EXPECT_NEAR(polyline_length(b.branches[0].points), 0.03, 1e-12);
}

TEST(SkeletonGraph, LoopAroundAHoleIsBrokenWithAWarning) {
  SkeletonGraph g;  // a bar with a hole: tail, two rails of different length around the hole, tail
  const auto [t0, left] = add_chain(g, {-2, 0, 0}, {-1, 0, 0}, 10, 0.1);
  const auto [u0, u1] = add_chain(g, {-1, 0, 0}, {1, 0.0, 0}, 20, 0.1, left);  // straight rail
  const int right = u1;
  const auto [l0, l1] = add_chain(g, {-1, 0, 0}, {0, -0.5, 0}, 8, 0.1, left);  // bent rail, longer
  add_chain(g, {0, -0.5, 0}, {1, 0, 0}, 8, 0.1, l1);
  g.edges.back()[1] = right;  // close the bent rail on the right junction
  g.points.pop_back();
  g.section_size.pop_back();
  add_chain(g, {1, 0, 0}, {2, 0, 0}, 10, 0.1, right);
  DiagnosticSink sink;
  const auto b = skeleton_branches(g, 1.0, sink, "holed");
  EXPECT_EQ(b.n_loops_broken, 1);
  EXPECT_THAT(sink.format_all(), ContainsRegex("warning: part 'holed': the skeleton has 1 loop"));
  ASSERT_EQ(b.branches.size(), 1u);  // tails and the kept rail merge into one branch
  double min_y = 0.0;
  for (const Vec3& p : b.branches[0].points) min_y = std::min(min_y, p.y());
  // The shortest route between the free ends (-2, 0, 0) and (2, 0, 0) keeps the straight rail, not the
  // longer bent one: the centerline runs straight from end to end.
  EXPECT_EQ(min_y, 0.0);
  EXPECT_NEAR(polyline_length(b.branches[0].points), 4.0, 1e-12);
}

TEST(SkeletonGraph, ClosedCurveIsCutOpen) {
  SkeletonGraph g;
  for (int i = 0; i < 12; ++i) {
    g.points.emplace_back(std::cos(i * M_PI / 6), std::sin(i * M_PI / 6), 0);
    g.section_size.push_back(0.1);
    g.edges.push_back({i, (i + 1) % 12});
  }
  DiagnosticSink sink;
  const auto b = skeleton_branches(g, 1.0, sink, "ring");
  EXPECT_EQ(b.n_loops_broken, 1);
  ASSERT_EQ(b.branches.size(), 1u);
  EXPECT_EQ(b.branches[0].points.size(), 12u);
  EXPECT_THAT(sink.format_all(), HasSubstr("part 'ring'"));
}

TEST(SkeletonGraph, SinglePointGivesNoBranch) {
  SkeletonGraph g;
  g.points.emplace_back(0, 0, 0);
  g.section_size.push_back(0.1);
  DiagnosticSink sink;
  EXPECT_TRUE(skeleton_branches(g, 1.0, sink, "dot").branches.empty());
}

// ---------------------------------------------------------------------------------------------------
// Generated solids

/// Every centerline point inside `mesh`; free ends, extended to the surface, may lie on it (within
/// `tolerance`).
void expect_inside(const TriMesh& mesh, const Centerline& c, double tolerance) {
  const InsideSurface inside(mesh);
  for (size_t b = 0; b < c.branches.size(); ++b)
    for (size_t i = 0; i < c.branches[b].points.size(); ++i)
      EXPECT_TRUE(inside.contains(c.branches[b].points[i],
                                  (i == 0 && c.branches[b].start_junction < 0) ||
                                          (i + 1 == c.branches[b].points.size() && c.branches[b].end_junction < 0)
                                      ? tolerance
                                      : 0.0))
          << "branch " << b << " point " << i << " (" << c.branches[b].points[i].transpose() << ") is outside, "
          << inside.distance(c.branches[b].points[i]) << " from the surface";
}

double total_length(const Centerline& c) {
  double l = 0.0;
  for (const auto& b : c.branches) l += polyline_length(b.points);
  return l;
}

TEST(SkeletonCenterline, CylinderAxisFromEndFaceToEndFace) {
  const double r = 0.01, L = 0.2;
  const TriMesh m = importer::make_cylinder(r, L, 32);  // long sliver triangles: needs the remeshing
  DiagnosticSink sink;
  SkeletonOptions opt;
  opt.points_per_branch = 41;
  const Centerline c = skeleton_centerline(m, opt, sink, "rod");
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(c.branches.size(), 1u);
  EXPECT_EQ(c.method, "skeleton");
  const auto& p = c.branches[0].points;
  ASSERT_EQ(p.size(), 41u);
  for (const Vec3& q : p) EXPECT_LT(std::hypot(q.x(), q.y()), 0.1 * r) << q.transpose();
  const double z0 = std::min(p.front().z(), p.back().z()), z1 = std::max(p.front().z(), p.back().z());
  EXPECT_NEAR(z0, -L / 2, 0.01 * L);  // reaches the end faces (extended along the tangent)
  EXPECT_NEAR(z1, L / 2, 0.01 * L);
  expect_inside(m, c, 1e-6 * L);
}

TEST(SkeletonCenterline, TorusSegmentFollowsTheArc) {
  const double R = 0.05, r = 0.006, angle = 2.0 * M_PI / 3;
  const TriMesh m = test::mesh_implicit(test::torus_segment(R, r, angle), Vec3(-0.04, -0.01, -0.01),
                                        Vec3(0.06, 0.06, 0.01), 0.0015);
  DiagnosticSink sink;
  const Centerline c = skeleton_centerline(m, {}, sink, "arc");
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(c.branches.size(), 1u);
  const auto& p = c.branches[0].points;
  for (const Vec3& q : p) {
    EXPECT_NEAR(q.z(), 0.0, 0.1 * r);
    // On the arc where the skeleton runs; its last two radii or so before each round tip are the straight
    // extension along the end tangent, which leaves the arc by about d^2 / 2R.
    const double phi = std::atan2(q.y(), q.x());
    if (phi > 2 * r / R && phi < angle - 2 * r / R) EXPECT_NEAR(std::hypot(q.x(), q.y()), R, 0.1 * r) << q.transpose();
  }
  // Both ends reach the round tips (the arc's ends prolonged by r along the arc's tangent).
  const Vec3 tip0(R, -r, 0), tip1 = Vec3(R * std::cos(angle), R * std::sin(angle), 0) +
                                    r * Vec3(-std::sin(angle), std::cos(angle), 0);
  const double d0 = std::min((p.front() - tip0).norm(), (p.back() - tip0).norm());
  const double d1 = std::min((p.front() - tip1).norm(), (p.back() - tip1).norm());
  EXPECT_LT(d0, 0.3 * r);
  EXPECT_LT(d1, 0.3 * r);
  // Arc length R angle plus the two round tips of length r.
  EXPECT_NEAR(total_length(c), R * angle + 2 * r, 0.02 * R * angle);
  expect_inside(m, c, 1e-3 * r);
}

// The same part gives the same skeleton, bit for bit, whatever the process allocated before: CGAL's flow
// orders its edge collapses by handle address, and its nodes now come from an address-ordered arena.
// (Before, the carotid's branch lengths varied by 10 % with the length of the project's file path.)
std::vector<Vec3> all_points(const Centerline& c) {
  std::vector<Vec3> out;
  for (const auto& b : c.branches) out.insert(out.end(), b.points.begin(), b.points.end());
  return out;
}

TEST(SkeletonCenterline, SameSkeletonWhateverTheHeapHoldsBefore) {
  const double L = 0.05, r = 0.006;
  const TriMesh m = test::mesh_implicit(
      test::unite({test::capsule(Vec3::Zero(), Vec3(L, 0, 0), r), test::capsule(Vec3::Zero(), Vec3(-0.5 * L, 0.8 * L, 0), r),
                   test::capsule(Vec3::Zero(), Vec3(-0.5 * L, -0.8 * L, 0.1 * L), r)}),
      Vec3(-0.04, -0.06, -0.015), Vec3(0.06, 0.06, 0.015), 0.0015);
  std::vector<Vec3> first;
  std::vector<std::unique_ptr<char[]>> clutter;
  for (int run = 0; run < 4; ++run) {
    // Scattered small blocks, some freed again, shift where the next allocations land.
    for (int k = 0; k < 3000 * run + 11; ++k) clutter.emplace_back(new char[16 + 8 * (k % 37)]);
    for (std::size_t k = 0; k < clutter.size(); k += 3) clutter[k].reset();
    DiagnosticSink sink;
    const std::vector<Vec3> p = all_points(skeleton_centerline(m, {}, sink, "y"));
    ASSERT_FALSE(sink.has_errors()) << sink.format_all();
    if (run == 0) {
      first = p;
      continue;
    }
    ASSERT_EQ(p.size(), first.size()) << "run " << run;
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(p[i], first[i]) << "run " << run << ", point " << i;
  }
}

TEST(SkeletonCenterline, YOfThreeCapsulesHasThreeBranchesAndOneJunction) {
  const double L = 0.05, r = 0.006;
  std::vector<Vec3> tips;
  for (int k = 0; k < 3; ++k) tips.emplace_back(L * std::cos(2 * M_PI * k / 3), L * std::sin(2 * M_PI * k / 3), 0);
  const TriMesh m = test::mesh_implicit(
      test::unite({test::capsule(Vec3::Zero(), tips[0], r), test::capsule(Vec3::Zero(), tips[1], r),
                   test::capsule(Vec3::Zero(), tips[2], r)}),
      Vec3(-0.04, -0.06, -0.01), Vec3(0.06, 0.06, 0.01), 0.0015);
  DiagnosticSink sink;
  const Centerline c = skeleton_centerline(m, {}, sink, "y");
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(c.branches.size(), 3u);
  ASSERT_EQ(c.junctions.size(), 1u);
  EXPECT_LT(c.junctions[0].norm(), r);  // near the common centre
  for (const auto& b : c.branches) {
    EXPECT_TRUE((b.start_junction == 0) != (b.end_junction == 0)) << "each arm joins the junction once";
    EXPECT_TRUE((b.start_junction == 0 ? b.points.front() : b.points.back()).isApprox(c.junctions[0]));
    const Vec3 free_end = b.start_junction < 0 ? b.points.front() : b.points.back();
    double to_tip = 1e9;
    for (const Vec3& t : tips) to_tip = std::min(to_tip, (free_end - (t + r * t.normalized())).norm());
    EXPECT_LT(to_tip, 0.3 * r) << "free end " << free_end.transpose() << " reaches a capsule tip";
  }
  expect_inside(m, c, 1e-3 * r);
}

TEST(SkeletonCenterline, BarWithThroughHoleWarnsOfTheLoop) {
  const TriMesh m = test::mesh_implicit(test::drill_z(test::box(Vec3(0.06, 0.012, 0.004)), 0.0, 0.0, 0.006),
                                        Vec3(-0.07, -0.02, -0.01), Vec3(0.07, 0.02, 0.01), 0.001);
  DiagnosticSink sink;
  const Centerline c = skeleton_centerline(m, {}, sink, "holed bar");
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  EXPECT_THAT(sink.format_all(), ContainsRegex("warning: part 'holed bar': the skeleton has [0-9]+ loop"));
  ASSERT_FALSE(c.branches.empty());
  EXPECT_GT(total_length(c), 0.1);  // still spans the bar, along one side of the hole
  expect_inside(m, c, 1e-4);
}

// ---------------------------------------------------------------------------------------------------
// Bad input

TEST(SkeletonCenterline, CompactPartIsNotSlender) {
  const TriMesh m = importer::make_sphere(0.02, 24);
  SkeletonOptions coarse;  // the flow on a compact part takes many steps: a coarser surface is enough here
  coarse.remesh_relative_edge = 0.03;
  DiagnosticSink sink;
  const Centerline c = skeleton_centerline(m, coarse, sink, "ball");
  EXPECT_TRUE(c.branches.empty());
  EXPECT_THAT(sink.format_all(),
              ContainsRegex("error: part 'ball': (the skeleton has no usable branch|the part is not slender).*rigid body"));
}

TEST(SkeletonCenterline, ShortStubbyCylinderIsNotSlender) {
  const TriMesh m = importer::make_cylinder(0.02, 0.05, 32);  // length 1.25 diameters
  SkeletonOptions coarse;
  coarse.remesh_relative_edge = 0.03;
  DiagnosticSink sink;
  const Centerline c = skeleton_centerline(m, coarse, sink, "puck");
  EXPECT_TRUE(c.branches.empty());
  EXPECT_THAT(sink.format_all(), ContainsRegex("error: part 'puck': .*rigid body"));
}

/// A cylinder without its top cap (an open end, like a vessel's).
TriMesh open_cylinder(double r, double L) {
  TriMesh m = importer::make_cylinder(r, L, 32);
  std::vector<int> keep;
  for (int f = 0; f < m.n_faces(); ++f)
    if (f % 4 != 3) keep.push_back(f);  // every fourth face is a top-cap triangle (make_cylinder's layout)
  TriMesh open;
  open.V = m.V;
  open.F.resize(static_cast<long>(keep.size()), 3);
  for (size_t i = 0; i < keep.size(); ++i) open.F.row(static_cast<long>(i)) = m.F.row(keep[i]);
  return open;
}

TEST(SkeletonCenterline, OpenEndIsFilledOrRefused) {
  const TriMesh m = open_cylinder(0.01, 0.2);
  {
    DiagnosticSink sink;
    const Centerline c = skeleton_centerline(m, {}, sink, "tube");
    EXPECT_FALSE(sink.has_errors()) << sink.format_all();
    ASSERT_EQ(c.branches.size(), 1u);
    EXPECT_NEAR(total_length(c), 0.2, 0.01 * 0.2);
  }
  SkeletonOptions no_fill;
  no_fill.fill_holes = false;
  DiagnosticSink sink;
  EXPECT_TRUE(skeleton_centerline(m, no_fill, sink, "tube").branches.empty());
  EXPECT_THAT(sink.format_all(), ContainsRegex("error: part 'tube': the surface is open \\(1 hole"));
}

TEST(SkeletonCenterline, SheetCannotBeClosed) {
  TriMesh m;  // a flat 10 x 10 grid of squares: its border is a missing side, not a hole
  m.V.resize(121, 3);
  for (int j = 0; j <= 10; ++j)
    for (int i = 0; i <= 10; ++i) m.V.row(j * 11 + i) << 0.01 * i, 0.01 * j, 0.0;
  m.F.resize(200, 3);
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      const int a = j * 11 + i;
      m.F.row(2 * (j * 10 + i)) << a, a + 1, a + 12;
      m.F.row(2 * (j * 10 + i) + 1) << a, a + 12, a + 11;
    }
  DiagnosticSink sink;
  EXPECT_TRUE(skeleton_centerline(m, {}, sink, "sheet").branches.empty());
  EXPECT_THAT(sink.format_all(), ContainsRegex("error: part 'sheet': the surface is open and cannot be closed"));
}

TEST(SkeletonCenterline, TooFewTrianglesAndBadIndicesAreRefused) {
  TriMesh m;
  m.V = Eigen::MatrixXd::Zero(3, 3);
  m.F.resize(1, 3);
  m.F << 0, 1, 2;
  DiagnosticSink sink;
  EXPECT_TRUE(skeleton_centerline(m, {}, sink, "scrap").branches.empty());
  EXPECT_THAT(sink.format_all(), HasSubstr("error: part 'scrap': the surface has 1 triangles"));
  TriMesh bad = importer::make_box(Vec3(1, 1, 1));
  bad.F(3, 1) = 99;
  DiagnosticSink sink2;
  EXPECT_TRUE(skeleton_centerline(bad, {}, sink2, "broken").branches.empty());
  EXPECT_THAT(sink2.format_all(), HasSubstr("error: part 'broken': triangle 3 refers to a vertex that does not exist"));
}

// ---------------------------------------------------------------------------------------------------
// Real parts (../shared/data/real, see SOURCES.md there); millimetre files are read in metres.

using rf::test::real_data;

struct RealSkeletonPart {
  TriMesh mesh;        // as imported (all shells)
  TriMesh outer;       // the largest shell, for the inside test
  Centerline centerline;
  std::string diagnostics;
};

RealSkeletonPart run_real(const std::filesystem::path& file, double unit) {
  RealSkeletonPart r;
  importer::ImportOptions io;
  io.unit = unit;
  DiagnosticSink import_sink;
  const importer::Assembly a = importer::import_assembly(file.string(), io, import_sink);
  EXPECT_EQ(a.parts.size(), 1u) << import_sink.format_all();
  if (a.parts.size() != 1) return r;
  r.mesh = a.parts[0].mesh;
  int n_shells = 0;
  const std::vector<int> shell = importer::face_shells(r.mesh, &n_shells);
  std::vector<int> count(n_shells, 0);
  for (int s : shell) ++count[s];
  const int largest = int(std::max_element(count.begin(), count.end()) - count.begin());
  r.outer.V = r.mesh.V;
  r.outer.F.resize(count[largest], 3);
  for (int f = 0, k = 0; f < r.mesh.n_faces(); ++f)
    if (shell[f] == largest) r.outer.F.row(k++) = r.mesh.F.row(f);
  DiagnosticSink sink;
  r.centerline = skeleton_centerline(r.mesh, {}, sink, file.filename().string());
  r.diagnostics = sink.format_all();
  EXPECT_FALSE(sink.has_errors()) << r.diagnostics;
  return r;
}

#define RF_REAL_PART(var, rel, unit)                                                  \
  const auto var##_file = real_data(rel);                                              \
  RF_REQUIRE_REAL(var##_file);                                                         \
  const RealSkeletonPart var = run_real(var##_file, unit)

TEST(SkeletonRealParts, CableGripperFingerReachesItsFullLength) {
  RF_REAL_PART(p, "SoftRobots/examples/tutorials/CableGripper/details/data/mesh/finger.stl", 1e-3);
  ASSERT_EQ(p.centerline.branches.size(), 1u) << p.diagnostics;
  // SOURCES.md: the finger spans x = -103.4 .. 0 mm; the raw skeleton stops at 80-90 mm. Its
  // base is a 5 mm tab offset from the 15 mm body, so the centerline jogs a little on the way there.
  const auto& q = p.centerline.branches[0].points;
  EXPECT_NEAR(std::max(q.front().x(), q.back().x()), 0.0, 0.02 * 0.1034);
  EXPECT_NEAR(std::min(q.front().x(), q.back().x()), -0.1034, 0.02 * 0.1034);
  // Skeleton wiggles and the jog make it longer than its extent, but not by much.
  EXPECT_GT(total_length(p.centerline), 0.98 * 0.1034);
  EXPECT_LT(total_length(p.centerline), 1.10 * 0.1034);
  expect_inside(p.outer, p.centerline, 1e-6);
}

TEST(SkeletonRealParts, TigeWithSliverTrianglesIsOneStraightRod) {
  RF_REAL_PART(p, "Cosserat/examples/python3/actuators/mesh/Tige.STL", 1e-3);
  ASSERT_EQ(p.centerline.branches.size(), 1u) << p.diagnostics;
  EXPECT_NEAR(total_length(p.centerline), 0.655, 0.01 * 0.655);  // 7 x 7 x 655 mm (SOURCES.md)
  for (const Vec3& q : p.centerline.branches[0].points) {
    EXPECT_NEAR(q.x(), 0.0035, 0.001);  // on the axis of the 7 x 7 section
    EXPECT_NEAR(q.y(), 0.0035, 0.001);
  }
  expect_inside(p.outer, p.centerline, 1e-6);
}

TEST(SkeletonRealParts, PneunetHasNoSpuriousSideBranches) {
  RF_REAL_PART(p, "SoftRobots/examples/tutorials/PneunetGripper/details/data/mesh/pneunetCut.stl", 1e-3);
  // Raw and remeshed, the skeleton has 17 side branches; pruned, one. (CGAL's flow orders its edge
  // collapses by object address; before its nodes came from the address-ordered arena, a chamber's branch
  // sometimes survived pruning and an end stopped at a chamber wall, depending on the heap's state.)
  ASSERT_EQ(p.centerline.branches.size(), 1u) << p.diagnostics;
  // x = -115 .. 0 mm (SOURCES.md): from the base face to within 3 mm of the far face (1.3 mm measured; the ray
  // along the end tangent leaves through the far end's ramp).
  double x_min = 0.0, x_max = -1.0;
  for (const Vec3& q : p.centerline.branches[0].points) {
    x_min = std::min(x_min, q.x());
    x_max = std::max(x_max, q.x());
  }
  EXPECT_NEAR(x_max, 0.0, 1e-4);
  EXPECT_NEAR(x_min, -0.115, 0.003);
  expect_inside(p.outer, p.centerline, 1e-6);
}

TEST(SkeletonRealParts, CarotidBifurcationIsAYAfterHoleFilling) {
  RF_REAL_PART(p, "BeamAdapter/examples/mesh/carotids.stl", 1e-3);
  EXPECT_EQ(p.centerline.branches.size(), 3u) << p.diagnostics;
  EXPECT_EQ(p.centerline.junctions.size(), 1u);
}

TEST(SkeletonRealParts, TentacleIsOneBranch) {
  RF_REAL_PART(p, "SoftRobots/examples/component/constraint/UnilateralPlaneConstraint/mesh/Tentacle.stl", 1e-3);
  EXPECT_EQ(p.centerline.branches.size(), 1u) << p.diagnostics;
  expect_inside(p.outer, p.centerline, 1e-6);
}

TEST(SkeletonRealParts, TrunkIsOneBranchAlongItsLength) {
  RF_REAL_PART(p, "SoftRobots/examples/tutorials/Trunk/mesh/trunk.stl", 1e-3);
  ASSERT_EQ(p.centerline.branches.size(), 1u) << p.diagnostics;
  EXPECT_NEAR(total_length(p.centerline), 0.195, 0.02 * 0.195);  // z = 0 .. 195 mm (SOURCES.md)
  expect_inside(p.outer, p.centerline, 1e-6);
}

TEST(SkeletonRealParts, SoftFingerWithThroughHolesWarnsOfLoops) {
  RF_REAL_PART(p, "SoftRobots/examples/tutorials/SoftFingerDesign/details/Data/finger.stl", 1.0);
  EXPECT_THAT(p.diagnostics, ContainsRegex("warning: part 'finger.stl': the skeleton has [0-9]+ loop"));
  EXPECT_FALSE(p.centerline.branches.empty());
  expect_inside(p.outer, p.centerline, 1e-6);
}

}  // namespace
}  // namespace rf::topology
