// tests/model/write_spec_test.cpp — the model file writer: every sample and benchmark model, and a hand-built
// Spec with every field and form, read back equal (read(write(s)) == s), written again to the same text, and
// compiled to the same solver Model; the number formatter reads back exactly.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <unistd.h>

#include "common/format_number.hpp"
#include "model/compare_spec.hpp"
#include "model/compile_model.hpp"
#include "model/write_spec.hpp"
#include "solver/static_solver.hpp"
#include "model/analysis_options.hpp"
#include "tests/test_utils/paths.hpp"

using namespace rf;
namespace fs = std::filesystem;

namespace {

// ---------------------------------------------------------------------------------------------
// Helpers

model::Spec read_text(const std::string& yaml, const std::string& name) {
  DiagnosticSink sink;
  model::Spec spec = model::read_spec_from_string(yaml, name, sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all() << "\n--- text:\n" << yaml;
  return spec;
}

// Every model file of the samples: benchmarks, dynamics and the GRM variants, found at run time.
std::vector<fs::path> sample_models() {
  std::vector<fs::path> files;
  const fs::path root = rf::test::source_path("samples");
  for (const char* dir : {"benchmarks", "dynamics", "grm", "controllers"})
    for (const auto& e : fs::directory_iterator(root / dir)) {
      const fs::path& p = e.path();
      if (p.extension() != ".yaml") continue;
      if (std::string(dir) == "grm" && p.filename().string().rfind("grm_", 0) != 0) continue;
      files.push_back(p);
    }
  std::sort(files.begin(), files.end());
  return files;
}

bool same(const SE3& a, const SE3& b) { return a.R == b.R && a.p == b.p; }

// The first difference between two compiled models in what the solver uses, compared exactly.
std::string model_difference(const solver::Model& a, const solver::Model& b) {
  auto item = [](const char* what, size_t i) { return std::string(what) + "[" + std::to_string(i) + "]"; };
  if (a.n_nodes != b.n_nodes || a.n_elements != b.n_elements) return "node or element count";
  for (size_t i = 0; i < a.node_X0.size(); ++i)
    if (!same(a.node_X0[i], b.node_X0[i])) return item("node_X0", i);
  if (a.node_fixed != b.node_fixed) return "node_fixed";
  if (a.node_name != b.node_name) return "node_name";
  for (size_t e = 0; e < static_cast<size_t>(a.n_elements); ++e) {
    if (a.elem_node_a[e] != b.elem_node_a[e] || a.elem_node_b[e] != b.elem_node_b[e]) return item("elem_node", e);
    if (!same(a.elem_X_NA[e], b.elem_X_NA[e]) || !same(a.elem_X_NB[e], b.elem_X_NB[e])) return item("elem_X_N", e);
    if (a.elem_length[e] != b.elem_length[e]) return item("elem_length", e);
    if (a.elem_strain0[e] != b.elem_strain0[e]) return item("elem_strain0", e);
    if (a.elem_stiffness[e] != b.elem_stiffness[e]) return item("elem_stiffness", e);
    if (a.elem_mass[e] != b.elem_mass[e]) return item("elem_mass", e);
  }
  if (a.elem_offsets != b.elem_offsets || a.elem_beam != b.elem_beam) return "elem_offsets or elem_beam";
  if (a.beam_name != b.beam_name || a.body_name != b.body_name || a.body_node != b.body_node) return "names";
  for (size_t i = 0; i < a.body_name.size(); ++i)
    if (!same(a.body_X_NB[i], b.body_X_NB[i]) || a.body_mass[i] != b.body_mass[i] ||
        a.body_inertia[i] != b.body_inertia[i])
      return item("body", i);
  if (a.node_mass != b.node_mass || a.node_v0 != b.node_v0) return "node_mass or node_v0";
  if (a.joints.size() != b.joints.size() || a.constraints.size() != b.constraints.size()) return "joint count";
  for (size_t i = 0; i < a.joints.size(); ++i) {
    const solver::Joint &x = a.joints[i], &y = b.joints[i];
    if (x.type != y.type || x.node_a != y.node_a || x.node_b != y.node_b || !same(x.X_NA_J, y.X_NA_J) ||
        !same(x.X_NB_J, y.X_NB_J) || x.stiffness != y.stiffness || x.damping != y.damping || x.rest != y.rest ||
        x.drive != y.drive || x.profile != y.profile)
      return item("joints", i);
  }
  if (a.loads.size() != b.loads.size()) return "load count";
  for (size_t i = 0; i < a.loads.size(); ++i) {
    const solver::NodalLoad &x = a.loads[i], &y = b.loads[i];
    if (x.node != y.node || !same(x.X_NP, y.X_NP) || x.force != y.force || x.moment != y.moment ||
        x.follower != y.follower || x.gravity != y.gravity || x.profile != y.profile)
      return item("loads", i);
  }
  if (a.profiles.size() != b.profiles.size()) return "profile count";
  for (size_t i = 0; i < a.profiles.size(); ++i) {
    const solver::TimeProfile &x = a.profiles[i], &y = b.profiles[i];
    for (double t : {0.0, 0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 3.0})
      if (x.value(t) != y.value(t) || x.evaluate(t).accel != y.evaluate(t).accel) return item("profiles", i);
  }
  if (a.points.size() != b.points.size()) return "point count";
  for (size_t i = 0; i < a.points.size(); ++i)
    if (a.points[i].name != b.points[i].name || a.points[i].node != b.points[i].node ||
        !same(a.points[i].X_NP, b.points[i].X_NP))
      return item("points", i);
  if (a.actuations.size() != b.actuations.size()) return "actuation count";
  for (size_t i = 0; i < a.actuations.size(); ++i)
    if (a.actuations[i].elements != b.actuations[i].elements ||
        a.actuations[i].rest_strain_shift != b.actuations[i].rest_strain_shift ||
        a.actuations[i].profile != b.actuations[i].profile)
      return item("actuations", i);
  if (a.controllers.size() != b.controllers.size()) return "controller count";
  for (size_t i = 0; i < a.controllers.size(); ++i) {
    const solver::Controller &x = a.controllers[i], &y = b.controllers[i];
    const bool same_law =
        x.name == y.name && x.measure == y.measure && x.joint == y.joint && x.point == y.point &&
        x.component == y.component && x.kp == y.kp && x.ki == y.ki && x.kd == y.kd &&
        x.derivative_filter == y.derivative_filter && x.derivative_on_measurement == y.derivative_on_measurement &&
        x.offset == y.offset && x.min == y.min && x.max == y.max && x.anti_windup == y.anti_windup &&
        x.tracking_time == y.tracking_time && x.sample_period == y.sample_period && x.delay == y.delay &&
        x.quantization == y.quantization && x.command.kind == y.command.kind && x.command.index == y.command.index;
    if (!same_law) return item("controllers", i);
    for (double t : {0.0, 0.1, 0.25, 0.5, 1.0})
      if (x.target.value(t) != y.target.value(t)) return item("controllers", i) + ".target";
  }
  if (a.characteristic_length != b.characteristic_length || a.title != b.title) return "characteristic_length or title";
  return "";
}

/// write -> read -> compare, then write again -> same text, then compile both -> same Model.
void expect_round_trip(const model::Spec& spec, const std::string& name) {
  const std::string text = model::write_spec(spec);
  const model::Spec back = read_text(text, name);
  const std::string diff = model::first_difference(spec, back);
  EXPECT_EQ(diff, "") << name << ": read(write(s)) differs at " << diff << "\n--- written:\n" << text;
  EXPECT_EQ(model::write_spec(back), text) << name << ": write(read(write(s))) is not write(s)";

  DiagnosticSink sink_a, sink_b;
  const solver::Model a = model::compile_model(spec, sink_a);
  const solver::Model b = model::compile_model(back, sink_b);
  ASSERT_FALSE(sink_a.has_errors()) << sink_a.format_all();
  ASSERT_FALSE(sink_b.has_errors()) << sink_b.format_all();
  EXPECT_EQ(model_difference(a, b), "") << name << ": the written model compiles differently";
}

// ---------------------------------------------------------------------------------------------
// The number formatter

TEST(FormatNumber, ShortestTextThatReadsBackExactly) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(2.0), "2");
  EXPECT_EQ(format_number(-0.0), "-0");
  EXPECT_EQ(format_number(1e6), "1e+06");
  EXPECT_EQ(format_number(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), ".inf");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-.inf");
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN()), ".nan");
  // Bit patterns spread over every exponent (a fixed linear congruential sequence), plus the extremes.
  std::vector<double> values = {std::numeric_limits<double>::min(), std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::denorm_min(), -2.2250738585072014e-308};
  std::uint64_t bits = 0x9E3779B97F4A7C15ull;
  for (int i = 0; i < 20000; ++i) {
    bits = bits * 6364136223846793005ull + 1442695040888963407ull;
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (std::isfinite(x)) values.push_back(x);
  }
  for (const double x : values) {
    const std::string s = format_number(x);
    double y = 0.0;
    const auto res = std::from_chars(s.data(), s.data() + s.size(), y);
    ASSERT_TRUE(res.ec == std::errc() && res.ptr == s.data() + s.size()) << s;
    ASSERT_EQ(std::memcmp(&x, &y, sizeof x), 0) << s;
  }
}

