// importer/read_urdf.cpp — the only file that includes urdfdom.
#include "importer/read_urdf.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <set>
#include <sstream>

#include "common/utf8.hpp"
#include "importer/import_assembly.hpp"
#include "importer/primitive_meshes.hpp"

namespace fs = std::filesystem;

namespace rf::importer {
namespace {

// Collects urdfdom's console_bridge messages, so parse errors reach the user as Diagnostics.
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) text_ += (text_.empty() ? "" : "; ") + text;
  }
  std::string text_;
};

SE3 to_se3(const urdf::Pose& p) {
  SE3 X;
  X.R = Quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  X.p = Vec3(p.position.x, p.position.y, p.position.z);
  return X;
}

std::string joint_type(int t) {
  switch (t) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

}  // namespace

// The line and column of `<joint ... name="NAME"` in the URDF text, for messages: urdfdom keeps no places. 0:0 when
// the element cannot be found (the message then names the file and the joint only).
static SourceLoc joint_location(const std::string& path, const std::string& text, const std::string& name) {
  for (size_t at = text.find("<joint"); at != std::string::npos; at = text.find("<joint", at + 1)) {
    const size_t end = text.find('>', at);
    const std::string tag = text.substr(at, end == std::string::npos ? std::string::npos : end - at);
    if (tag.find("name=\"" + name + "\"") == std::string::npos && tag.find("name='" + name + "'") == std::string::npos)
      continue;
    return source_loc_at(path, text, at);
  }
  return {path};
}

std::string resolve_urdf_uri(const std::string& uri, const std::string& urdf_path, const ImportOptions& options) {
  std::error_code ec;
  const fs::path urdf_dir = fs::absolute(fs::path(urdf_path), ec).parent_path();
  if (uri.rfind("package://", 0) == 0) {
    const std::string rest = uri.substr(10);
    const size_t slash = rest.find('/');
    const std::string pkg = rest.substr(0, slash), inner = slash == std::string::npos ? "" : rest.substr(slash + 1);
    if (auto it = options.package_dirs.find(pkg); it != options.package_dirs.end()) {
      const fs::path p = fs::path(it->second) / inner;
      if (fs::exists(p, ec)) return p.string();
    }
    for (fs::path d = urdf_dir; !d.empty(); d = d.parent_path()) {
      if (d.filename() == pkg && fs::exists(d / inner, ec)) return (d / inner).string();
      if (fs::exists(d / pkg / inner, ec)) return (d / pkg / inner).string();
      if (d == d.parent_path()) break;
    }
    return "";
  }
  fs::path p = uri.rfind("file://", 0) == 0 ? fs::path(uri.substr(7)) : fs::path(uri);
  if (p.is_relative()) p = urdf_dir / p;
  return fs::exists(p, ec) && fs::is_regular_file(p, ec) ? p.string() : "";
}

// urdfdom's model of the file at `path` (null when it cannot be read, with urdfdom's own words in
// `parser_text`); `urdf_text` receives the file's text, for the places of messages.
static urdf::ModelInterfaceSharedPtr parse_urdf_file(const std::string& path, std::string& urdf_text,
                                                     std::string& parser_text) {
  static std::mutex mutex;  // console_bridge's handler is global
  std::lock_guard<std::mutex> lock(mutex);
  CaptureHandler capture;
  console_bridge::useOutputHandler(&capture);
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  urdf_text = ss.str();
  urdf::ModelInterfaceSharedPtr model;
  if (in) model = urdf::parseURDF(urdf_text);
  console_bridge::restorePreviousOutputHandler();
  parser_text = capture.text_;
  return model;
}

