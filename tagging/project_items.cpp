// tagging/project_items.cpp — lookups over what the tagging passes have found: items by name, model points of
// items, marker frames and parts' world surfaces.
#include "tagging/project_items.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>

namespace rf::tagging {

std::string project_path(const ProjectItems& found, const std::string& p) {
  const std::filesystem::path path(p);
  return (path.is_relative() && !found.dir.empty() ? std::filesystem::path(found.dir) / path : path)
      .lexically_normal()
      .string();
}

void register_item(ProjectItems& found, PartItem item, const std::string& also_named) {
  found.items.push_back(std::move(item));
  const int k = static_cast<int>(found.items.size()) - 1;
  const PartItem& x = found.items.back();
  if (x.kind != PartItem::Kind::Ground) found.alias[x.name] = k;
  // A part or URDF link that became several items (branches, a tube between housings) names the first;
  // a joint naming it takes the one nearest its origin (find_item).
  for (const importer::Part* p : x.parts)
    for (const std::string& name : {p->name, p->urdf_link, also_named}) {
      if (name.empty()) continue;
      auto& items = found.link_items[name];
      if (std::find(items.begin(), items.end(), k) == items.end()) items.push_back(k);
      found.alias.emplace(name, k);
    }
}

std::string claim_name(ProjectItems& found, const std::string& name, const YAML::Node& at, ProjectYaml& y) {
  if (found.used_names.count(name)) y.error(at, "parts: name '" + name + "' is already used by another item");
  found.used_names.insert(name);
  return name;
}

std::vector<Vec3> world_vertices(const importer::Part& p) {
  std::vector<Vec3> V(p.mesh.n_vertices());
  for (int i = 0; i < p.mesh.n_vertices(); ++i) V[i] = p.X_WP.act(p.scale.cwiseProduct(p.mesh.V.row(i).transpose()));
  return V;
}

importer::TriMesh world_mesh(const importer::Part& p) {
  importer::TriMesh m = p.mesh;
  const std::vector<Vec3> V = world_vertices(p);
  for (int i = 0; i < m.n_vertices(); ++i) m.V.row(i) = V[i].transpose();
  return m;
}

std::pair<std::vector<Vec3>, std::vector<std::array<int, 3>>> surface_of(const PartItem& item) {
  std::vector<Vec3> V;
  std::vector<std::array<int, 3>> F;
  for (const importer::Part* p : item.parts) {
    const int base = static_cast<int>(V.size());
    const auto Vp = world_vertices(*p);
    V.insert(V.end(), Vp.begin(), Vp.end());
    for (int i = 0; i < p->mesh.n_faces(); ++i)
      F.push_back({p->mesh.F(i, 0) + base, p->mesh.F(i, 1) + base, p->mesh.F(i, 2) + base});
  }
  return {V, F};
}

std::vector<const PartItem*> separate_body_items(const ProjectItems& found, const std::string& name) {
  std::vector<const PartItem*> out;
  const auto b = found.separate_bodies.find(name);
  if (b == found.separate_bodies.end()) return out;
  for (const std::string& body : b->second)
    if (const auto l = found.link_items.find(body); l != found.link_items.end() && !l->second.empty())
      out.push_back(&found.items[static_cast<size_t>(l->second[0])]);
  return out;
}

bool refuse_separate_bodies(const ProjectItems& found, const YAML::Node& ref, const std::string& ctx, ProjectYaml& y) {
  if (!ref || !ref.IsScalar()) return false;
  const std::vector<const PartItem*> bodies = separate_body_items(found, ref.Scalar());
  if (bodies.empty()) return false;
  std::string names;
  for (const PartItem* it : bodies) names += (names.empty() ? "" : ", ") + it->name;
  y.error(ref, ctx + ": part '" + ref.Scalar() + "' is " + std::to_string(bodies.size()) +
                   " separate bodies, each a soft part of its own: name the one meant (" + names + ")");
  return true;
}

const topology::ExtractedBeam& beam_of(const ProjectItems& found, const PartItem& item) {
  return found.beams[item.beam].second;
}

const PartItem* find_item(const ProjectItems& found, const YAML::Node& ref, const std::optional<Vec3>& near) {
  if (!ref || !ref.IsScalar()) return nullptr;
  if (near)
    if (const auto l = found.link_items.find(ref.Scalar()); l != found.link_items.end() && l->second.size() > 1) {
      const PartItem* best = nullptr;
      double best_d = std::numeric_limits<double>::infinity();
      // Distance to a beam: to its stations (branches of one part share its surface); to a body: its surface.
      for (int k : l->second) {
        const PartItem& it = found.items[k];
        if (it.kind == PartItem::Kind::Beam) {
          for (const auto& st : beam_of(found, it).stations)
            if ((st.X_WS.p - *near).norm() < best_d) best_d = (st.X_WS.p - *near).norm(), best = &it;
        } else {
          for (const importer::Part* p : it.parts)
            for (const Vec3& v : world_vertices(*p))
              if ((v - *near).norm() < best_d) best_d = (v - *near).norm(), best = &it;
        }
      }
      return best;
    }
  const auto it = found.alias.find(ref.Scalar());
  return it == found.alias.end() ? nullptr : &found.items[it->second];
}

void report_unknown_part(ProjectItems& found, const YAML::Node& ref, const std::string& ctx, ProjectYaml& y) {
  if (found.left_out_names.count(ref.Scalar())) {
    found.choices.push_back(ctx + ": left out with part '" + ref.Scalar() + "', which became no beam");
    return;
  }
  std::vector<std::string> names;
  for (const auto& [k, v] : found.alias) names.push_back(k);
  const std::string guess = closest_match(ref.Scalar(), names);
  y.error(ref, ctx + ": no part '" + ref.Scalar() + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                   (names.empty() ? "; no part is selected in the parts section" : ""));
}

const importer::Frame* marker_frame(const ProjectItems& found, const YAML::Node& name, const std::string& ctx,
                                    ProjectYaml& y) {
  if (const importer::Frame* f = found.assembly.find_frame(name.Scalar())) return f;
  std::vector<std::string> names;
  for (const auto& x : found.assembly.frames) names.push_back(x.name);
  const std::string guess = closest_match(name.Scalar(), names);
  y.error(name, ctx + ": no marker frame '" + name.Scalar() + "' in the geometry" +
                    (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                    (names.empty() ? "; the geometry has no marker frames (empty nodes)" : "; markers: " + join_names(names)));
  return nullptr;
}

std::string point_of(const ProjectItems& found, const PartItem& item, const std::optional<Vec3>& x, const YAML::Node& at,
                     const std::string& ctx, ProjectYaml& y) {
  if (item.kind == PartItem::Kind::Ground) return "ground";
  if (item.kind == PartItem::Kind::Body) return item.name;
  if (!x) {
    y.error(at, ctx + ": '" + item.name + "' is a soft part: give the joint's position (position, marker, urdf or "
                      "contact) so that it can be attached at the nearer end");
    return item.name + ".start";
  }
  const auto& S = beam_of(found, item).stations;
  return item.name + ((S.front().X_WS.p - *x).norm() <= (S.back().X_WS.p - *x).norm() ? ".start" : ".end");
}

}  // namespace rf::tagging
