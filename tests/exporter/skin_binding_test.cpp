// tests/exporter/skin_binding_test.cpp — binding a soft part's mesh to a real (curved) beam: every vertex in its
// section plane, continuous across element ends, end caps rigid with the end section, and blended into the
// rigid body a joint connects at the beam's end, so that no tear opens at the joint.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include "exporter/skin.hpp"
#include "solver/lie/se3.hpp"
#include "model/compile_model.hpp"
#include "model/spec.hpp"
#include "topology/swept_mesh.hpp"
#include "tests/test_utils/compile_yaml.hpp"
#include "tests/test_utils/process.hpp"
#include "tests/test_utils/skin_checks.hpp"

namespace fs = std::filesystem;
using namespace rf;
using exporter::SkinPart;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kArcRadius = 0.3, kTubeRadius = 0.03;

// A quarter-circle finger (8 elements) clamped at its start, with a rigid tip joined by a revolute joint at
// its end (pivot (0, 0.3, 0), axis z).
constexpr char kFinger[] = R"(beams:
  - name: finger
    start: [0.3, 0, 0]
    arc: {center: [0, 0, 0], axis: [0, 0, 1], angle: 1.5707963267948966}
    elements: 8
    section: {EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 1.0, EI2: 1.0, EI3: 1.0}
rigid_bodies:
  - {name: tip, mass: 0.1, inertia: [1.0e-4, 1.0e-4, 1.0e-4], position: [-0.05, 0.3, 0]}
joints:
  - {name: knuckle, type: revolute, a: finger.end, b: tip, position: [0, 0.3, 0], axis: [0, 0, 1]}
supports:
  - {point: finger.start, type: clamp}
)";

using test::compile;

// The finger's soft part: a round tube swept along the same quarter circle, with flat end caps.
SkinPart bind_finger(const solver::Model& m, const exporter::BeamBindOptions& options = {}) {
  const importer::TriMesh t = topology::make_swept_tube(topology::arc_path(kArcRadius, kPi / 2),
                                                        [](double) { return kTubeRadius; }, [](double) { return 0.0; },
                                                        24, 45);  // rings that fall between the nodes
  std::vector<Vec3> V(t.n_vertices());
  for (int v = 0; v < t.n_vertices(); ++v) V[v] = t.V.row(v).transpose();
  std::vector<std::array<std::uint32_t, 3>> F(t.n_faces());
  for (int f = 0; f < t.n_faces(); ++f)
    for (int k = 0; k < 3; ++k) F[f][k] = static_cast<std::uint32_t>(t.F(f, k));
  return exporter::bind_beam_part(m, 0, "finger", V, F, options);
}

using test::place;

// Node poses with the tip turned by `angle` about the joint axis, the finger untouched.
std::vector<SE3> tip_turned(const solver::Model& m, double angle) {
  SE3 G;
  G.R = Eigen::AngleAxisd(angle, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 pivot(0, kArcRadius, 0);
  G.p = pivot - G.R * pivot;
  std::vector<SE3> X = m.node_X0;
  X[m.body_node[0]] = G * X[m.body_node[0]];
  return X;
}

}  // namespace

TEST(SkinBinding, FindsTheBodyJoinedAtTheBeamsEnd) {
  const solver::Model m = compile(kFinger);
  const exporter::BeamJunctions j = exporter::beam_junctions(m, 0);
  EXPECT_EQ(j.start_partner, -1);  // clamped to the ground: nothing to blend with
  EXPECT_EQ(j.end_partner, m.body_node[0]);
  EXPECT_EQ(j.end_node, m.elem_node_b[m.beam_elem_adr[0] + m.beam_elem_num[0] - 1]);
}

