// tagging/place_joints.cpp — joint frames from positions, markers, URDF joints and contacts; sides on parts.
#include "tagging/place_joints.hpp"

#include "tagging/contact_frame.hpp"

namespace rf::tagging {
namespace {

const importer::Joint* find_urdf_joint(const ProjectItems& found, const std::string& name) {
  for (const auto& j : found.assembly.joints)
    if (j.name == name) return &j;
  return nullptr;
}

// The model's type of a URDF joint (reported when it has none).
std::string urdf_type(const importer::Joint& uj, const YAML::Node& at, const std::string& ctx, ProjectYaml& y) {
  const std::string t = uj.type == "continuous" ? "revolute" : uj.type;
  if (t != "revolute" && t != "prismatic" && t != "fixed" && t != "planar")
    y.error(at, ctx + ": URDF joint '" + uj.name + "' is " + uj.type + "; give the joint's type");
  return t;
}

// The frame from a URDF joint: type, a and b from it unless the entry gives them. False after an error.
bool frame_from_urdf(const YAML::Node& j, const YAML::Node& u, const std::string& ctx, JointPlacement& out,
                     std::string& from, ProjectYaml& y, ProjectItems& found) {
  const importer::Joint* uj = find_urdf_joint(found, u.Scalar());
  if (!uj) {
    std::vector<std::string> names;
    for (const auto& x : found.assembly.joints) names.push_back(x.name);
    const std::string guess = closest_match(u.Scalar(), names);
    y.error(u, ctx + ": no URDF joint '" + u.Scalar() + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                   (names.empty() ? "; the project's geometry has no URDF joints" : ""));
    return false;
  }
  found.referenced_urdf.insert(uj->name);
  if (!j["type"]) out.type = urdf_type(*uj, j, ctx, y);
  if (!j["a"]) out.a = uj->parent_link;
  if (!j["b"]) out.b = uj->child_link;
  out.position = uj->X_WJ.p;
  if (!out.axis && uj->axis_J.norm() > 0) out.axis = (uj->X_WJ.R * uj->axis_J).normalized();
  from = "URDF joint '" + uj->name + "'";
  return true;
}

// The frame where the surfaces of parts a and b meet (an axis inferred from a cylindrical region when the type
// needs one). False after an error.
bool frame_from_contact(const YAML::Node& j, const YAML::Node& c, const std::string& ctx, JointPlacement& out,
                        std::string& from, ProjectYaml& y, const ProjectItems& found) {
  if (refuse_separate_bodies(found, j["a"], ctx, y) || refuse_separate_bodies(found, j["b"], ctx, y)) return false;
  const PartItem* a = find_item(found, j["a"]);
  const PartItem* b = find_item(found, j["b"]);
  if (!a || !b) {
    y.error(c, ctx + ": contact needs parts as a and b (the joint is placed where their surfaces meet)");
    return false;
  }
  const auto [Va, Fa] = surface_of(*a);
  const auto [Vb, Fb] = surface_of(*b);
  const ContactFrame cf = find_contact_frame(Va, Fa, Vb, Fb);
  if (cf.n_region_vertices == 0) {
    y.error(c, ctx + ": parts '" + j["a"].Scalar() + "' and '" + j["b"].Scalar() + "' have no closest region");
    return false;
  }
  out.position = cf.position;
  const std::string type = j["type"] ? j["type"].Scalar() : "";
  const bool needs_axis = type == "revolute" || type == "prismatic" || type == "cylindrical" || type == "planar";
  if (!out.axis && needs_axis) {
    if (!cf.axis) {
      y.error(c, ctx + ": the contact region of '" + j["a"].Scalar() + "' and '" + j["b"].Scalar() +
                     "' is not cylindrical enough to infer an axis (quality " + short_number(cf.axis_quality) +
                     "); give 'axis'");
      return false;
    }
    out.axis = *cf.axis;
  }
  from = "contact of '" + j["a"].Scalar() + "' and '" + j["b"].Scalar() + "' (gap " + short_number(cf.gap) + " m, " +
         std::to_string(cf.n_region_vertices) + " vertices" + (cf.axis && !j["axis"] ? ", cylinder axis inferred" : "") +
         ")";
  return true;
}

// The placement of one entry; nullopt after an error.
std::optional<JointPlacement> place_joint(const YAML::Node& j, const std::string& ctx, ProjectYaml& y,
                                          ProjectItems& found) {
  JointPlacement out;
  if (j["position"]) out.position = y.vec3(j["position"], ctx + ": position");
  if (j["axis"]) out.axis = y.vec3(j["axis"], ctx + ": axis");
  int sources = 0;
  for (const char* k : {"marker", "urdf", "contact"}) sources += j[k] ? 1 : 0;
  if (sources > 1 || (sources == 1 && j["position"])) {
    y.error(j, ctx + ": give the joint frame one way: position (and axis), marker, urdf or contact");
    return std::nullopt;
  }
  // A project joint named after a URDF joint, with no frame of its own, is that joint.
  const bool named_urdf =
      sources == 0 && !j["position"] && j["name"] && find_urdf_joint(found, j["name"].Scalar()) && !j["a"] && !j["b"];
  const YAML::Node urdf = named_urdf ? j["name"] : j["urdf"];  // never assigned to: yaml-cpp writes through
  std::string from;
  if (urdf) {
    if (!frame_from_urdf(j, urdf, ctx, out, from, y, found)) return std::nullopt;
    out.drop.push_back("urdf");
  } else if (const YAML::Node m = j["marker"]) {
    const importer::Frame* f = marker_frame(found, m, ctx, y);
    if (!f) return std::nullopt;
    out.position = f->X_WF.p;
    if (!out.axis) out.axis = f->X_WF.R.col(2);
    if (!j["x_axis"]) out.x_axis = f->X_WF.R.col(0);
    from = "marker '" + f->name + "'";
    out.drop.push_back("marker");
  } else if (const YAML::Node c = j["contact"]) {
    if (!frame_from_contact(j, c, ctx, out, from, y, found)) return std::nullopt;
    out.drop.push_back("contact");
  }
  if (from.empty() && j["axis"]) out.axis.reset();  // the entry's own axis, as written
  for (const char* side : {"a", "b"}) {
    const std::optional<std::string>& urdf_link = side[0] == 'a' ? out.a : out.b;
    const YAML::Node ref = urdf_link ? YAML::Node(*urdf_link) : j[side];
    if (const PartItem* it = find_item(found, ref, out.position))
      (side[0] == 'a' ? out.a : out.b) = point_of(found, *it, out.position, ref, ctx, y);
  }
  if (!from.empty())
    found.choices.push_back(ctx + ": frame from " + from + ", origin " + fmt_vec(*out.position) +
                            (out.axis ? ", axis " + fmt_vec(*out.axis) : ""));
  return out;
}

}  // namespace

std::vector<JointPlacement> place_joints(const YAML::Node& list, ProjectYaml& y, ProjectItems& found) {
  std::vector<JointPlacement> out;
  if (!list.IsSequence()) return out;  // the model reader reports it
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node j = list[i];
    out.emplace_back();
    if (!j.IsMap()) continue;
    std::string ctx = "joints[" + std::to_string(i) + "]";
    if (j["name"]) ctx += " '" + j["name"].Scalar() + "'";
    if (auto p = place_joint(j, ctx, y, found)) out.back() = *p;
  }
  return out;
}