// ---------------------------------------------------------------------------------------------
// Every sample and benchmark model

TEST(WriteSpec, EverySampleModelRoundTrips) {
  const std::vector<fs::path> files = sample_models();
  ASSERT_GE(files.size(), 14u);  // 8 benchmarks, 3 dynamics, 3 GRM variants at least
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    DiagnosticSink sink;
    const model::Spec spec = model::read_spec(file.string(), sink);
    ASSERT_FALSE(sink.has_errors()) << sink.format_all();
    expect_round_trip(spec, file.string());
  }
}

TEST(WriteSpec, WrittenSampleSolvesBitForBit) {
  const fs::path file = rf::test::source_path("samples/benchmarks/cantilever_tip_load.yaml");
  DiagnosticSink sink;
  const model::Spec spec = model::read_spec(file.string(), sink);
  const model::Spec back = read_text(model::write_spec(spec), file.string());
  const solver::Model a = model::compile_model(spec, sink), b = model::compile_model(back, sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  const solver::StaticResult ra = solver::solve_static(a, model::static_options(spec.analysis.statics));
  const solver::StaticResult rb = solver::solve_static(b, model::static_options(back.analysis.statics));
  ASSERT_TRUE(ra.converged) << ra.message;
  ASSERT_EQ(ra.X_WN.size(), rb.X_WN.size());
  for (size_t i = 0; i < ra.X_WN.size(); ++i) EXPECT_TRUE(same(ra.X_WN[i], rb.X_WN[i])) << "node " << i;
}


// ---------------------------------------------------------------------------------------------
// A hand-built Spec with every field and form the samples do not use

using K = solver::TimeProfile::Kind;

// A unit vector as the reader leaves one it normalised: normalized() no longer changes it.
Vec3 unit(Vec3 v) {
  for (int i = 0; i < 8 && v.normalized() != v; ++i) v = v.normalized();
  return v;
}
Quat unit(Quat q) {
  for (int i = 0; i < 8 && !(q.normalized().coeffs() == q.coeffs()); ++i) q = q.normalized();
  return q;
}

solver::TimeProfile profile(K kind) {
  solver::TimeProfile p;
  p.kind = kind;
  return p;
}
solver::TimeProfile window(K kind, double start, double end, double from, double to) {
  solver::TimeProfile p = profile(kind);
  p.start = start, p.end = end, p.from = from, p.to = to;
  return p;
}
solver::TimeProfile knots(K kind, std::vector<double> t, std::vector<double> v, bool rest_ends = false) {
  solver::TimeProfile p = profile(kind);
  p.knot_t = std::move(t), p.knot_value = std::move(v);
  if (kind == K::Spline) solver::make_spline(p, rest_ends);
  return p;
}

model::SectionSpec diagonal_section(double ea, double ei) {
  model::SectionSpec s;
  Vec6 d;
  d << ea, ea, ea, ei, ei, ei;
  s.stiffness = Mat6(d.asDiagonal());
  s.mass_per_length = 0.5;
  s.rotary_inertia = Vec3(1e-3, 5e-4, 5e-4);
  s.fibres = {Vec2(-0.01, -0.005), Vec2(0.01, -0.005), Vec2(0.1 / 3, 0.005)};
  return s;
}
model::SectionSpec full_section() {
  model::SectionSpec s = diagonal_section(1e4, 1.0);
  s.modulus = 2.1e11 / 3;
  (*s.stiffness)(4, 4) = 2.0, (*s.stiffness)(5, 5) = 3.0;
  (*s.stiffness)(0, 4) = (*s.stiffness)(4, 0) = 10.0;
  (*s.stiffness)(1, 5) = (*s.stiffness)(5, 1) = -5.0;
  return s;
}
model::SectionSpec material_section(const std::string& material, model::ShapeSpec::Kind kind) {
  model::SectionSpec s;
  s.material = material;
  s.shape.kind = kind;
  s.shape.radius = kind == model::ShapeSpec::Kind::Circle ? 0.01 : 0.0;
  if (kind == model::ShapeSpec::Kind::Tube) s.shape.outer_radius = 0.02, s.shape.inner_radius = 0.015;
  if (kind == model::ShapeSpec::Kind::Rectangle) s.shape.width = 0.03, s.shape.height = 0.01;
  return s;
}

model::BeamSpec straight(const std::string& name, model::PointOrRef start, model::PointOrRef end, int elements,
                         model::SectionSpec section) {
  model::BeamSpec b;
  b.name = name;
  b.start = std::move(start);
  b.end = std::move(end);
  b.elements = elements;
  b.section = std::move(section);
  return b;
}
model::PointOrRef at(const Vec3& p) {
  model::PointOrRef r;
  r.coords = p;
  return r;
}
model::PointOrRef ref(const std::string& name) {
  model::PointOrRef r;
  r.ref = name;
  return r;
}

std::vector<model::BeamSpec> every_beam_form() {
  std::vector<model::BeamSpec> beams;
  beams.push_back(straight("arm", at({0, 0, 0}), at({1, 0, 0}), 4, diagonal_section(1e5, 2.0)));
  beams.back().z_axis = Vec3(0, 1, 1);  // a hint, not normalised
  model::BeamSpec poly;
  poly.name = "poly";
  poly.points = {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}};
  poly.elements = 6;
  poly.section = material_section("alu", model::ShapeSpec::Kind::Tube);
  beams.push_back(poly);
  model::BeamSpec arc;
  arc.name = "arc";
  arc.start = at({2, 0, 0});
  arc.arc = model::ArcSpec{};
  arc.arc->center = Vec3(2, 1, 0);
  arc.arc->axis = Vec3(0, 0, 1);
  arc.arc->angle = -1.2;
  arc.elements = 5;
  arc.section = full_section();
  beams.push_back(arc);
  beams.push_back(straight("rect", at({3, 0, 0}), at({4, 0, 0.5}), 3, material_section("Al-6061:T6", model::ShapeSpec::Kind::Rectangle)));
  beams.push_back(straight("link", ref("arm.end"), ref("rect.start"), 2, material_section("steel", model::ShapeSpec::Kind::Circle)));
  model::BeamSpec st;
  st.name = "st";
  for (int i = 0; i < 4; ++i) {
    model::BeamStationSpec s;
    s.position = Vec3(0.25 * i, -1.0, 0.01 * i * i);
    if (i % 2 == 0) s.z_axis = Vec3(0, 0.1 * i, 1);
    s.section = i == 2 ? full_section() : diagonal_section(1e4 * (1 + i), 1.0 + i / 3.0);
    st.stations.push_back(s);
  }
  st.elements = 3;
  beams.push_back(st);
  return beams;
}