// Each vertex in the section plane that contains it, on the curved beam; end caps beyond the end faces.
TEST(SkinBinding, EveryVertexIsInItsSectionPlaneOrOnAnEndCap) {
  const solver::Model m = compile(kFinger);
  const SkinPart p = bind_finger(m);
  const int first = m.beam_elem_adr[0], last = first + m.beam_elem_num[0] - 1;
  int n_caps = 0;
  for (std::size_t i = 0; i < p.X_ref.size(); ++i) {
    // The tube's ring centre is the centreline point at that angle: the vertex is at distance kTubeRadius
    // from it in the section plane, on a cap at most kTubeRadius from the end point.
    const double r = p.v_local[i].tail<2>().norm();
    if (std::abs(p.v_local[i].x()) > 1e-12) {
      ADD_FAILURE() << "vertex " << i << " off its section plane by " << p.v_local[i].x();
      continue;
    }
    const bool on_cap = (p.v_target[i] == first && p.v_s[i] == 0.0) || (p.v_target[i] == last && p.v_s[i] == 1.0);
    if (r < kTubeRadius * (1 - 1e-9)) {
      EXPECT_TRUE(on_cap) << "vertex " << i << " inside the tube but not on an end cap";
      ++n_caps;
    } else {
      EXPECT_NEAR(r, kTubeRadius, 1e-9) << i;
    }
  }
  EXPECT_GT(n_caps, 0);
}

// The section frame at the end of element e is the one at the start of e + 1 in any deformed state, so
// the surface is continuous across element ends.
TEST(SkinBinding, SectionFramesMeetAtElementEndsInAnyState) {
  const solver::Model m = compile(kFinger);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<SE3> X = m.node_X0;
  for (auto& x : X) {
    Vec6 xi;
    for (int k = 0; k < 6; ++k) xi(k) = 0.3 * unit(rng);
    x = x * lie::exp_se3(xi);
  }
  exporter::ElementFrames ef;
  exporter::compute_element_frames(m, X, ef);
  for (int e = m.beam_elem_adr[0]; e + 1 < m.beam_elem_adr[0] + m.beam_elem_num[0]; ++e) {
    const SE3 a = exporter::section_frame(ef, e, 1.0), b = exporter::section_frame(ef, e + 1, 0.0);
    EXPECT_LT((a.R - b.R).cwiseAbs().maxCoeff(), 1e-13) << e;
    EXPECT_LT((a.p - b.p).cwiseAbs().maxCoeff(), 1e-13) << e;
  }
}

TEST(SkinBinding, UnloadedAndRigidMotionsOfTheBlendedPart) {
  const solver::Model m = compile(kFinger);
  const SkinPart p = bind_finger(m);
  ASSERT_FALSE(p.v_blend_node.empty());
  EXPECT_EQ(place(m, p, m.node_X0), p.X_ref);  // bit for bit
  test::expect_rigid_motion_moves_every_vertex(m, p, 1e-13);
}