// One URDF joint below a link placed at X_WL (the zero configuration).
static Joint urdf_joint(const urdf::Joint& joint, const SE3& X_WL, const std::string& path,
                        const std::string& urdf_text, DiagnosticSink& sink) {
  Joint j;
  j.name = joint.name;
  j.type = joint_type(joint.type);
  j.parent_link = joint.parent_link_name;
  j.child_link = joint.child_link_name;
  j.X_PJ = to_se3(joint.parent_to_joint_origin_transform);
  j.X_WJ = X_WL * j.X_PJ;
  j.axis_J = Vec3(joint.axis.x, joint.axis.y, joint.axis.z);
  // urdfdom takes `<axis xyz="0 0 0"/>` as given; a moving joint without a direction would silently become
  // another joint downstream, so it is refused here.
  const bool moving = j.type == "revolute" || j.type == "continuous" || j.type == "prismatic" || j.type == "planar";
  if (moving && !(j.axis_J.norm() > 0 && j.axis_J.allFinite())) {
    sink.error(joint_location(path, urdf_text, j.name),
               "joint '" + j.name + "' (" + j.type + "): its axis is zero; give a direction, e.g. <axis xyz=\"0 0 1\"/>");
  } else if (j.axis_J.norm() > 0) {
    j.axis_J.normalize();
  }
  if (joint.limits) {
    if (j.type == "revolute" || j.type == "prismatic") {
      j.lower = joint.limits->lower;
      j.upper = joint.limits->upper;
    }
    j.effort = joint.limits->effort;
    j.velocity = joint.limits->velocity;
  }
  return j;
}

