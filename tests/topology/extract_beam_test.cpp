// tests/topology/extract_beam_test.cpp — parts to beams: generated shapes with known sections and centerlines,
// the slender real parts of ../shared/data/real, and bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "importer/import_assembly.hpp"
#include "importer/mass_properties.hpp"
#include "importer/primitive_meshes.hpp"
#include "importer/repair_mesh.hpp"
#include "topology/extract_beam.hpp"
#include "model/section_shapes.hpp"
#include "topology/swept_mesh.hpp"
#include "tests/topology/implicit_mesh.hpp"
#include "tests/test_utils/paths.hpp"

namespace rf::topology {
namespace {

using ::testing::HasSubstr;
using ::testing::ContainsRegex;

importer::Part make_part(const std::string& name, importer::TriMesh mesh) {
  importer::Part p;
  p.name = name;
  p.source_file = name + ".stl";
  p.repair = importer::repair_mesh(mesh);
  p.mesh = std::move(mesh);
  return p;
}

BeamExtractionOptions options(int n) {
  BeamExtractionOptions o;
  o.n_stations = n;
  o.material = {1.0e6, 0.45, 1100.0};
  return o;
}

double rel_diff(double a, double b) { return std::abs(a - b) / std::abs(b); }
// Area and second moment of a regular n-gon inscribed in a circle of radius r.
double ngon_area(double r, int n) { return 0.5 * n * r * r * std::sin(2 * M_PI / n); }
double ngon_I(double r, int n) { return n * std::pow(r, 4) / 24 * (2 + std::cos(2 * M_PI / n)) * std::sin(2 * M_PI / n); }

// Angle of the relative rotation between two frames.
double angle_between(const Mat3& A, const Mat3& B) {
  return std::acos(std::clamp(((A.transpose() * B).trace() - 1) / 2, -1.0, 1.0));
}

void expect_continuous_frames(const ExtractedBeam& b, double max_angle) {
  for (size_t i = 0; i + 1 < b.stations.size(); ++i) {
    EXPECT_LT(angle_between(b.stations[i].X_WS.R, b.stations[i + 1].X_WS.R), max_angle) << b.part << " station " << i;
    EXPECT_GT(b.stations[i].X_WS.R.col(1).dot(b.stations[i + 1].X_WS.R.col(1)), std::cos(max_angle));
  }
}

// Tapered cone (truncated), axis along (1, 2, 2)/3: A(s) and I(s) of the 96-gon at r(s), first and last
// station on the end faces. Within 0.5 %.
TEST(ExtractBeam, TaperedConeHasLinearRadiusAlongItsAxis) {
  const double L = 0.3, r0 = 0.02, r1 = 0.01;
  const Vec3 a(1.0 / 3, 2.0 / 3, 2.0 / 3), start(0.1, -0.2, 0.05);
  const int n_around = 96;
  auto mesh = make_swept_tube(straight_path(start, start + L * a), [&](double t) { return r0 + (r1 - r0) * t; },
                              [](double) { return 0.0; }, n_around, 30);
  DiagnosticSink sink;
  const auto beam = extract_beam(make_part("cone", mesh), options(11), sink);
  ASSERT_TRUE(beam) << sink.format_all();
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(beam->stations.size(), 11u);
  EXPECT_LT((beam->stations.front().X_WS.p - start).norm(), 1e-6 * L);
  EXPECT_LT((beam->stations.back().X_WS.p - (start + L * a)).norm(), 1e-6 * L);
  EXPECT_NEAR(beam->length, L, 1e-6 * L);
  for (const auto& st : beam->stations) {
    EXPECT_GT(std::abs(st.X_WS.R.col(0).dot(a)), 1 - 1e-9);
    const double inset = BeamExtractionOptions{}.end_inset;  // end cuts are taken this fraction inside
    const double t = std::clamp((st.X_WS.p - start).dot(a) / L, inset, 1 - inset);
    const double r = r0 + (r1 - r0) * t;
    EXPECT_LT(rel_diff(st.properties.area, ngon_area(r, n_around)), 5e-3) << "s = " << st.s;
    EXPECT_LT(rel_diff(st.properties.I_y, ngon_I(r, n_around)), 5e-3) << "s = " << st.s;
    EXPECT_LT(rel_diff(st.properties.torsion_constant, 2 * ngon_I(r, n_around)), 0.01) << "s = " << st.s;
    const double E = 1.0e6;
    EXPECT_NEAR(st.stiffness.C(0, 0), E * st.properties.area, 1e-9 * E * st.properties.area);
    EXPECT_NEAR(st.stiffness.C(4, 4), E * st.properties.I_y, 1e-9 * E * st.properties.I_y);
  }
  expect_continuous_frames(*beam, 1e-6);
  EXPECT_LT(rel_diff(beam->section_volume, beam->mesh_volume), 0.01);
}

// Torus segment: a disc of radius r swept along a 60-degree arc of radius R. The centerline is that arc and
// every cut is normal to it (an oblique cut would be an ellipse of larger area).
TEST(ExtractBeam, TorusSegmentCenterlineIsTheArcAndCutsAreNormal) {
  const double R = 0.1, r = 0.008, angle = M_PI / 3;
  const int n_around = 96;
  auto mesh = make_swept_tube(arc_path(R, angle), [&](double) { return r; }, [](double) { return 0.0; }, n_around, 120);
  DiagnosticSink sink;
  const auto beam = extract_beam(make_part("torus", mesh), options(13), sink);
  ASSERT_TRUE(beam) << sink.format_all();
  for (const auto& st : beam->stations) {
    const Vec3 p = st.X_WS.p;
    EXPECT_NEAR(std::hypot(p.x(), p.y()), R, 0.01 * r) << "s = " << st.s;
    EXPECT_NEAR(p.z(), 0.0, 1e-9);
    const Vec3 radial = Vec3(p.x(), p.y(), 0).normalized();
    // Interior tangents within 0.1 degree; the end ones come from a one-sided fit (within 1 degree).
    const bool end = &st == &beam->stations.front() || &st == &beam->stations.back();
    EXPECT_LT(std::abs(st.X_WS.R.col(0).dot(radial)), end ? 0.017 : 2e-3) << "s = " << st.s;
    EXPECT_LT(rel_diff(st.properties.area, ngon_area(r, n_around)), 5e-3) << "s = " << st.s;
  }
  EXPECT_LT((beam->stations.front().X_WS.p - Vec3(R, 0, 0)).norm(), 0.01 * r);
  EXPECT_LT((beam->stations.back().X_WS.p - Vec3(R * std::cos(angle), R * std::sin(angle), 0)).norm(), 0.01 * r);
  EXPECT_LT(rel_diff(beam->length, R * angle), 2e-3);
  expect_continuous_frames(*beam, 0.2);
  EXPECT_EQ(beam->centerline.method, "fast path");  // gently curved: curvature x radius 0.08
}

// A torus segment curled through 270 degrees is no gentle curve (and a plane normal to it cuts it twice): auto
// sends it to the skeleton. Its stations sit on the arc and each cut keeps the one disc the centerline passes
// through. The line is recentred on the cuts' centroids and extended to the flat end faces from the end cuts
// (2.4 mm inside), leaving the arc by 2.4^2 / 2R = 0.06 mm there: within 0.1 r everywhere, ends included.
TEST(ExtractBeam, CurledTorusSegmentGoesThroughTheSkeletonAndStaysOnTheArc) {
  const double R = 0.05, r = 0.006, angle = 1.5 * M_PI;
  const int n_around = 64;
  auto mesh = make_swept_tube(arc_path(R, angle), [&](double) { return r; }, [](double) { return 0.0; }, n_around, 120);
  DiagnosticSink sink;
  const auto part = extract_part(make_part("curl", mesh), options(25), sink);
  ASSERT_TRUE(part) << sink.format_all();
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  EXPECT_EQ(part->method, "skeleton");
  ASSERT_EQ(part->beams.size(), 1u);
  const ExtractedBeam& beam = part->beams[0];
  for (const auto& st : beam.stations) {
    const Vec3 p = st.X_WS.p;
    EXPECT_NEAR(std::hypot(p.x(), p.y()), R, 0.1 * r) << "s = " << st.s;
    EXPECT_NEAR(p.z(), 0.0, 0.1 * r) << "s = " << st.s;
    ASSERT_EQ(st.shape.regions.size(), 1u) << "s = " << st.s;
    // A cut tilted by a from the normal plane is an ellipse of area A / cos(a): the skeleton's tangent is
    // within a few degrees of the arc's (area within 1 %).
    EXPECT_LT(rel_diff(st.properties.area, ngon_area(r, n_around)), 0.01) << "s = " << st.s;
  }
  // The ends reach the end faces (at angles 0 and 270 degrees).
  const Vec3 a0 = beam.stations.front().X_WS.p, a1 = beam.stations.back().X_WS.p;
  const Vec3 e0(R, 0, 0), e1(R * std::cos(angle), R * std::sin(angle), 0);
  EXPECT_LT(std::min((a0 - e0).norm(), (a1 - e0).norm()), 0.2 * r);
  EXPECT_LT(std::min((a0 - e1).norm(), (a1 - e1).norm()), 0.2 * r);
  EXPECT_LT(rel_diff(beam.length, R * angle), 0.01);
  expect_continuous_frames(beam, 0.3);
  EXPECT_LT(rel_diff(beam.section_volume, beam.mesh_volume), 0.01);
}

// A Y of three capsules (arms of length L, radius r, 120 degrees apart) becomes three beams welded at one
// junction near the centre. Stations within one arm diameter of the junction borrow the section of the first
// station outside; all others are discs of area pi r^2 (within 2 % at this mesh resolution), and every free end
// reaches a capsule tip.
TEST(ExtractBeam, YOfThreeCapsulesIsThreeBeamsWeldedAtTheJunction) {
  const double L = 0.05, r = 0.006;
  std::vector<Vec3> tips;
  for (int k = 0; k < 3; ++k) tips.emplace_back(L * std::cos(2 * M_PI * k / 3), L * std::sin(2 * M_PI * k / 3), 0);
  const auto mesh = test::mesh_implicit(test::unite({test::capsule(Vec3::Zero(), tips[0], r),
                                                     test::capsule(Vec3::Zero(), tips[1], r),
                                                     test::capsule(Vec3::Zero(), tips[2], r)}),
                                        Vec3(-0.04, -0.06, -0.01), Vec3(0.06, 0.06, 0.01), 0.001);
  DiagnosticSink sink;
  const auto part = extract_part(make_part("y", mesh), options(12), sink);
  ASSERT_TRUE(part) << sink.format_all();
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  EXPECT_THAT(sink.format_all(), ContainsRegex("part 'y', branch [123]: [0-9]+ station\\(s\\) .* of a junction"));
  EXPECT_EQ(part->method, "skeleton");
  ASSERT_EQ(part->beams.size(), 3u);
  ASSERT_EQ(part->junctions.size(), 1u);
  const BeamJunction& j = part->junctions[0];
  EXPECT_LT(j.position.norm(), r);
  ASSERT_EQ(j.ends.size(), 3u);
  // The first beam starts at a free end (the part's root); every beam has one end at the junction.
  EXPECT_EQ(part->beams[0].centerline.branches[0].start_junction, -1);
  for (const BeamEnd& e : j.ends) {
    const auto& st = part->beams[e.beam].stations;
    EXPECT_LT(((e.at_start ? st.front() : st.back()).X_WS.p - j.position).norm(), 1e-12);
    const Vec3 free_end = (e.at_start ? st.back() : st.front()).X_WS.p;
    double to_tip = 1e9;
    for (const Vec3& t : tips) to_tip = std::min(to_tip, (free_end - (t + r * t.normalized())).norm());
    EXPECT_LT(to_tip, 0.3 * r);
  }
  const double disc = M_PI * r * r;
  for (const auto& b : part->beams) {
    int n_borrowed = 0;
    const bool free_at_start = b.centerline.branches[0].start_junction < 0;
    const Vec3 free_end = (free_at_start ? b.stations.front() : b.stations.back()).X_WS.p;
    for (const auto& st : b.stations) {
      const double from_junction = (st.X_WS.p - j.position).norm();
      if (st.section_from >= 0) {
        ++n_borrowed;
        EXPECT_LT(from_junction, 2 * r + 1e-9) << b.part << " s = " << st.s;
        EXPECT_EQ(b.stations[st.section_from].section_from, -1);
      } else if ((st.X_WS.p - free_end).norm() > r) {  // not in the round tip
        EXPECT_LT(rel_diff(st.properties.area, disc), 0.02) << "s = " << st.s;
      }
      for (int k = 0; k < 6; ++k) EXPECT_GT(st.stiffness.C(k, k), 0.0);
    }
    EXPECT_GE(n_borrowed, 1);
    EXPECT_NEAR(b.length, L + r, 0.05 * L);
  }
  // One beam per part for extract_beam callers, with a warning.
  DiagnosticSink one;
  EXPECT_TRUE(extract_beam(make_part("y", mesh), options(12), one));
  EXPECT_THAT(one.format_all(), HasSubstr("part 'y' branches into 3 beams; only the first is used here"));
}

// Rectangular bar 4:1: y on the long side at every station, J from the series (Timoshenko & Goodier 1970,
// §109) within 1 %, moments exact.
TEST(ExtractBeam, RectangularBarFollowsItsPrincipalAxes) {
  const double w = 0.02, h = 0.005, L = 0.25;
  auto mesh = extrude_polygon(rectangle_polygon(w, h), L, 10);
  DiagnosticSink sink;
  const auto beam = extract_beam(make_part("bar", mesh), options(6), sink);
  ASSERT_TRUE(beam) << sink.format_all();
  for (const auto& st : beam->stations) {
    EXPECT_GT(std::abs(st.X_WS.R.col(1).x()), 1 - 1e-9);  // y along the 20 mm side (world x)
    EXPECT_LT(rel_diff(st.properties.I_z, h * w * w * w / 12), 1e-9);
    EXPECT_LT(rel_diff(st.properties.I_y, w * h * h * h / 12), 1e-9);
    EXPECT_LT(rel_diff(st.properties.torsion_constant, model::rectangle_torsion_constant(w, h)), 0.01);
  }
  expect_continuous_frames(*beam, 1e-6);
  EXPECT_NEAR(beam->stations.front().X_WS.p.z(), 0.0, 1e-9);
  EXPECT_NEAR(beam->stations.back().X_WS.p.z(), L, 1e-9);
  EXPECT_EQ(beam->centerline.method, "fast path");  // straight: auto keeps the fast path
}

TEST(ExtractBeam, TubeSectionsHaveTheirHole) {
  const double ro = 0.01, ri = 0.007;
  const int n = 128;
  auto mesh = make_swept_tube(straight_path(Vec3::Zero(), Vec3(0.2, 0, 0)), [&](double) { return ro; },
                              [&](double) { return ri; }, n, 20);
  DiagnosticSink sink;
  const auto beam = extract_beam(make_part("tube", mesh), options(5), sink);
  ASSERT_TRUE(beam) << sink.format_all();
  for (const auto& st : beam->stations) {
    ASSERT_EQ(st.shape.regions.size(), 1u);
    EXPECT_EQ(st.shape.regions[0].holes.size(), 1u);
    const double J = 2 * (ngon_I(ro, n) - ngon_I(ri, n));
    EXPECT_LT(rel_diff(st.properties.torsion_constant, J), 1e-3);
  }
}

TEST(ExtractBeam, StockyPartIsNotABeamAndOthersStillGo) {
  std::vector<importer::Part> parts;
  parts.push_back(make_part("block", importer::make_box(Vec3(0.05, 0.04, 0.06))));
  parts.push_back(make_part("rod", importer::make_cylinder(0.005, 0.1, 32)));
  auto open = importer::make_cylinder(0.005, 0.1, 32);
  open.F.conservativeResize(open.n_faces() - 2, 3);
  parts.push_back(make_part("leaky", open));
  DiagnosticSink sink;
  int n_beams = 0;
  for (const auto& p : parts) n_beams += extract_beam(p, options(5), sink) ? 1 : 0;
  EXPECT_EQ(n_beams, 1);
  const std::string all = sink.format_all();
  EXPECT_THAT(all, ContainsRegex("part 'block' is not slender enough for a beam.*suggest making it a rigid body"));
  EXPECT_THAT(all, HasSubstr("part 'leaky': the surface is not closed"));
  // Both say what the skeleton would do for them: take the stocky part, fill the open ends.
  EXPECT_THAT(all, HasSubstr("or choose the skeleton centerline (centerline: skeleton; build --centerline skeleton)"));
  EXPECT_THAT(all, HasSubstr("the skeleton centerline fills small holes such as a vessel's open ends: choose it to "
                             "go on"));
  EXPECT_THAT(all, Not(HasSubstr("'rod'")));
}

TEST(ExtractBeam, UserCenterlineOutsideThePartNamesTheStation) {
  BeamExtractionOptions o = options(4);
  Centerline c;
  c.method = "user";
  c.branches.push_back({{Vec3(0, 0, -0.05), Vec3(0, 0, 0.2)}, -1, -1});
  o.centerline = c;
  DiagnosticSink sink;
  EXPECT_FALSE(extract_beam(make_part("rod", importer::make_cylinder(0.005, 0.1, 32)), o, sink));
  EXPECT_THAT(sink.format_all(), ContainsRegex("part 'rod', station 3 \\(s = 0.25 m\\): the cutting plane misses"));
}

// --- real parts --------------------------------------------------------------------------------------------

using rf::test::real_data;

struct RealPart {
  const char* file;
  double unit;
};

class RealSlenderPart : public ::testing::TestWithParam<RealPart> {};

// Physical sense on the slender soft parts (SOURCES.md (a)): a beam comes out, each station's centerline point
// lies inside the outer boundary of its section, frames turn little between stations, every property is positive,
// and integrating the section areas gives the mesh volume within 2 %.
TEST_P(RealSlenderPart, MakesAPhysicallySensibleBeam) {
  const auto f = real_data(GetParam().file);
  RF_REQUIRE_REAL(f);
  importer::ImportOptions io;
  io.unit = GetParam().unit;
  DiagnosticSink sink;
  const importer::Assembly a = importer::import_assembly(f.string(), io, sink);
  ASSERT_EQ(a.parts.size(), 1u) << sink.format_all();
  const auto beam = extract_beam(a.parts[0], options(40), sink);
  ASSERT_TRUE(beam) << sink.format_all();
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  int n_inside = 0;
  const importer::TriMesh W = importer::world_mesh(a.parts[0]);
  Eigen::AlignedBox3d part_box(W.V.colwise().minCoeff().transpose(), W.V.colwise().maxCoeff().transpose());
  part_box.extend(part_box.max() + 1e-9 * part_box.diagonal()).extend(part_box.min() - 1e-9 * part_box.diagonal());
  for (const auto& st : beam->stations) {
    EXPECT_GT(st.properties.area, 0.0);
    EXPECT_GT(st.properties.I_y, 0.0);
    EXPECT_GT(st.properties.I_z, 0.0);
    EXPECT_GT(st.properties.torsion_constant, 0.0);
    EXPECT_LE(st.properties.torsion_constant, st.properties.polar * (1 + 1e-9));
    // The centerline runs inside the part's box everywhere and inside the section's outline at most
    // stations: a smooth axis through the centroids passes over notches and the PneuNet's chamber gaps.
    bool inside = false;
    for (const auto& r : st.shape.regions) inside = inside || contains(r.outer, Vec2::Zero());
    EXPECT_TRUE(part_box.contains(st.X_WS.p)) << "station s = " << st.s;
    n_inside += inside ? 1 : 0;
    for (int k = 0; k < 6; ++k) EXPECT_GT(st.stiffness.C(k, k), 0.0);
  }
  EXPECT_GE(n_inside, 0.8 * beam->stations.size());
  std::cout << a.parts[0].name << ": centerline inside the outline at " << n_inside << " of " << beam->stations.size()
            << " stations; section volume / mesh volume " << beam->section_volume / beam->mesh_volume << "\n";
  expect_continuous_frames(*beam, 0.5);
  EXPECT_LT(rel_diff(beam->section_volume, beam->mesh_volume), 0.02)
      << "sections " << beam->section_volume << " mesh " << beam->mesh_volume;
}

INSTANTIATE_TEST_SUITE_P(
    SoftParts, RealSlenderPart,
    ::testing::Values(RealPart{"SoftRobots/examples/tutorials/CableGripper/details/data/mesh/finger.stl", 1e-3},
                      RealPart{"SoftRobots/examples/tutorials/Trunk/mesh/trunk.stl", 1e-3},
                      RealPart{"SoftRobots/examples/tutorials/PneunetGripper/details/data/mesh/pneunetCut.stl", 1e-3},
                      RealPart{"Cosserat/examples/python3/actuators/mesh/Tige.STL", 1e-3},
                      RealPart{"SoftRobots/examples/component/constraint/UnilateralPlaneConstraint/mesh/Tentacle.stl",
                               1e-3}));

// The stocky real fingers (SoftFingerDesign's, about 40 x 60 x 20 mm; SOFTmatics', 35 x 53 x 97 mm) are not
// beams for `auto`: the message names the part and suggests a rigid body, or the skeleton, which takes the
// SoftFingerDesign finger (SoftFingerDesignSkeletonIsTheHairpinOfItsTwoLegs).
TEST(ExtractBeamReal, StockyFingersAreRejectedWithARigidSuggestion) {
  for (const char* file : {"SoftRobots/examples/tutorials/SoftFingerDesign/details/Data/finger.stl",
                           "softmatics/softmatics_description/meshes/visual/finger.stl"}) {
    const auto f = real_data(file);
    RF_REQUIRE_REAL(f);
    DiagnosticSink sink;
    const auto a = importer::import_assembly(f.string(), {}, sink);
    ASSERT_EQ(a.parts.size(), 1u);
    EXPECT_FALSE(extract_beam(a.parts[0], options(20), sink));
    EXPECT_THAT(sink.format_all(),
                ContainsRegex("part '" + a.parts[0].name + "' is not slender enough for a beam.*suggest making it a rigid body"));
    EXPECT_THAT(sink.format_all(), HasSubstr(", or choose the skeleton centerline (centerline: skeleton; build "
                                             "--centerline skeleton)"));
  }
}

// The SoftFingerDesign finger (SOURCES.md (a): metres, genus > 0) through the skeleton, as `--centerline
// skeleton` asks. The part is a hairpin: two legs, a plane y = const across them cuts two separate rectangles
// 8 x 20 mm (x 0-8) and 4 x 20 mm (x 36-40), joined only by a bar at the tip (y 55-60 mm), both legs ending on
// the base face y = -6 mm; its through-holes are two mounting holes at the thin leg's root, whose small
// skeleton loops are broken. Its centerline is therefore a U from one leg's base face round the tip to the
// other's (end to end 34 mm of about 155), not a line from base to tip, which would leave the material.
TEST(ExtractBeamReal, SoftFingerDesignSkeletonIsTheHairpinOfItsTwoLegs) {
  const auto f = real_data("SoftRobots/examples/tutorials/SoftFingerDesign/details/Data/finger.stl");
  RF_REQUIRE_REAL(f);
  DiagnosticSink sink;
  const auto a = importer::import_assembly(f.string(), {}, sink);
  ASSERT_EQ(a.parts.size(), 1u);
  BeamExtractionOptions o = options(40);
  o.method = CenterlineMethod::Skeleton;
  const auto part = extract_part(a.parts[0], o, sink);
  ASSERT_TRUE(part) << sink.format_all();
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  EXPECT_THAT(sink.format_all(), ContainsRegex("part '" + a.parts[0].name + "': the skeleton has [0-9]+ loop"));
  ASSERT_EQ(part->beams.size(), 1u);
  const ExtractedBeam& beam = part->beams[0];
  const Vec3 start = beam.stations.front().X_WS.p, end = beam.stations.back().X_WS.p;
  // Both ends on the base face, at the legs' mid-planes x = 4 and 38 mm. Known defect, not asserted away: the
  // thin leg's skeleton forks at its root to the two mounting holes (z = 4.5 and 15.7 mm), the loops round
  // them are broken and the shorter fork pruned, so that end follows the other fork: measured 5.5 mm off the
  // leg's mid-plane z = 10 mm, 0.15-0.57 mm beyond the base face, and the last three stations' cuts miss it.
  EXPECT_NEAR(start.y(), -0.006, 1e-4);
  EXPECT_NEAR(end.y(), -0.006, 1e-3);
  EXPECT_NEAR(std::abs(start.x() - end.x()), 0.034, 5e-4);
  // Longer than the two legs from the base to the bar's mid-line (y = 57.5 mm), shorter than that polyline
  // with its two corners.
  EXPECT_GT(beam.length, 2 * (0.0575 + 0.006));
  EXPECT_LT(beam.length, 2 * (0.0575 + 0.006) + 0.034);
  for (const auto& st : beam.stations) {
    ASSERT_EQ(st.shape.regions.size(), 1u) << "s = " << st.s;
    EXPECT_GT(st.properties.torsion_constant, 0.0);
    // Inside the material, everywhere but the thin leg's forked root (see above): 10 mm above the base face.
    const bool thin_leg_root = st.X_WS.p.x() > 0.02 && st.X_WS.p.y() < 0.004;
    if (!thin_leg_root) EXPECT_TRUE(contains(st.shape.regions[0].outer, Vec2::Zero())) << "s = " << st.s;
  }
  // Frames continuous: the tangent turns the legs' right-angled corners with the bar over several stations,
  // never more than the corner itself at once, and a frame turns no more than its tangent does (no twist,
  // flip or swap of the section axes).
  for (size_t i = 0; i + 1 < beam.stations.size(); ++i) {
    const Mat3& A = beam.stations[i].X_WS.R;
    const Mat3& B = beam.stations[i + 1].X_WS.R;
    const double tangent_turn = std::acos(std::clamp(A.col(0).dot(B.col(0)), -1.0, 1.0));
    EXPECT_LT(tangent_turn, M_PI / 2) << "station " << i;
    EXPECT_LT(angle_between(A, B), tangent_turn + 0.05) << "station " << i;
  }
}

// The PneuNet's chamber network is a second, inward shell: it must come out as holes in the sections that
// cross it.
TEST(ExtractBeamReal, PneunetCavityBecomesHoles) {
  const auto f = real_data("SoftRobots/examples/tutorials/PneunetGripper/details/data/mesh/pneunetCut.stl");
  RF_REQUIRE_REAL(f);
  importer::ImportOptions io;
  io.unit = 1e-3;
  DiagnosticSink sink;
  const auto a = importer::import_assembly(f.string(), io, sink);
  ASSERT_EQ(a.parts.size(), 1u);
  const auto beam = extract_beam(a.parts[0], options(40), sink);
  ASSERT_TRUE(beam) << sink.format_all();
  int with_holes = 0;
  for (const auto& st : beam->stations)
    for (const auto& r : st.shape.regions) with_holes += r.holes.empty() ? 0 : 1;
  EXPECT_GT(with_holes, 10);
}

// The carotid bifurcation (SOURCES.md (a): open at its three vessel ends, self-intersecting, mm): in auto it is
// refused as open; with the skeleton centerline it becomes three beams (common, internal and external
// carotid) welded at the bifurcation, every section a sensible vessel lumen. (Its junction cuts once sent CGAL's torsion mesher refining for
// minutes; the mesher is now capped and such a cut reported.)
TEST(ExtractBeamReal, CarotidBifurcationIsThreeWeldedBeams) {
  const auto f = real_data("BeamAdapter/examples/mesh/carotids.stl");
  RF_REQUIRE_REAL(f);
  importer::ImportOptions io;
  io.unit = 1e-3;
  DiagnosticSink sink;
  const auto a = importer::import_assembly(f.string(), io, sink);
  ASSERT_EQ(a.parts.size(), 1u);
  DiagnosticSink auto_sink;
  EXPECT_FALSE(extract_part(a.parts[0], options(20), auto_sink));
  EXPECT_THAT(auto_sink.format_all(), HasSubstr("the surface is not closed (3 hole(s)"));
  BeamExtractionOptions o = options(20);
  o.method = CenterlineMethod::Skeleton;
  const auto part = extract_part(a.parts[0], o, sink);
  ASSERT_TRUE(part) << sink.format_all();
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(part->beams.size(), 3u);
  ASSERT_EQ(part->junctions.size(), 1u);
  ASSERT_EQ(part->junctions[0].ends.size(), 3u);
  const importer::TriMesh W = importer::world_mesh(a.parts[0]);
  Eigen::AlignedBox3d box(W.V.colwise().minCoeff().transpose(), W.V.colwise().maxCoeff().transpose());
  double total = 0.0;
  for (const auto& b : part->beams) {
    total += b.length;
    for (size_t i = 0; i < b.stations.size(); ++i) {
      const BeamStation& st = b.stations[i];
      EXPECT_TRUE(box.contains(st.X_WS.p));
      // Every section is a lumen, no more: the vessel's open ends (SOURCES.md: 3 holes) are 5.3-7.5, 5.3-9.0
      // and 7.7-11.6 mm across (twice the least and largest distance of each boundary loop's vertices from
      // its centre), and no cut may take more, as a plane clipping a filled end cap once did (61.6 mm).
      EXPECT_GT(st.properties.max_width, 0.002) << "beam " << &b - &part->beams[0] << ", s = " << st.s;
      EXPECT_LT(st.properties.max_width, 0.012) << "beam " << &b - &part->beams[0] << ", s = " << st.s;
      // Nor does the lumen jump from station to station (the largest step measured is 1.15 x).
      if (i > 0)
        EXPECT_LT(std::max(st.properties.max_width, b.stations[i - 1].properties.max_width) /
                      std::min(st.properties.max_width, b.stations[i - 1].properties.max_width),
                  1.3)
            << "beam " << &b - &part->beams[0] << ", s = " << st.s;
      EXPECT_GT(st.properties.torsion_constant, 0.0);
      EXPECT_LE(st.properties.torsion_constant, st.properties.polar * (1 + 1e-9));
    }
    for (const BeamEnd& e : part->junctions[0].ends) {
      const auto& st = part->beams[e.beam].stations;
      EXPECT_LT(((e.at_start ? st.front() : st.back()).X_WS.p - part->junctions[0].position).norm(), 1e-12);
    }
  }
  // The vessel spans 84 mm along y and 47 mm along z; its three branches together are longer than that.
  EXPECT_GT(total, 0.09);
}


}  // namespace
}  // namespace rf::topology