// Turning the tip about its joint: the soft part's end face (and end cap) moves with the tip, so it stays
// on the rigid part it touches; beyond the blend length (the tube radius) nothing moves; in between, the
// weight falls smoothly with arc length (no jump between neighbouring vertices).
TEST(SkinBinding, BlendsIntoTheJoinedBodyWithoutATear) {
  const solver::Model m = compile(kFinger);
  const SkinPart p = bind_finger(m);
  const double angle = 0.6;
  const std::vector<SE3> X = tip_turned(m, angle);
  const SE3 G = X[m.body_node[0]] * m.node_X0[m.body_node[0]].inverse();
  const std::vector<Vec3> x = place(m, p, X);
  const int last = m.beam_elem_adr[0] + m.beam_elem_num[0] - 1;
  int n_end = 0, n_free = 0, n_between = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const bool end_face = p.v_target[i] == last && p.v_s[i] == 1.0;
    const double w = p.v_blend_node[i] >= 0 ? p.v_blend_w[i] : 0.0;
    if (end_face) {
      EXPECT_EQ(w, 1.0) << i;
      EXPECT_LT((x[i] - G.act(p.X_ref[i])).norm(), 1e-13) << i;
      ++n_end;
    } else if (w == 0.0) {
      EXPECT_EQ(x[i], p.X_ref[i]) << i;
      ++n_free;
    } else {
      EXPECT_LT((x[i] - ((1 - w) * p.X_ref[i] + w * G.act(p.X_ref[i]))).norm(), 1e-13) << i;
      ++n_between;
    }
  }
  EXPECT_GT(n_end, 24);
  EXPECT_GT(n_between, 24);  // the blend zone holds at least one ring
  EXPECT_GT(n_free, n_between);
  // Smooth: along every mesh edge the weight changes by at most the rings' spacing over the blend length
  // times the smoothstep's largest slope 1.5 (ring spacing (pi/2) 0.3 / 45 = 0.0105 m, blend length 0.03 m).
  const double max_jump = 1.5 * (kPi / 2 * kArcRadius / 45) / kTubeRadius * (1 + 1e-9);
  for (const auto& t : p.F)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      auto weight = [&](std::uint32_t v) { return p.v_blend_node[v] >= 0 ? p.v_blend_w[v] : 0.0; };
      const bool cap_edge = (p.v_target[a] == last && p.v_s[a] == 1.0) && (p.v_target[b] == last && p.v_s[b] == 1.0);
      if (!cap_edge) EXPECT_LE(std::abs(weight(a) - weight(b)), max_jump) << a << " " << b;
    }
}

TEST(SkinBinding, BlendingCanBeTurnedOff) {
  const solver::Model m = compile(kFinger);
  exporter::BeamBindOptions o;
  o.blend = false;
  const SkinPart p = bind_finger(m, o);
  EXPECT_TRUE(p.v_blend_node.empty());
  EXPECT_EQ(place(m, p, tip_turned(m, 0.6)), p.X_ref);  // the tip turns, the finger does not
}

TEST(SkinBinding, BlendingIsStoredWithTheSkin) {
  const solver::Model m = compile(kFinger);
  exporter::Skin skin;
  skin.parts.push_back(bind_finger(m));
  const fs::path d = test::fresh_temp_dir("rodforge_skin_binding_test", "save_load");
  exporter::save_skin(d / "skin.rfskin", skin);
  const exporter::Skin back = exporter::load_skin(d / "skin.rfskin");
  ASSERT_EQ(back.parts.size(), 1u);
  EXPECT_EQ(back.parts[0].v_blend_node, skin.parts[0].v_blend_node);
  EXPECT_EQ(back.parts[0].v_blend_w, skin.parts[0].v_blend_w);
  EXPECT_EQ(back.parts[0].v_blend_local, skin.parts[0].v_blend_local);
  const std::vector<SE3> X = tip_turned(m, 0.4);
  EXPECT_EQ(place(m, back.parts[0], X), place(m, skin.parts[0], X));
  fs::remove_all(d);
}

// A beam end on a joint to the ground: a flexible revolute at the root of a straight tube (axis z through the
// origin). Turning the whole beam by G about that axis, a vertex with blend weight w goes to
//     x = (1 - w) G x_ref + w x_ref,   w = smoothstep(1 - d / r)   (d: distance from the root face, r: the
// tube radius): the root face and cap stay on the static ground, vertices beyond d = r turn with the beam,
// and the weight changes smoothly along every edge (no tear). A joint that prescribes a motion carries the
// end away from the ground: no blending there.
constexpr char kRootHinge[] = R"(beams:
  - {name: arm, start: [0, 0, 0], end: [0.3, 0, 0], elements: 6, section: {EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 1.0, EI2: 1.0, EI3: 1.0}}
joints:
  - {name: hinge, type: revolute, a: ground, b: arm.start, position: [0, 0, 0], axis: [0, 0, 1], stiffness: 2.0}
)";