std::vector<model::RigidBodySpec> every_body_form() {
  std::vector<model::RigidBodySpec> bodies;
  model::RigidBodySpec hub;
  hub.name = "hub";
  hub.mass = 2.0;
  hub.inertia = Vec3(0.1, 0.2, 0.25).asDiagonal();
  hub.position = Vec3(0, 0, 1);
  hub.orientation = unit(Quat(Eigen::AngleAxisd(0.4, unit(Vec3(1, 1, 0)))));
  hub.reference_point = Vec3(0, 0, 1.1);
  hub.velocity = Vec3(0.1, 0, 0);
  hub.angular_velocity = Vec3(0, 0, 1);
  bodies.push_back(hub);
  model::RigidBodySpec plate;
  plate.name = "plate";
  plate.mass = 1.0;
  plate.inertia << 0.1, 0.01, 0, 0.01, 0.2, 0, 0, 0, 0.25;
  plate.position = Vec3(1, 0, 0.1);
  plate.attached_to = "arm.end";
  bodies.push_back(plate);
  for (const char* n : {"l_fixed", "l_rev", "l_drive", "l_pri", "l_cyl", "l_sph", "l_uni", "l_pla"}) {
    model::RigidBodySpec b;
    b.name = n;
    b.mass = 1.0;
    b.inertia = Vec3(0.01, 0.01, 0.01).asDiagonal();
    b.position = Vec3(5.0 + static_cast<double>(bodies.size()), 0, 0);
    bodies.push_back(b);
  }
  return bodies;
}

