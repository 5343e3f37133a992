// model/read_joints.cpp — a joint between two named points (or a point and the ground): its type and frame,
// the spring and damper of a flexible joint, and its drive (a prescribed motion or force).
#include <algorithm>

#include "model/model_keys.hpp"
#include "model/read_items.hpp"

namespace rf::model::detail {

namespace {

bool has_coordinate(const std::string& type) { return type == "revolute" || type == "prismatic"; }

// `motion:` or `force:` of a revolute or prismatic joint.
void read_drives(Reader& r, MapReader& m, JointSpec& j) {
  for (const char* key : {"motion", "force"}) {
    if (!m.has(key)) continue;
    const SourceLoc loc = m.value_loc(key);
    if (!j.type.empty() && !has_coordinate(j.type)) {
      r.error(loc, m.label(key) + ": joints are driven along their coordinate, which only revolute and prismatic "
                                  "joints have, not " + j.type);
      continue;
    }
    const bool motion = std::string(key) == "motion";
    auto p = read_time_profile(r, m.value(key), loc, m.label(key), motion ? j.motion_file : j.force_file);
    if (motion) j.motion = p, j.motion_src = loc;
    else j.force = p, j.force_src = loc;
  }
  if (m.has("motion") && m.has("force"))
    r.error(m.value_loc("force"), m.prefix() + "a joint takes either a prescribed 'motion' or a prescribed 'force', "
                                               "not both");
  if (m.has("motion") && m.has("rest"))
    m.not_allowed("rest", "for a driven joint (its spring acts about the prescribed motion)");
}

}  // namespace

JointSpec read_joint(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx,
                     std::vector<std::string>& names) {
  JointSpec j;
  j.src = at;
  MapReader m(r, n, at, ctx, kJointKeys);
  if (!m.valid()) return j;
  if (const auto name = m.ref("name", "a joint name")) {
    j.name = *name;
    if (std::find(names.begin(), names.end(), j.name) != names.end())
      r.error(m.value_loc("name"), m.label("name") + ": duplicate joint name '" + j.name + "'");
    names.push_back(j.name);
  }
  if (const auto type = m.choice("type")) j.type = *type;
  if (const auto a = m.ref("a", "a point name or 'ground'")) j.a = *a, j.a_src = m.value_loc("a");
  if (const auto b = m.ref("b", kPointName)) j.b = *b, j.b_src = m.value_loc("b");
  if (j.b == "ground") r.error(j.b_src, m.label("b") + ": the ground can only be 'a'");
  j.position = m.vec3("position");
  if (const auto ax = m.vec3("axis")) {
    if (ax->norm() == 0.0) r.error(m.value_loc("axis"), m.label("axis") + " must be a nonzero vector");
    else j.axis = ax->normalized();
  }
  j.stiffness = m.number_or_default("stiffness");
  j.damping = m.number_or_default("damping");
  j.rest = m.number_or_default("rest");
  if (m.has("stiffness") || m.has("damping") || m.has("rest")) {
    j.stiffness_src = m.value_loc(m.has("stiffness") ? "stiffness" : m.has("damping") ? "damping" : "rest");
    if (!j.type.empty() && !has_coordinate(j.type))
      r.error(j.stiffness_src, m.prefix() + "stiffness, damping and rest are for revolute and prismatic joints, "
                               "not " + j.type);
  }
  read_drives(r, m, j);
  if (const auto x = m.vec3("x_axis")) {
    if (x->norm() == 0.0 || x->normalized().cross(j.axis).norm() < 1e-6)
      r.error(m.value_loc("x_axis"), m.label("x_axis") + " must be nonzero and not parallel to the axis");
    else j.x_axis = x->normalized();
  }
  return j;
}

}  // namespace rf::model::detail