TEST(SkinBinding, BlendsIntoTheGroundAtAJointToTheGround) {
  const solver::Model m = compile(kRootHinge);
  const exporter::BeamJunctions j = exporter::beam_junctions(m, 0);
  EXPECT_EQ(j.start_partner, exporter::kBlendGround);
  EXPECT_EQ(j.end_partner, -1);
  constexpr int kRings = 60;  // ring spacing 0.3 / 60 = 5 mm, a quarter of the blend length
  const importer::TriMesh t = topology::make_swept_tube(topology::straight_path(Vec3::Zero(), Vec3(0.3, 0, 0)),
                                                        [](double) { return kTubeRadius; },
                                                        [](double) { return 0.0; }, 24, kRings);
  std::vector<Vec3> V(t.n_vertices());
  for (int v = 0; v < t.n_vertices(); ++v) V[v] = t.V.row(v).transpose();
  std::vector<std::array<std::uint32_t, 3>> F(t.n_faces());
  for (int f = 0; f < t.n_faces(); ++f)
    for (int k = 0; k < 3; ++k) F[f][k] = static_cast<std::uint32_t>(t.F(f, k));
  const SkinPart p = exporter::bind_beam_part(m, 0, "arm", V, F);
  ASSERT_FALSE(p.v_blend_node.empty());
  EXPECT_EQ(place(m, p, m.node_X0), p.X_ref);  // bit for bit at rest
  const SE3 G{Eigen::AngleAxisd(0.8, Vec3::UnitZ()).toRotationMatrix(), Vec3::Zero()};
  std::vector<SE3> X = m.node_X0;
  for (auto& x : X) x = G * x;
  const std::vector<Vec3> x = place(m, p, X);
  auto weight = [&](std::size_t v) { return p.v_blend_node[v] == exporter::kBlendGround ? p.v_blend_w[v] : 0.0; };
  int n_root = 0, n_free = 0, n_between = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = p.X_ref[i].x();  // the root face is x = 0
    const double s = std::clamp(1.0 - d / kTubeRadius, 0.0, 1.0), w = s * s * (3.0 - 2.0 * s);
    EXPECT_NEAR(weight(i), w, 1e-12) << i;
    EXPECT_LT((x[i] - ((1 - w) * G.act(p.X_ref[i]) + w * p.X_ref[i])).norm(), 1e-13) << i;
    if (d == 0.0) {
      EXPECT_EQ(x[i], p.X_ref[i]) << i;  // on the ground, exactly
      ++n_root;
    } else if (w == 0.0) {
      ++n_free;
    } else {
      ++n_between;
    }
  }
  EXPECT_GT(n_root, 24);     // the root ring and cap
  EXPECT_GE(n_between, 3 * 24);  // three rings inside the blend length
  EXPECT_GT(n_free, n_between);
  // No tear: along every edge the weight changes by at most the ring spacing over the blend length times the
  // smoothstep's largest slope 1.5.
  const double max_jump = 1.5 * (0.3 / kRings) / kTubeRadius * (1 + 1e-9);
  for (const auto& f : p.F)
    for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(weight(f[k]) - weight(f[(k + 1) % 3])), max_jump);

  // Stored with the skin (version 3) and placed the same after reading it back.
  const fs::path dir = test::fresh_temp_dir("rodforge_skin_binding_test", "ground_blend");
  exporter::save_skin(dir / "skin.rfskin", exporter::Skin{{p}});
  EXPECT_EQ(place(m, exporter::load_skin(dir / "skin.rfskin").parts.at(0), X), x);
  fs::remove_all(dir);

  // Prescribed motion on that joint: the end is carried away, nothing blends into the ground.
  std::string driven = kRootHinge;
  driven.replace(driven.find("stiffness: 2.0}"), 15, "motion: {type: smooth, start: 0, end: 1, to: 0.5}}");
  const solver::Model md = compile(driven + "analysis: {type: dynamic, duration: 1, step: 0.01}\n");
  EXPECT_EQ(exporter::beam_junctions(md, 0).start_partner, -1);
}