model::JointSpec joint(const std::string& type, const std::string& body, double x) {
  model::JointSpec j;
  j.name = "j_" + type;
  j.type = type;
  j.a = "ground";
  j.b = body;
  j.position = Vec3(x, 0, 0);
  return j;
}

std::vector<model::JointSpec> every_joint_form() {
  std::vector<model::JointSpec> joints;
  joints.push_back(joint("fixed", "l_fixed", 7));
  model::JointSpec rev = joint("revolute", "l_rev", 8);
  rev.axis = Vec3(1, 0, 0), rev.x_axis = Vec3(0, 1, 0);
  rev.stiffness = 5.0, rev.damping = 0.5, rev.rest = 0.1;
  joints.push_back(rev);
  model::JointSpec drive = joint("revolute", "l_drive", 9);
  drive.name = "j_drive";
  drive.stiffness = 10.0, drive.damping = 0.2;
  drive.motion = knots(K::Spline, {0, 0.5, 1}, {0, 1, 0.25}, true);
  joints.push_back(drive);
  model::JointSpec pri = joint("prismatic", "l_pri", 10);
  pri.axis = Vec3(0, 1, 0), pri.stiffness = 3.0;
  pri.force = profile(K::Sine);
  pri.force->frequency = 2.0, pri.force->phase = 0.5, pri.force->amplitude = 0.3, pri.force->offset = 0.1;
  joints.push_back(pri);
  joints.push_back(joint("cylindrical", "l_cyl", 11));
  joints.back().axis = unit(Vec3(0, 1, 1));
  joints.push_back(joint("spherical", "l_sph", 12));
  joints.back().position.reset();
  joints.push_back(joint("universal", "l_uni", 13));
  joints.back().x_axis = Vec3(1, 0, 0);
  joints.push_back(joint("planar", "l_pla", 14));
  return joints;
}