Assembly read_urdf(const std::string& path, const ImportOptions& options, DiagnosticSink& sink) {
  Assembly out;
  std::string parser_text, urdf_text;
  const urdf::ModelInterfaceSharedPtr model = parse_urdf_file(path, urdf_text, parser_text);
  // Names and titles go on into YAML, JSON and SVG, all UTF-8 (common/utf8.hpp).
  if (const std::optional<size_t> bad = first_invalid_utf8(urdf_text)) {
    sink.error(source_loc_at(path, urdf_text, *bad),
               "not UTF-8 text: " + utf8_problem(urdf_text, *bad) + "; save the URDF as UTF-8");
    return out;
  }
  if (!model) {
    // TinyXML, urdfdom's parser, stops at a document type declaration and then finds no <robot>: name it.
    if (const size_t dtd = urdf_text.find("<!DOCTYPE"); dtd != std::string::npos) {
      sink.error(source_loc_at(path, urdf_text, dtd),
                 "a document type declaration (<!DOCTYPE ...>) is not read in a "
                 "URDF (urdfdom's XML parser stops there); remove it, with any "
                 "entities it declares");
      return out;
    }
    sink.error({path}, "cannot read the URDF" + (parser_text.empty() ? std::string() : " (urdfdom: " + parser_text + ")"));
    return out;
  }
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) {
    sink.error({path}, "the URDF has no root link");
    return out;
  }
  std::set<std::string> used;
  auto add_geometry = [&](const std::string& link, const std::string& role, int index, int count,
                          const urdf::GeometrySharedPtr& geom, const urdf::Pose& origin, const SE3& X_WL) {
    if (!geom) return;
    std::string base = link + "/" + role + (count > 1 ? std::to_string(index) : "");
    const SE3 X_WG = X_WL * to_se3(origin);
    Assembly sub;
    Vec3 s = Vec3::Ones();
    std::string file = path;
    switch (geom->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*geom);
        sub.parts.push_back({});
        sub.parts.back().mesh = make_box(Vec3(b.dim.x, b.dim.y, b.dim.z));
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(*geom);
        sub.parts.push_back({});
        sub.parts.back().mesh = make_cylinder(c.radius, c.length, 64);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& c = static_cast<const urdf::Sphere&>(*geom);
        sub.parts.push_back({});
        sub.parts.back().mesh = make_sphere(c.radius, 64);
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(*geom);
        file = resolve_urdf_uri(m.filename, path, options);
        if (file.empty()) {
          sink.error({path}, "link '" + link + "': " + role + " mesh '" + m.filename + "' not found" +
                                 (m.filename.rfind("package://", 0) == 0
                                      ? " (looked in the URDF's ancestor folders; give the package folder with --package NAME=DIR)"
                                      : ""));
          return;
        }
        const int errors_before = sink.error_count();
        sub = read_geometry_file(file, options, sink);
        if (sink.error_count() > errors_before)
          sink.error({path}, "link '" + link + "': " + role + " mesh '" + m.filename + "' could not be read (see above)");
        s = Vec3(m.scale.x, m.scale.y, m.scale.z);
        break;
      }
      default: return;
    }
    const bool uniform = std::abs(s.x() - s.y()) <= 1e-12 * std::abs(s.x()) && std::abs(s.x() - s.z()) <= 1e-12 * std::abs(s.x());
    for (auto& p : sub.parts) {
      Part part = std::move(p);
      std::string name = sub.parts.size() == 1 ? base : base + "/" + part.name;
      for (int k = 2; used.count(name); ++k) name = base + "#" + std::to_string(k);
      used.insert(name);
      part.name = name;
      part.source_file = file;
      part.urdf_link = link;
      part.role = role;
      if (uniform || part.X_WP.R.isIdentity(1e-12)) {  // p_L = X_LG (s .* (X_FP (sp .* p)))
        SE3 X_GP = part.X_WP;
        X_GP.p = s.cwiseProduct(X_GP.p);
        part.scale = s.cwiseProduct(part.scale);
        part.X_WP = X_WG * X_GP;
      } else {  // non-uniform scale of a rotated node: bake it into the vertices
        for (int v = 0; v < part.mesh.n_vertices(); ++v)
          part.mesh.V.row(v) = s.cwiseProduct(part.X_WP.act(part.scale.cwiseProduct(part.mesh.V.row(v).transpose()))).transpose();
        part.scale.setOnes();
        part.X_WP = X_WG;
      }
      out.parts.push_back(std::move(part));
    }
  };

  std::function<void(const urdf::LinkConstSharedPtr&, const SE3&, int)> visit =
      [&](const urdf::LinkConstSharedPtr& link, const SE3& X_WL, int depth) {
        if (depth > 1000) return;
        out.frames.push_back({link->name, X_WL, path});
        if (link->inertial) {
          const SE3 X_WI = X_WL * to_se3(link->inertial->origin);
          Mat3 I;
          const auto& in = *link->inertial;
          I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
          out.inertials.push_back({link->name, in.mass, X_WI.p, X_WI.R * I * X_WI.R.transpose()});
        }
        if (options.urdf_geometry != UrdfGeometry::Collision) {
          int i = 0, n = static_cast<int>(link->visual_array.size());
          if (n == 0 && link->visual) {
            add_geometry(link->name, "visual", 0, 1, link->visual->geometry, link->visual->origin, X_WL);
          }
          for (const auto& v : link->visual_array)
            if (v) add_geometry(link->name, "visual", i++, n, v->geometry, v->origin, X_WL);
        }
        if (options.urdf_geometry != UrdfGeometry::Visual) {
          int i = 0, n = static_cast<int>(link->collision_array.size());
          if (n == 0 && link->collision)
            add_geometry(link->name, "collision", 0, 1, link->collision->geometry, link->collision->origin, X_WL);
          for (const auto& c : link->collision_array)
            if (c) add_geometry(link->name, "collision", i++, n, c->geometry, c->origin, X_WL);
        }
        for (const auto& joint : link->child_joints) {
          if (!joint) continue;
          const Joint j = urdf_joint(*joint, X_WL, path, urdf_text, sink);
          out.joints.push_back(j);
          auto child = model->getLink(joint->child_link_name);
          if (child) visit(child, j.X_WJ, depth + 1);  // zero configuration: X_WC = X_WJ
        }
      };
  visit(root, SE3::identity(), 0);
  return out;
}

}  // namespace rf::importer
