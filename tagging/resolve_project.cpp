// tagging/resolve_project.cpp — a project file to the explicit model: the tagging passes in order, the model
// reader over what the user wrote in the model's form, and the items made from parts merged in (see
// resolve_project.hpp).
#include "tagging/resolve_project.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "model/read_spec_yaml.hpp"
#include "tagging/import_geometry.hpp"
#include "tagging/parameters.hpp"
#include "tagging/place_joints.hpp"
#include "tagging/place_loads.hpp"
#include "tagging/place_supports.hpp"
#include "tagging/select_parts.hpp"

namespace rf::tagging {
namespace {

namespace fs = std::filesystem;

void check_top_level_keys(const YAML::Node& root, ProjectYaml& y) {
  static const std::vector<std::string> kKeys = {"title",    "parameters",   "geometry",   "materials", "parts",
                                                 "beams",    "rigid_bodies", "joints",     "supports",  "loads",
                                                 "analysis", "outputs",      "controllers"};
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (std::find(kKeys.begin(), kKeys.end(), k) != kKeys.end()) continue;
    const std::string guess = closest_match(k, kKeys);
    y.error(it->first, "unknown section '" + k + "'" +
                           (guess.empty() ? " (sections: " + join_names(kKeys) + ")" : " (did you mean '" + guess + "'?)"));
  }
}

// A copy of a map without some keys (children shared, so their marks stay).
YAML::Node without(const YAML::Node& n, const std::vector<std::string>& drop) {
  YAML::Node out(YAML::NodeType::Map);
  for (auto it = n.begin(); it != n.end(); ++it)
    if (std::find(drop.begin(), drop.end(), it->first.Scalar()) == drop.end()) out[it->first.Scalar()] = it->second;
  return out;
}

YAML::Node list_or_new(const YAML::Node& n) { return n ? n : YAML::Node(YAML::NodeType::Sequence); }

// The model's form of the supports (one per held point), and the joints that make prescribed motions.
YAML::Node supports_model_form(const YAML::Node& list, const std::vector<SupportPlacement>& placed, YAML::Node& joints) {
  YAML::Node out(YAML::NodeType::Sequence);
  for (size_t i = 0; i < placed.size(); ++i) {
    const YAML::Node s = list[i];
    const SupportPlacement& p = placed[i];
    if (p.kind == SupportPlacement::Kind::AsWritten) out.push_back(s);
    if (p.kind == SupportPlacement::Kind::Held)
      for (const auto& point : p.points) {
        YAML::Node item = without(s, {"part", "end", "inside_box", "near_plane"});
        item["point"] = point;
        out.push_back(item);
      }
    if (p.kind == SupportPlacement::Kind::Moved) {
      YAML::Node j;
      j["name"] = motion_joint_name(i);
      j["type"] = p.along == "translation" ? "prismatic" : "revolute";
      j["a"] = "ground";
      j["b"] = p.points[0];
      j["axis"] = s["axis"];
      j["motion"] = s["motion"];
      joints.push_back(j);
    }
  }
  return out;
}

YAML::Node loads_model_form(const YAML::Node& list, const std::vector<LoadPlacement>& placed) {
  YAML::Node out(YAML::NodeType::Sequence);
  for (size_t i = 0; i < placed.size(); ++i) {
    const YAML::Node l = list[i];
    const LoadPlacement& p = placed[i];
    if (p.kind == LoadPlacement::Kind::AsWritten) out.push_back(l);
    if (p.kind == LoadPlacement::Kind::OnPart) {
      YAML::Node item = without(l, {"part", "end"});
      if (!p.beam.empty()) item["beam"] = p.beam;
      else item["point"] = p.point;
      out.push_back(item);
    }
    if (p.kind == LoadPlacement::Kind::Actuation) {
      // The active stress as written exactly, with the entry's own profile (read by the model reader).
      const model::LoadSpec& a = p.actuation;
      YAML::Node act;
      act["type"] = "active_stress";
      act["beam"] = a.beam;
      YAML::Node range(YAML::NodeType::Sequence);
      range.push_back(std::to_string(a.first_station));
      range.push_back(std::to_string(a.last_station));
      act["stations"] = range;
      YAML::Node stress(YAML::NodeType::Sequence);
      for (int k = 0; k < 6; ++k) stress.push_back(exact_number(a.stress(k)));
      act["stress"] = stress;
      if (l["profile"]) act["profile"] = l["profile"];
      out.push_back(act);
    }
  }
  return out;
}

// The project's joints, supports and loads in the model's form, in place of the project's own sections.
void write_model_form(YAML::Node& root, ProjectYaml& y, ProjectItems& found) {
  if (const YAML::Node j = root["joints"]) {
    const std::vector<JointPlacement> placed = place_joints(j, y, found);
    for (size_t i = 0; i < placed.size(); ++i) apply_joint_placement(j[i], placed[i]);
  }
  add_urdf_joints(y, found);
  if (const YAML::Node s = root["supports"]) {
    const std::vector<SupportPlacement> placed = place_supports(s, y, found);
    if (s.IsSequence()) {
      YAML::Node joints = list_or_new(root["joints"]);
      const size_t n_joints = joints.IsSequence() ? joints.size() : 0;
      root["supports"] = supports_model_form(s, placed, joints);
      if (joints.IsSequence() && joints.size() > n_joints) root["joints"] = joints;
    }
  }
  if (const YAML::Node l = root["loads"]) {
    const std::vector<LoadPlacement> placed = place_loads(l, y, found);
    if (l.IsSequence()) root["loads"] = loads_model_form(l, placed);
  }
}

// Whether `s` is a name the model reader accepts for a beam or body (an identifier; '.' separates points).
bool valid_item_name(const std::string& s) {
  auto is_start = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
  auto is_rest = [&](char c) { return is_start(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-'; };
  return !s.empty() && is_start(s[0]) && std::all_of(s.begin(), s.end(), is_rest);
}

// Items made from parts join the ones the project wrote: names must be valid and unique among all of them.
void check_part_item_names(const model::Spec& spec, size_t n_user_beams, size_t n_user_bodies, DiagnosticSink& sink) {
  std::map<std::string, std::pair<std::string, int>> used;  // name -> "beams[0]", line
  auto check = [&](const std::string& list, size_t i, const std::string& name, const SourceLoc& at, bool made) {
    const std::string item = list + "[" + std::to_string(i) + "]";
    if (made && !valid_item_name(name)) {
      sink.error(at, item + " '" + name + "': name '" + name + "' (from the parts section) is not a valid name "
                                            "(letters, digits, '_' and '-', starting with a letter or '_')");
    } else if (const auto first = used.find(name); made && first != used.end()) {
      const int line = first->second.second;
      sink.error(at, item + " '" + name + "': duplicate name '" + name + "': already used by " + first->second.first +
                         (line > 0 ? " (line " + std::to_string(line) + ")" : "") +
                         "; beams and rigid bodies share one set of names");
    }
    used.emplace(name, std::make_pair(item, at.line));
  };
  for (size_t i = 0; i < spec.beams.size(); ++i) check("beams", i, spec.beams[i].name, spec.beams[i].src, i >= n_user_beams);
  for (size_t i = 0; i < spec.bodies.size(); ++i)
    check("rigid_bodies", i, spec.bodies[i].name, spec.bodies[i].src, i >= n_user_bodies);
}

// The spec read from the model's form with the items made from parts: their beams and bodies after the
// project's own, the welds and URDF joints after the project's joints (before the joints of prescribed motions).
void merge_part_items(model::Spec& spec, ProjectItems& found, size_t n_project_joints, DiagnosticSink& sink) {
  const size_t n_beams = spec.beams.size(), n_bodies = spec.bodies.size();
  for (auto& b : found.beam_specs) spec.beams.push_back(std::move(b));
  for (auto& b : found.bodies) spec.bodies.push_back(std::move(b));
  check_part_item_names(spec, n_beams, n_bodies, sink);
  std::vector<model::JointSpec> made = std::move(found.welds);
  for (auto& j : found.urdf_joints) made.push_back(std::move(j));
  const auto at = spec.joints.begin() + static_cast<std::ptrdiff_t>(std::min(n_project_joints, spec.joints.size()));
  const size_t first = static_cast<size_t>(at - spec.joints.begin());
  spec.joints.insert(at, made.begin(), made.end());
  for (size_t i = first; i < first + made.size(); ++i)
    for (size_t k = 0; k < spec.joints.size(); ++k)
      if (k != i && spec.joints[k].name == spec.joints[i].name && (k < i || k >= first + made.size())) {
        sink.error(spec.joints[i].src, "joints[" + std::to_string(i) + "]: name: duplicate joint name '" +
                                           spec.joints[i].name + "'");
        break;
      }
}

void resolve(YAML::Node& root, const ResolveOptions& options, ProjectYaml& y, ResolvedProject& out) {
  if (!root.IsMap()) {
    y.error(root, "expected the project as a map of sections (title, parameters, geometry, materials, parts, joints, "
                  "supports, loads, analysis, outputs)");
    return;
  }
  check_top_level_keys(root, y);
  out.parameters = substitute_parameters(root, y.file(), options.parameter_overrides, y.sink());
  if (y.sink().has_errors()) return;
  ProjectItems found;
  found.dir = fs::path(y.file()).parent_path().string();
  found.leave_out_failed_parts = options.leave_out_failed_parts;
  if (const YAML::Node g = root["geometry"]) import_geometry(g, y, found);
  out.input_files.push_back(y.file());
  for (const importer::Part& p : found.assembly.parts)
    if (!p.source_file.empty() &&
        std::find(out.input_files.begin(), out.input_files.end(), p.source_file) == out.input_files.end())
      out.input_files.push_back(p.source_file);
  if (const YAML::Node p = root["parts"]) select_parts(p, root["materials"], y, found);
  root.remove("geometry");
  root.remove("parts");
  if (y.sink().has_errors()) return;
  const YAML::Node joints = root["joints"];
  const size_t n_project_joints = joints && joints.IsSequence() ? joints.size() : 0;
  write_model_form(root, y, found);
  out.beams = std::move(found.beams);
  out.surfaces = std::move(found.surfaces);
  out.choices = std::move(found.choices);
  out.left_out_parts = std::move(found.left_out_parts);
  out.left_out_problems = std::move(found.left_out_problems);
  if (y.sink().has_errors()) return;
  out.spec = model::read_spec_from_node(root, y.file(), y.sink());
  merge_part_items(out.spec, found, n_project_joints, y.sink());
}

}  // namespace

ResolvedProject resolve_project_text(const std::string& yaml, const std::string& name, const ResolveOptions& options,
                                     DiagnosticSink& sink) {
  ResolvedProject out;
  out.file = name;
  out.spec.file = name;
  std::optional<YAML::Node> root = model::parse_yaml_document(yaml, name, sink, "project file");
  if (!root) return out;
  ProjectYaml y(name, sink);
  try {
    resolve(*root, options, y, out);
  } catch (const std::exception& e) {  // a yaml-cpp surprise must not escape as a crash
    sink.error(SourceLoc{name}, std::string("internal error while resolving the project: ") + e.what());
  }
  return out;
}

ResolvedProject resolve_project(const std::string& path, const ResolveOptions& options, DiagnosticSink& sink) {
  std::error_code ec;
  std::ifstream in;
  if (fs::is_regular_file(path, ec)) in.open(path, std::ios::binary);
  if (!in) {
    sink.error(SourceLoc{path}, "cannot open project file '" + path + "'" +
                                    (fs::exists(path, ec) ? "" : ": no such file"));
    ResolvedProject out;
    out.file = path;
    return out;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return resolve_project_text(text.str(), path, options, sink);
}

}  // namespace rf::tagging