// Every key of a PID controller; a point's component with a profile target; the defaults.
std::vector<model::ControllerSpec> every_controller_form() {
  model::ControllerSpec all;
  all.name = "every_key";
  all.joint = "j_revolute";
  all.target_given = true;
  all.target.kind = K::Constant, all.target.to = 0.2;
  all.command = "joint.j_revolute.force";
  all.kp = 3.5, all.ki = 0.25, all.kd = 0.125, all.derivative_filter = 0.01, all.derivative_on = "measurement";
  all.offset = -0.5, all.limits = Vec2(-2.0, 3.0), all.anti_windup = "back_calculation", all.tracking_time = 0.3;
  all.sample_period = 0.002, all.delay = 0.001, all.quantization = 1e-4;
  model::ControllerSpec point;
  point.name = "tip_z";
  point.point = "arm.end", point.component = 2;
  point.target_given = true;
  point.target = profile(K::Ramp);
  point.target.start = 0.1, point.target.end = 0.5, point.target.from = 0.0, point.target.to = 0.02;
  point.command = "joint.j_drive.target";
  point.rotation = true;
  point.kp = 2.0, point.limits = Vec2(-1.0, 1.0), point.anti_windup = "none";
  model::ControllerSpec defaults;
  defaults.name = "slide";
  defaults.joint = "j_prismatic";
  defaults.target.kind = K::Constant, defaults.target.to = 0.0;
  defaults.command = "load.0";
  return {all, point, defaults};
}

