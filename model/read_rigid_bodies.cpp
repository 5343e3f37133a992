// model/read_rigid_bodies.cpp — a rigid body: mass, inertia, pose, attachment and initial velocity.
#include "model/model_keys.hpp"
#include "model/read_items.hpp"

namespace rf::model::detail {

namespace {

constexpr double kTriangleTol = 1e-12;  // relative slack of the inertia triangle inequality

// `inertia:` a diagonal [Ixx, Iyy, Izz] or a full symmetric positive definite 3x3 matrix, whose diagonal
// satisfies the triangle inequality.
std::optional<Mat3> read_inertia(Reader& r, const MapReader& m) {
  const YAML::Node in = m.value("inertia");
  const SourceLoc in_at = m.value_loc("inertia");
  std::optional<Mat3> inertia;
  if (in.IsSequence() && in.size() > 0 && in[0].IsSequence()) {
    const auto full = read_matrix(r, in, in_at, m.label("inertia"), 3);
    if (full && check_spd(r, in_at, m.label("inertia"), *full)) inertia = Mat3(*full);
  } else if (in.IsSequence() && in.size() == 3) {
    if (const auto d = read_vec3(r, in, in_at, m.label("inertia"), m.range("inertia")))
      inertia = Mat3(d->asDiagonal());
  } else {
    r.error(in_at, m.label("inertia") + ": expected a list of 3 numbers (principal moments) or a 3x3 matrix, got " +
                       (in.IsSequence() ? "a list of " + std::to_string(in.size()) : describe(in)));
  }
  if (!inertia) return std::nullopt;
  // No real mass distribution has one moment larger than the sum of the other two.
  const Vec3 d = inertia->diagonal();
  const char* names_xyz[] = {"Ixx", "Iyy", "Izz"};
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    if (d[i] > d[j] + d[k] + kTriangleTol * d.sum()) {
      r.error(in_at, m.label("inertia") + " violates the triangle inequality: " + names_xyz[i] + " = " + fmt(d[i]) +
                         " > " + names_xyz[j] + " + " + names_xyz[k] + " = " + fmt(d[j] + d[k]) +
                         " (no real body has such an inertia)");
      return std::nullopt;
    }
  }
  return inertia;
}

}  // namespace

RigidBodySpec read_body(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& item,
                        const std::string& ctx, NameTable& names) {
  RigidBodySpec body;
  body.src = at;
  MapReader m(r, n, at, ctx, kRigidBodyKeys);
  if (!m.valid()) return body;
  body.name = read_name(r, m, item, names);
  if (const auto mass = m.number("mass")) body.mass = *mass;
  if (m.require("inertia"))
    if (const auto inertia = read_inertia(r, m)) body.inertia = *inertia;
  if (const auto pos = m.vec3("position")) body.position = *pos;
  if (const auto p = m.vec3("reference_point")) body.reference_point = *p;
  if (const auto v = m.vec3("velocity")) body.velocity = *v;
  if (const auto w = m.vec3("angular_velocity")) body.angular_velocity = *w;
  if (body.reference_point && m.has("attached_to"))
    m.not_allowed("reference_point", "together with 'attached_to' (the body then moves with the point it is attached to)");
  if ((body.velocity || body.angular_velocity) && m.has("attached_to"))
    m.not_allowed(m.has("velocity") ? "velocity" : "angular_velocity",
                  "together with 'attached_to' (an attached body moves with its point)");
  if (m.has("orientation")) {
    // [w, x, y, z]; normalised here so that a rounded quaternion from a CAD export is accepted.
    if (const auto q = read_numbers(r, m.value("orientation"), m.value_loc("orientation"),
                                    m.label("orientation"), 4)) {
      if (q->norm() == 0.0)
        r.error(m.value_loc("orientation"), m.label("orientation") + " must be a nonzero quaternion [w, x, y, z]");
      else
        body.orientation = Quat((*q)[0], (*q)[1], (*q)[2], (*q)[3]).normalized();
    }
  }
  if (const auto att = m.ref("attached_to", kPointName)) {
    body.attached_to = *att;
    body.attached_to_src = m.value_loc("attached_to");
  }
  return body;
}

}  // namespace rf::model::detail