void apply_joint_placement(YAML::Node j, const JointPlacement& p) {
  for (const auto& k : p.drop) j.remove(k);
  if (p.type) j["type"] = *p.type;
  if (p.position) j["position"] = vec_node(*p.position);
  if (p.axis) j["axis"] = vec_node(*p.axis);
  if (p.x_axis) j["x_axis"] = vec_node(*p.x_axis);
  if (p.a) j["a"] = *p.a;
  if (p.b) j["b"] = *p.b;
}

void add_urdf_joints(ProjectYaml& y, ProjectItems& found) {
  for (const auto& uj : found.assembly.joints) {
    if (found.referenced_urdf.count(uj.name)) continue;
    const auto pa = found.alias.find(uj.parent_link), pb = found.alias.find(uj.child_link);
    if (pa == found.alias.end() || pb == found.alias.end()) {
      y.sink().warning(SourceLoc{y.file()}, "URDF joint '" + uj.name + "' left out: link '" +
                                                (pa == found.alias.end() ? uj.parent_link : uj.child_link) +
                                                "' is not selected as a part");
      continue;
    }
    if (uj.type == "floating") {
      y.sink().warning(SourceLoc{y.file()}, "URDF joint '" + uj.name + "' is floating: left out (the bodies move freely)");
      continue;
    }
    const std::string ctx = "URDF joint '" + uj.name + "'";
    const YAML::Node here;  // generated: no place in the project file
    model::JointSpec j;
    j.src = j.a_src = j.b_src = SourceLoc{y.file()};
    j.name = uj.name;
    j.type = urdf_type(uj, here, ctx, y);
    const Vec3 x = uj.X_WJ.p;
    j.a = point_of(found, *find_item(found, YAML::Node(uj.parent_link), x), x, here, ctx, y);
    j.b = point_of(found, *find_item(found, YAML::Node(uj.child_link), x), x, here, ctx, y);
    j.position = x;
    // The model reader normalises the axis it reads (none for a fixed joint).
    if (uj.axis_J.norm() > 0) j.axis = (uj.X_WJ.R * uj.axis_J).normalized().normalized();
    found.choices.push_back("URDF joint '" + uj.name + "': " + j.type + " between " + j.a + " and " + j.b + " at " +
                            fmt_vec(x));
    found.urdf_joints.push_back(j);
  }
}

}  // namespace rf::tagging