model::LoadSpec load(model::LoadSpec::Kind kind, const std::string& target, const Vec3& value,
                     const solver::TimeProfile& p = {}) {
  model::LoadSpec l;
  l.kind = kind;
  const bool point = kind == model::LoadSpec::Kind::PointForce || kind == model::LoadSpec::Kind::PointMoment;
  (point ? l.point : l.beam) = target;
  l.value = value;
  l.profile = p;
  return l;
}

std::vector<model::LoadSpec> every_load_form() {
  using L = model::LoadSpec::Kind;
  std::vector<model::LoadSpec> loads;
  loads.push_back(load(L::PointForce, "arm.end", {0, 0, -1}, window(K::Ramp, 0.1, 0.9, -1, 3)));
  loads.back().follower = true;
  solver::TimeProfile constant = profile(K::Constant);
  constant.to = 2.5;
  loads.push_back(load(L::PointMoment, "hub", {0, 0.5, 0}, constant));
  loads.push_back(load(L::Gravity, "", {0, 0, -9.81}, window(K::Smooth, 0, 1, 0, 1)));
  solver::TimeProfile trapezoid = window(K::Trapezoid, 0, 2, 0.1, 0.5);
  trapezoid.accel_fraction = 0.25;
  loads.push_back(load(L::DistributedForce, "poly", {1, 0, 0}, trapezoid));
  loads.back().follower = true;
  loads.push_back(load(L::DistributedMoment, "arc", {0, 0, 0.1}, window(K::BangBang, 0.2, 1.2, 0, 0.7)));
  solver::TimeProfile polynomial = window(K::Polynomial, 0, 1, 0, 1);
  polynomial.order = 7;
  loads.push_back(load(L::ActiveStress, "st", Vec3::Zero(), polynomial));
  loads.back().stress << 1, 0, 0, 0.1, 0.2, -0.3;
  loads.back().first_station = 1, loads.back().last_station = 3;
  loads.push_back(load(L::ActiveStress, "arm", Vec3::Zero()));
  loads.back().stress << 0, 0, 0, 0, 0.5, 0;
  loads.push_back(load(L::PointForce, "l_pri", {0, 1, 0}, knots(K::Table, {0, 0.3, 1}, {0, 1, -1})));
  // Knots from CSV files (written next to the model file by every_field_spec).
  loads.push_back(load(L::PointMoment, "l_cyl", {0, 0, 1}, knots(K::Table, {0, 0.5, 1}, {0, 2, 1})));
  loads.back().profile_file = "table.csv";
  loads.push_back(load(L::PointForce, "l_sph", {1, 0, 0}, knots(K::Spline, {0, 0.5, 1}, {0, 2, 1}, false)));
  loads.back().profile_file = "table.csv";
  return loads;
}

model::SurfaceSpec surface(const std::string& name, const std::string& beam, std::vector<std::string> beams,
                           const std::string& body) {
  model::SurfaceSpec s;
  s.name = name, s.mesh = "mesh.ply", s.beam = beam, s.beams = std::move(beams), s.body = body;
  return s;
}

