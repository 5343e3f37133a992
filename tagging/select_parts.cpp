// tagging/select_parts.cpp — parts selected by name or pattern, given roles and materials, made into items.
#include "tagging/select_parts.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <map>

#include "tagging/make_beams.hpp"
#include "tagging/make_bodies.hpp"

namespace rf::tagging {
namespace {

std::optional<PartMaterial> material(const YAML::Node& ref, const YAML::Node& materials, ProjectYaml& y) {
  const std::string name = ref.Scalar();
  std::vector<std::string> known;
  if (materials && materials.IsMap())
    for (auto it = materials.begin(); it != materials.end(); ++it) known.push_back(it->first.Scalar());
  const YAML::Node m = materials && materials.IsMap() ? materials[name] : YAML::Node();
  if (!m || !m.IsMap()) {
    const std::string guess = closest_match(name, known);
    y.error(ref, "parts: unknown material '" + name + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                     (known.empty() ? "; the project has no materials section" : "; known: " + join_names(known)));
    return std::nullopt;
  }
  PartMaterial mat;
  // Values are checked in full by the model reader (materials section); here only what extraction needs.
  const auto E = m["E"] ? y.number(m["E"], "materials: " + name + ": E") : std::nullopt;
  const auto rho = m["density"] ? y.number(m["density"], "materials: " + name + ": density") : std::nullopt;
  if (!E || !rho) {
    if (!m["E"] || !m["density"]) y.error(m, "materials: " + name + ": E and density are needed for a part made of it");
    return std::nullopt;
  }
  mat.E = *E;
  mat.density = *rho;
  if (m["nu"]) {
    if (const auto nu = y.number(m["nu"], "materials: " + name + ": nu")) mat.nu = *nu;
  } else if (m["G"]) {
    if (const auto G = y.number(m["G"], "materials: " + name + ": G")) mat.nu = mat.E / (2.0 * *G) - 1.0;
  }
  return mat;
}

// The parts an entry's globs match (over part names and URDF link names). A name (no wildcard) takes its part
// or says it is taken; a pattern takes the parts that the entries above left, so that `select: '*'` can mean
// "everything else". `clash` is set when a named part is taken already.
std::vector<const importer::Part*> match_parts(const YAML::Node& sel, const std::string& ctx,
                                               const std::map<const importer::Part*, SourceLoc>& taken, bool& clash,
                                               ProjectYaml& y, const ProjectItems& found) {
  std::vector<std::string> globs, all_names;
  for (const auto& p : found.assembly.parts) all_names.push_back(p.name);
  if (sel["select"].IsSequence())
    for (size_t k = 0; k < sel["select"].size(); ++k) globs.push_back(sel["select"][k].Scalar());
  else
    globs.push_back(sel["select"].Scalar());
  std::vector<const importer::Part*> matched;
  for (const auto& glob : globs) {
    const bool wildcard = glob.find_first_of("*?[") != std::string::npos;
    const size_t before = matched.size();
    int n_taken = 0;
    for (const auto& p : found.assembly.parts) {
      if (fnmatch(glob.c_str(), p.name.c_str(), 0) != 0 &&
          (p.urdf_link.empty() || fnmatch(glob.c_str(), p.urdf_link.c_str(), 0) != 0))
        continue;
      if (std::find(matched.begin(), matched.end(), &p) != matched.end()) continue;
      if (auto it = taken.find(&p); it != taken.end()) {
        ++n_taken;
        if (wildcard) continue;
        y.error(sel["select"], ctx + ": part '" + p.name + "' is already selected at line " +
                                   std::to_string(it->second.line) + " (a part has exactly one role)");
        clash = true;
        continue;
      }
      matched.push_back(&p);
    }
    if (matched.size() == before && !clash) {
      const std::string guess = closest_match(glob, all_names);
      y.error(sel["select"], ctx + ": '" + glob + "' matches no part" +
                                 (n_taken > 0 ? " that the entries above have not selected already"
                                              : (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                                                    (all_names.empty() ? "; the project imports no geometry"
                                                                       : "; parts: " + join_names(all_names))));
    }
  }
  return matched;
}

void add_ground(const YAML::Node& sel, const std::vector<const importer::Part*>& parts, ProjectYaml& y,
                ProjectItems& found) {
  PartItem it;
  it.kind = PartItem::Kind::Ground;
  it.name = "ground";
  it.parts = parts;
  it.selected_at = y.loc(sel);
  // The ground's parts stay in place in the outputs: the deformed assembly keeps its base.
  for (const importer::Part* p : parts) found.surfaces.push_back({p->name, "ground", false, world_mesh(*p), {}});
  register_item(found, std::move(it));
}

}  // namespace

void select_parts(const YAML::Node& list, const YAML::Node& materials, ProjectYaml& y, ProjectItems& found) {
  if (!list.IsSequence()) {
    y.error(list, "parts: expected a list of part selectors");
    return;
  }
  std::map<const importer::Part*, SourceLoc> taken;
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node sel = list[i];
    const std::string ctx = "parts[" + std::to_string(i) + "]";
    if (!y.check_keys(sel, ctx, {"select", "role", "material", "name", "stations", "elements", "centerline",
                                 "start_near", "mass", "inertia"}))
      continue;
    if (!sel["select"] || !sel["role"]) {
      y.error(sel, ctx + ": missing required key '" + std::string(!sel["select"] ? "select" : "role") + "'");
      continue;
    }
    const std::string role = sel["role"].Scalar();
    if (role != "soft" && role != "rigid" && role != "ground") {
      y.error(sel["role"], ctx + ": role must be soft, rigid or ground, not '" + role + "'");
      continue;
    }
    bool clash = false;
    const std::vector<const importer::Part*> matched = match_parts(sel, ctx, taken, clash, y, found);
    for (const importer::Part* p : matched) taken[p] = y.loc(sel);
    if (clash || matched.empty()) continue;
    std::optional<PartMaterial> mat;
    if (sel["material"]) {
      mat = material(sel["material"], materials, y);
      if (!mat) continue;
    }
    const std::string given_name = sel["name"] ? sel["name"].Scalar() : "";
    if (role != "rigid")
      for (const char* k : {"mass", "inertia"})
        if (sel[k]) y.error(sel[k], ctx + ": '" + k + "' is for rigid parts");
    if (role == "soft") make_beams(sel, ctx, matched, mat, given_name, y, found);
    else if (role == "rigid") make_bodies(sel, ctx, matched, mat, given_name, y, found);
    else add_ground(sel, matched, y, found);
  }
  for (const auto& p : found.assembly.parts)
    if (!taken.count(&p))
      y.sink().warning(SourceLoc{y.file()}, "part '" + p.name + "' of " + p.source_file +
                                                " is not selected by any parts entry: left out of the model");
}

}  // namespace rf::tagging