/// Every field and form, in `dir` (which receives the mesh and the profile table it refers to).
model::Spec every_field_spec(const fs::path& dir) {
  fs::create_directories(dir);
  std::ofstream(dir / "mesh.ply") << "ply\n";  // the reader only checks that the file exists
  std::ofstream(dir / "table.csv") << "t, value\n0, 0\n0.5, 2\n1, 1\n";
  model::Spec s;
  s.file = (dir / "model.yaml").string();
  s.title = "Every field: \"quoted\", back\\slash # not a comment";
  auto material = [&](const std::string& name, double E, std::optional<double> nu, std::optional<double> G) {
    model::MaterialSpec m;
    m.name = name, m.E = E, m.nu = nu, m.G = G, m.density = 2700;
    s.materials[name] = m;
  };
  material("steel", 2.1e11, 0.3, std::nullopt);
  material("alu", 7e10, std::nullopt, 2.6e10);
  material("Al-6061:T6", 6.9e10, 0.33, 2.6e10);
  s.beams = every_beam_form();
  s.bodies = every_body_form();
  s.joints = every_joint_form();
  model::SupportSpec clamp, pin;
  clamp.point = "arm.start";
  pin.point = "rect.end", pin.kind = model::SupportSpec::Kind::Pin;
  s.supports = {clamp, pin};
  s.loads = every_load_form();
  s.analysis.type = "dynamic";
  model::DynamicAnalysisSpec& d = s.analysis.dynamics;
  d.duration = 2, d.step = 0.01, d.output_interval = 0.1, d.rho_inf = 0.5, d.max_iterations = 30;
  d.tolerance = 1e-9, d.adaptive = true, d.min_step = 1e-8, d.error_tolerance = 1e-4, d.initial_state = "static";
  s.outputs.points = {"arm.end", "hub"};
  s.outputs.all_steps = false, s.outputs.png_plots = true;
  s.outputs.formats = {"csv", "report", "3mf"};
  s.surfaces = {surface("arm skin", "arm", {}, ""), surface("branched \"part\"", "", {"poly", "arc"}, ""),
                surface("hub shell", "", {}, "hub"), surface("base", "", {}, "ground")};
  s.controllers = every_controller_form();
  return s;
}

// Folders for the hand-built models' files, removed when the tests end.
fs::path test_root() { return fs::temp_directory_path() / ("rodforge_write_spec_test_" + std::to_string(::getpid())); }
fs::path test_dir(const std::string& name) { return test_root() / name; }
struct RemoveTestRoot : ::testing::Environment {
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(test_root(), ec);
  }
};
const auto* const kRemoveTestRoot = ::testing::AddGlobalTestEnvironment(new RemoveTestRoot);

TEST(WriteSpec, EveryFieldAndFormRoundTrips) {
  const model::Spec spec = every_field_spec(test_dir("every_field"));
  expect_round_trip(spec, spec.file);
}

TEST(WriteSpec, StaticOptionsAndUndrivenDynamicsRoundTrip) {
  model::Spec spec = every_field_spec(test_dir("static"));
  spec.analysis.type = "static";
  spec.analysis.dynamics = {};
  model::StaticAnalysisSpec& st = spec.analysis.statics;
  st.load_steps = 4, st.max_load_steps = 50, st.min_step = 1e-3, st.max_iterations = 12;
  st.residual_tolerance = 1e-9, st.increment_tolerance = 1e-11;
  expect_round_trip(spec, spec.file);
  spec.analysis = {};
  spec.analysis.type = "dynamic";
  spec.analysis.dynamics.duration = 1, spec.analysis.dynamics.step = 0.1, spec.analysis.dynamics.adaptive = false;
  expect_round_trip(spec, spec.file);
}

TEST(WriteSpec, ModalAnalysisRoundTrips) {
  model::Spec spec = every_field_spec(test_dir("modal"));
  spec.analysis = {};
  spec.analysis.type = "modal";
  expect_round_trip(spec, spec.file);  // the defaults: 10 modes about the reference state
  spec.analysis.modal.modes = 3;
  expect_round_trip(spec, spec.file);
  // About a static equilibrium, with the settings of its static solve.
  spec.analysis.modal.modes = 24, spec.analysis.modal.about = "static";
  for (model::LoadSpec& l : spec.loads) l.follower = false;  // refused about a static equilibrium
  model::StaticAnalysisSpec& st = spec.analysis.statics;
  st.load_steps = 4, st.max_load_steps = 50, st.min_step = 1e-3, st.max_iterations = 12;
  st.residual_tolerance = 1e-9, st.increment_tolerance = 1e-11;
  expect_round_trip(spec, spec.file);
  model::Spec other = spec;
  other.analysis.modal.modes = 25;
  EXPECT_EQ(model::first_difference(spec, other), "analysis.modal.modes: 24 vs 25");
  other = spec;
  other.analysis.modal.about = "reference";
  EXPECT_EQ(model::first_difference(spec, other), "analysis.modal.about: 'static' vs 'reference'");
}

TEST(WriteSpec, BaseDirRebasesFileReferences) {
  const model::Spec spec = every_field_spec(test_dir("rebase/from"));
  const fs::path to = test_dir("rebase/to");
  fs::create_directories(to);
  model::WriteSpecOptions options;
  options.base_dir = to.string();
  std::ofstream((to / "model.yaml").string()) << model::write_spec(spec, options);
  DiagnosticSink sink;
  model::Spec back = model::read_spec((to / "model.yaml").string(), sink);  // finds the mesh and the table
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  EXPECT_EQ(back.surfaces[0].mesh, "../from/mesh.ply");
  EXPECT_EQ(back.loads[8].profile_file, "../from/table.csv");
  for (auto& s : back.surfaces) s.mesh = "mesh.ply";
  for (auto& l : back.loads)
    if (!l.profile_file.empty()) l.profile_file = "table.csv";
  EXPECT_EQ(model::first_difference(spec, back), "");
}

TEST(WriteSpec, HeaderAndSectionCommentsAreWritten) {
  model::Spec spec = every_field_spec(test_dir("comments"));
  model::WriteSpecOptions options;
  options.header = {"Written by a test", "from nowhere"};
  options.section_comments["joints"] = "One joint of each type,\neach to its own link.";
  const std::string text = model::write_spec(spec, options);
  EXPECT_EQ(text.rfind("# Written by a test\n# from nowhere\ntitle: ", 0), 0u) << text;
  EXPECT_NE(text.find("\n# One joint of each type,\n# each to its own link.\njoints:\n"), std::string::npos) << text;
  EXPECT_EQ(model::first_difference(spec, read_text(text, spec.file)), "");
}

TEST(WriteSpec, NonFiniteNumberIsReportedByTheReader) {
  model::Spec spec = every_field_spec(test_dir("non_finite"));
  spec.loads[0].value.y() = std::numeric_limits<double>::quiet_NaN();
  const std::string text = model::write_spec(spec);
  EXPECT_NE(text.find("value: [0, .nan, -1]"), std::string::npos) << text;
  DiagnosticSink sink;
  model::read_spec_from_string(text, spec.file, sink);
  EXPECT_NE(sink.format_all().find("loads[0]: value[1] must be a finite number, got .nan"), std::string::npos)
      << sink.format_all();
}

TEST(FirstDifference, NamesThePathAndBothValues) {
  const model::Spec a = every_field_spec(test_dir("difference"));
  model::Spec b = a;
  EXPECT_EQ(model::first_difference(a, b), "");
  (*b.beams[5].stations[2].section.stiffness)(3, 3) = 1.50000001;
  EXPECT_EQ(model::first_difference(a, b), "beams[5].stations[2].section.stiffness(3,3): 1 vs 1.50000001");
  b = a;
  b.joints[2].motion.reset();
  EXPECT_EQ(model::first_difference(a, b), "joints[2].motion: given vs absent");
  b = a;
  b.surfaces.pop_back();
  EXPECT_EQ(model::first_difference(a, b), "surfaces: 4 items vs 3");
  b = a;
  b.file = "elsewhere.yaml";
  b.beams[0].src = SourceLoc{"elsewhere.yaml", 3, 4};
  EXPECT_EQ(model::first_difference(a, b), "");
}

}  // namespace
