// tagging/resolve_project.cpp — a project file to the explicit model tree: geometry, parts and roles, and
// the joints, supports and loads placed on parts (tagging stage; see resolve_project.hpp).
#include "tagging/resolve_project.hpp"

#include <fnmatch.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>

#include "common/item_names.hpp"
#include "importer/import_assembly.hpp"
#include "tagging/beam_yaml.hpp"
#include "tagging/bending_actuation.hpp"
#include "tagging/contact_frame.hpp"
#include "tagging/parameters.hpp"
#include "model/read_spec_yaml.hpp"

namespace rf::tagging {
namespace {

namespace fs = std::filesystem;
using topology::Vec2;

// ----------------------------------------------------------------------------------------------------------
// Small YAML helpers. Generated nodes carry no mark; user nodes keep theirs.

std::vector<Vec3> world_vertices(const importer::Part& p) {
  std::vector<Vec3> V(p.mesh.n_vertices());
  for (int i = 0; i < p.mesh.n_vertices(); ++i) V[i] = p.X_WP.act(p.scale.cwiseProduct(p.mesh.V.row(i).transpose()));
  return V;
}
std::vector<std::array<int, 3>> faces(const importer::Part& p) {
  std::vector<std::array<int, 3>> F(p.mesh.n_faces());
  for (int i = 0; i < p.mesh.n_faces(); ++i) F[i] = {p.mesh.F(i, 0), p.mesh.F(i, 1), p.mesh.F(i, 2)};
  return F;
}

// What a part became: a beam, a rigid body or a piece of the ground.
struct Item {
  enum class Kind { Beam, Body, Ground } kind = Kind::Body;
  std::string name;                          // model item name ("ground" for the ground)
  std::vector<const importer::Part*> parts;
  int beam = -1;                             // index in Project::beams
  SourceLoc selected_at;
};

class Resolver {
 public:
  Resolver(std::string file, std::string dir, DiagnosticSink& sink, ResolvedProject& out)
      : file_(file), dir_(std::move(dir)), sink_(sink), out_(out), y_(std::move(file), sink) {}

  void run(YAML::Node& root, const ResolveOptions& options) {
    if (!root.IsMap()) {
      error(root, "expected the project as a map of sections (title, parameters, geometry, materials, parts, joints, "
                  "supports, loads, analysis, outputs)");
      return;
    }
    check_top_level_keys(root);
    leave_out_failed_ = options.leave_out_failed_parts;
    out_.parameters = substitute_parameters(root, file_, options.parameter_overrides, sink_);
    if (sink_.has_errors()) return;
    if (const YAML::Node g = root["geometry"]) read_geometry(g);
    if (const YAML::Node p = root["parts"]) read_parts(p, root["materials"]);
    root.remove("geometry");
    root.remove("parts");
    if (sink_.has_errors()) return;
    append_items(root);
    if (const YAML::Node j = root["joints"]) resolve_joints(j);
    add_urdf_joints(root);
    if (const YAML::Node s = root["supports"]) root["supports"] = resolve_supports(s, root);
    if (const YAML::Node l = root["loads"]) root["loads"] = resolve_loads(l);
  }

 private:
  // --- messages -----------------------------------------------------------------------------------------
  SourceLoc loc(const YAML::Node& n) const { return y_.loc(n); }
  void error(const YAML::Node& at, const std::string& msg) { y_.error(at, msg); }
  void warning(const YAML::Node& at, const std::string& msg) { y_.warning(at, msg); }

  void check_top_level_keys(const YAML::Node& root) {
    static const std::vector<std::string> kKeys = {"title",  "parameters", "geometry", "materials", "parts",
                                                   "beams",  "rigid_bodies", "joints", "supports", "loads",
                                                   "analysis", "outputs"};
    for (auto it = root.begin(); it != root.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (std::find(kKeys.begin(), kKeys.end(), k) != kKeys.end()) continue;
      const std::string guess = closest_match(k, kKeys);
      error(it->first, "unknown section '" + k + "'" +
                           (guess.empty() ? " (sections: " + join_names(kKeys) + ")" : " (did you mean '" + guess + "'?)"));
    }
  }

  // Reads a map's keys against a list; reports unknown ones with a suggestion.
  bool check_keys(const YAML::Node& n, const std::string& ctx, const std::vector<std::string>& known) {
    return y_.check_keys(n, ctx, known);
  }
  std::optional<double> number(const YAML::Node& n, const std::string& label) { return y_.number(n, label); }
  std::optional<Vec3> vec3(const YAML::Node& n, const std::string& label) { return y_.vec3(n, label); }

  // --- geometry -----------------------------------------------------------------------------------------
  void read_geometry(const YAML::Node& g) {
    std::vector<YAML::Node> entries;
    if (g.IsSequence())
      for (size_t i = 0; i < g.size(); ++i) entries.push_back(g[i]);
    else
      entries.push_back(g);
    for (const YAML::Node& e : entries) {
      importer::ImportOptions io;
      io.urdf_geometry = importer::UrdfGeometry::Visual;
      io.density = 1000.0;  // rescaled to each part's material below
      std::string path;
      if (e.IsScalar()) {
        path = e.Scalar();
      } else {
        if (!check_keys(e, "geometry", {"file", "unit", "urdf_geometry", "packages", "deflection"})) continue;
        if (!e["file"]) {
          error(e, "geometry: missing required key 'file'");
          continue;
        }
        path = e["file"].Scalar();
        if (const YAML::Node u = e["unit"]) {
          static const std::map<std::string, double> kUnits = {{"m", 1.0}, {"mm", 1e-3}, {"cm", 1e-2}, {"in", 0.0254}};
          if (auto it = kUnits.find(u.Scalar()); it != kUnits.end()) {
            io.unit = it->second;
          } else {
            const auto x = number(u, "geometry: unit (m, mm, cm, in or metres per file unit)");
            if (!x) continue;
            if (!(*x > 0)) {
              error(u, "geometry: unit must be positive");
              continue;
            }
            io.unit = *x;
          }
        }
        if (const YAML::Node ug = e["urdf_geometry"]) {
          const std::string s = ug.Scalar();
          if (s == "visual") io.urdf_geometry = importer::UrdfGeometry::Visual;
          else if (s == "collision") io.urdf_geometry = importer::UrdfGeometry::Collision;
          else {
            error(ug, "geometry: urdf_geometry must be visual or collision, not '" + s + "'");
            continue;
          }
        }
        if (const YAML::Node pk = e["packages"]) {
          if (!pk.IsMap()) {
            error(pk, "geometry: packages: expected a map of package names to folders");
            continue;
          }
          for (auto it = pk.begin(); it != pk.end(); ++it) io.package_dirs[it->first.Scalar()] = absolute(it->second.Scalar());
        }
        if (const YAML::Node d = e["deflection"]) {
          const auto x = number(d, "geometry: deflection");
          if (!x) continue;
          io.step_linear_deflection = *x;
        }
      }
      const std::string full = absolute(path);
      if (!fs::exists(full)) {
        error(e.IsMap() ? e["file"] : e, "geometry: no such file '" + path + "' (looked for " + full + ")");
        continue;
      }
      importer::Assembly a = importer::import_assembly(full, io, sink_);
      for (auto& p : a.parts) {
        if (const importer::Part* other = assembly_.find_part(p.name))
          error(e, "geometry: part name '" + p.name + "' of " + path + " is also a part of " + other->source_file +
                       "; part names must be unique across the project's geometry");
        assembly_.parts.push_back(std::move(p));
      }
      for (auto& f : a.frames) assembly_.frames.push_back(std::move(f));
      for (auto& j : a.joints) assembly_.joints.push_back(std::move(j));
      for (auto& i : a.inertials) assembly_.inertials.push_back(std::move(i));
    }
  }
  std::string absolute(const std::string& p) const {
    const fs::path path(p);
    return (path.is_relative() && !dir_.empty() ? fs::path(dir_) / path : path).lexically_normal().string();
  }

  // --- parts --------------------------------------------------------------------------------------------
  struct Material {
    double E = 0, nu = 0.3, density = 0;
  };
  std::optional<Material> material(const YAML::Node& ref, const YAML::Node& materials) {
    const std::string name = ref.Scalar();
    std::vector<std::string> known;
    if (materials && materials.IsMap())
      for (auto it = materials.begin(); it != materials.end(); ++it) known.push_back(it->first.Scalar());
    const YAML::Node m = materials && materials.IsMap() ? materials[name] : YAML::Node();
    if (!m || !m.IsMap()) {
      const std::string guess = closest_match(name, known);
      error(ref, "parts: unknown material '" + name + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                     (known.empty() ? "; the project has no materials section" : "; known: " + join_names(known)));
      return std::nullopt;
    }
    Material mat;
    // Values are checked in full by the model reader (materials section); here only what extraction needs.
    const auto E = m["E"] ? number(m["E"], "materials: " + name + ": E") : std::nullopt;
    const auto rho = m["density"] ? number(m["density"], "materials: " + name + ": density") : std::nullopt;
    if (!E || !rho) {
      if (!m["E"] || !m["density"]) error(m, "materials: " + name + ": E and density are needed for a part made of it");
      return std::nullopt;
    }
    mat.E = *E;
    mat.density = *rho;
    if (m["nu"]) {
      if (const auto nu = number(m["nu"], "materials: " + name + ": nu")) mat.nu = *nu;
    } else if (m["G"]) {
      if (const auto G = number(m["G"], "materials: " + name + ": G")) mat.nu = mat.E / (2.0 * *G) - 1.0;
    }
    return mat;
  }

  void read_parts(const YAML::Node& list, const YAML::Node& materials) {
    if (!list.IsSequence()) {
      error(list, "parts: expected a list of part selectors");
      return;
    }
    std::map<const importer::Part*, SourceLoc> taken;
    std::vector<std::string> all_names;
    for (const auto& p : assembly_.parts) all_names.push_back(p.name);
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node sel = list[i];
      const std::string ctx = "parts[" + std::to_string(i) + "]";
      if (!check_keys(sel, ctx, {"select", "role", "material", "name", "stations", "elements", "centerline", "start_near", "mass",
                           "inertia"}))
        continue;
      if (!sel["select"] || !sel["role"]) {
        error(sel, ctx + ": missing required key '" + std::string(!sel["select"] ? "select" : "role") + "'");
        continue;
      }
      const std::string role = sel["role"].Scalar();
      if (role != "soft" && role != "rigid" && role != "ground") {
        error(sel["role"], ctx + ": role must be soft, rigid or ground, not '" + role + "'");
        continue;
      }
      // Globs over part names (and URDF link names).
      std::vector<std::string> globs;
      if (sel["select"].IsSequence())
        for (size_t k = 0; k < sel["select"].size(); ++k) globs.push_back(sel["select"][k].Scalar());
      else
        globs.push_back(sel["select"].Scalar());
      // A name (no wildcard) takes its part or says it is taken; a pattern takes the parts that the entries
      // above left, so that `select: '*'` can mean "everything else".
      std::vector<const importer::Part*> matched;
      bool clash = false;
      for (const auto& glob : globs) {
        const bool wildcard = glob.find_first_of("*?[") != std::string::npos;
        size_t before = matched.size();
        int n_taken = 0;
        for (const auto& p : assembly_.parts) {
          if (fnmatch(glob.c_str(), p.name.c_str(), 0) != 0 &&
              (p.urdf_link.empty() || fnmatch(glob.c_str(), p.urdf_link.c_str(), 0) != 0))
            continue;
          if (std::find(matched.begin(), matched.end(), &p) != matched.end()) continue;
          if (auto it = taken.find(&p); it != taken.end()) {
            ++n_taken;
            if (wildcard) continue;
            error(sel["select"], ctx + ": part '" + p.name + "' is already selected at line " +
                                     std::to_string(it->second.line) + " (a part has exactly one role)");
            clash = true;
            continue;
          }
          matched.push_back(&p);
        }
        if (matched.size() == before && !clash) {
          const std::string guess = closest_match(glob, all_names);
          error(sel["select"], ctx + ": '" + glob + "' matches no part" +
                                   (n_taken > 0 ? " that the entries above have not selected already"
                                                : (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                                                      (all_names.empty() ? "; the project imports no geometry"
                                                                         : "; parts: " + join_names(all_names))));
        }
      }
      for (const importer::Part* p : matched) taken[p] = loc(sel);
      if (clash || matched.empty()) continue;
      std::optional<Material> mat;
      if (sel["material"]) {
        mat = material(sel["material"], materials);
        if (!mat) continue;
      }
      const std::string given_name = sel["name"] ? sel["name"].Scalar() : "";
      if (role != "rigid")
        for (const char* k : {"mass", "inertia"})
          if (sel[k]) error(sel[k], ctx + ": '" + k + "' is for rigid parts");
      if (role == "soft") add_soft(sel, ctx, matched, mat, given_name);
      else if (role == "rigid") add_rigid(sel, ctx, matched, mat, given_name);
      else add_ground(sel, matched);
    }
    for (const auto& p : assembly_.parts)
      if (!taken.count(&p))
        sink_.warning(SourceLoc{file_}, "part '" + p.name + "' of " + p.source_file +
                                            " is not selected by any parts entry: left out of the model");
  }

  void add_soft(const YAML::Node& sel, const std::string& ctx, const std::vector<const importer::Part*>& parts,
                const std::optional<Material>& mat, const std::string& given_name) {
    if (!mat) {
      error(sel, ctx + ": a soft part needs a material");
      return;
    }
    if (!given_name.empty() && parts.size() > 1) {
      error(sel["name"], ctx + ": 'name' is for a selector that matches one part; this one matches " +
                             std::to_string(parts.size()) + " (" + parts[0]->name + ", " + parts[1]->name + ", ...)");
      return;
    }
    topology::BeamExtractionOptions ex;
    ex.material = {mat->E, mat->nu, mat->density};
    if (sel["stations"] && sel["elements"]) {
      error(sel["elements"], ctx + ": give stations or elements, not both");
      return;
    }
    if (sel["stations"] || sel["elements"]) {
      const YAML::Node n = sel["stations"] ? sel["stations"] : sel["elements"];
      const auto x = number(n, ctx + (sel["stations"] ? ": stations" : ": elements"));
      if (!x) return;
      const int k = static_cast<int>(*x) + (sel["stations"] ? 0 : 1);
      if (*x != std::floor(*x) || k < 2) {
        error(n, ctx + ": needs at least 2 stations (1 element), as a whole number");
        return;
      }
      ex.n_stations = k;
    }
    if (const YAML::Node c = sel["centerline"]) {
      if (c.IsSequence()) {
        topology::Centerline user;
        user.method = "user";
        user.branches.emplace_back();
        // Each point given, or a marker frame of the geometry (an empty node placed in the CAD tool).
        for (size_t k = 0; k < c.size(); ++k) {
          const std::string where = ctx + ": centerline[" + std::to_string(k) + "]";
          if (c[k].IsScalar()) {
            const importer::Frame* f = marker_frame(c[k], where);
            if (!f) return;
            user.branches[0].points.push_back(f->X_WF.p);
          } else if (const auto v = vec3(c[k], where)) {
            user.branches[0].points.push_back(*v);
          } else {
            return;
          }
        }
        if (user.branches[0].points.size() < 2) {
          error(c, ctx + ": centerline: needs at least two points");
          return;
        }
        if (parts.size() > 1) {
          error(c, ctx + ": a given centerline is for a selector that matches one part");
          return;
        }
        ex.centerline = user;
      } else if (c.Scalar() == "auto") {
        ex.method = topology::CenterlineMethod::Auto;
      } else if (c.Scalar() == "fast") {
        ex.method = topology::CenterlineMethod::FastPath;
      } else if (c.Scalar() == "skeleton") {
        ex.method = topology::CenterlineMethod::Skeleton;
      } else {
        error(c, ctx + ": centerline must be auto, fast, skeleton or a list of points and marker names, not '" +
                     c.Scalar() + "'");
        return;
      }
    }
    std::optional<Vec3> start_near;
    if (sel["start_near"]) {
      start_near = vec3(sel["start_near"], ctx + ": start_near");
      if (!start_near) return;
    }
    for (const importer::Part* p : parts) {
      auto extracted = extract_soft(*p, ex, given_name);
      if (!extracted) continue;  // extract_part said why, naming the part and the station
      auto& beams = extracted->beams;
      // The first beam starts at the part's root; start_near may turn a single beam around.
      if (start_near && beams.size() == 1 &&
          (beams[0].stations.back().X_WS.p - *start_near).norm() < (beams[0].stations.front().X_WS.p - *start_near).norm())
        reverse_beam(beams[0]);
      // Named as the user says, else after its URDF link, else after the part; branches get _1, _2, ...
      const std::string base = !given_name.empty()      ? given_name
                               : !p->urdf_link.empty() ? p->urdf_link
                                                       : p->name;
      std::vector<std::string> names;
      for (size_t k = 0; k < beams.size(); ++k) {
        const std::string n = beams.size() == 1 ? base : base + "_" + std::to_string(k + 1);
        names.push_back(!given_name.empty() ? claim(n, sel["name"]) : unique_item_name(n, used_));
      }
      for (size_t k = 0; k < beams.size(); ++k) {
        auto& beam = beams[k];
        Item it;
        it.kind = Item::Kind::Beam;
        it.name = names[k];
        it.parts = {p};
        it.beam = static_cast<int>(out_.beams.size());
        it.selected_at = loc(sel);
        out_.choices.push_back("part '" + p->name + "': soft, beam '" + it.name + "' of " +
                               std::to_string(beam.stations.size()) + " stations (" + extracted->method +
                               " centerline), length " + short_number(beam.length) + " m" +
                               (beams.size() == 1 && beam.mesh_volume > 0
                                    ? ", sections hold " + short_number(100.0 * beam.section_volume / beam.mesh_volume) +
                                          " % of the volume"
                                    : ""));
        out_.beams.emplace_back(it.name, std::move(beam));
        register_item(std::move(it));
      }
      // The surface follows its beam, or all the branches of a branched part (bound across their welds).
      out_.surfaces.push_back({p->name, names[0], true, world_mesh(*p), beams.size() > 1 ? names : std::vector<std::string>{}});
      // Branches are welded where they meet.
      auto end_point = [&](const topology::BeamEnd& e) { return names[e.beam] + (e.at_start ? ".start" : ".end"); };
      int n_welds = 0;
      for (const auto& jn : extracted->junctions)
        for (size_t i = 1; i < jn.ends.size(); ++i) {
          YAML::Node w;
          w["name"] = names[0] + "_weld_" + std::to_string(++n_welds);
          w["type"] = "fixed";
          w["a"] = end_point(jn.ends[0]);
          w["b"] = end_point(jn.ends[i]);
          welds_.push_back(w);
        }
    }
  }


  // topology::extract_part; with leave_out_failed_parts, a part that becomes no beam is left out (under every
  // name that refers to it) with its problems, instead of failing the project.
  std::optional<topology::ExtractedPart> extract_soft(const importer::Part& p, const topology::BeamExtractionOptions& ex,
                                                      const std::string& given_name) {
    if (!leave_out_failed_) return topology::extract_part(p, ex, sink_);
    DiagnosticSink part_sink;
    auto extracted = topology::extract_part(p, ex, part_sink);
    if (extracted && !part_sink.has_errors()) {
      for (const Diagnostic& d : part_sink.diagnostics()) sink_.warning(d.loc, d.message);  // warnings only
      return extracted;
    }
    out_.left_out_parts.push_back(p.name);
    for (const Diagnostic& d : part_sink.diagnostics()) out_.left_out_problems.push_back(d);
    for (const std::string& name : {p.name, p.urdf_link, given_name})
      if (!name.empty()) left_out_names_.insert(name);
    return std::nullopt;
  }

  void add_rigid(const YAML::Node& sel, const std::string& ctx, const std::vector<const importer::Part*>& parts,
                 const std::optional<Material>& mat, const std::string& given_name) {
    // One body per selector name, else per URDF link, else per part.
    std::vector<std::pair<std::string, std::vector<const importer::Part*>>> groups;
    for (const importer::Part* p : parts) {
      const std::string key = !given_name.empty() ? given_name : !p->urdf_link.empty() ? p->urdf_link : p->name;
      auto g = std::find_if(groups.begin(), groups.end(), [&](const auto& x) { return x.first == key; });
      if (g == groups.end()) groups.push_back({key, {p}});
      else g->second.push_back(p);
    }
    for (auto& [key, members] : groups) {
      Item it;
      it.kind = Item::Kind::Body;
      it.name = !given_name.empty() ? claim(given_name, sel["name"]) : unique_item_name(key, used_);
      it.parts = members;
      it.selected_at = loc(sel);
      // Mass: the URDF link's inertial when the selector gives no material, else the meshes with the material.
      const importer::LinkInertial* urdf = nullptr;
      if (!mat && !members[0]->urdf_link.empty())
        for (const auto& in : assembly_.inertials)
          if (in.link == members[0]->urdf_link) urdf = &in;
      double mass = 0.0;
      Vec3 com = Vec3::Zero();
      Mat3 I = Mat3::Zero();
      std::string source;
      if (urdf) {
        mass = urdf->mass;
        com = urdf->com_W;
        I = urdf->I_com_W;
        source = "the URDF inertial of link '" + urdf->link + "'";
      } else if (!mat && !sel["mass"]) {
        error(sel, ctx + ": rigid part '" + members[0]->name + "' needs a material, a mass, or a URDF link inertial");
        continue;
      } else {
        std::vector<const importer::MassProperties*> mp;
        for (const importer::Part* p : members) {
          if (!p->mass) {
            error(sel, ctx + ": rigid part '" + p->name + "' has no mass properties (its surface is not closed: " +
                           std::to_string(p->repair.n_boundary_edges) + " boundary edges)");
            mp.clear();
            break;
          }
          mp.push_back(&*p->mass);
        }
        if (mp.empty()) continue;
        const double scale = mat ? mat->density / 1000.0 : 1.0;  // imported at 1000 kg/m^3; a given mass rescales
        for (const auto* m : mp) {
          mass += scale * m->mass;
          com += scale * m->mass * m->com_W;
        }
        com /= mass;
        for (const auto* m : mp) {  // parallel axis theorem to the common centre of gravity
          const Vec3 d = m->com_W - com;
          I += scale * (m->I_com_W + m->mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
        }
        source = std::to_string(members.size()) + " closed surface" + (members.size() > 1 ? "s" : "") + " (" +
                 mp[0]->method + ")" + (mat ? " at " + short_number(mat->density) + " kg/m^3" : "");
      }
      if (!(mass > 0)) {
        error(sel, ctx + ": rigid body '" + it.name + "' has no mass (" + source + ")");
        continue;
      }
      // Given values win over the geometry's: a mass scales the inertia with it (as another density would);
      // an inertia [Ixx, Iyy, Izz] is taken about the centre of gravity in world axes.
      if (sel["mass"]) {
        const auto m = number(sel["mass"], ctx + ": mass");
        if (!m || !(*m > 0)) {
          if (m) error(sel["mass"], ctx + ": mass must be positive");
          continue;
        }
        I *= *m / mass;
        mass = *m;
        source += ", mass given";
      }
      std::optional<Vec3> given_inertia;
      if (sel["inertia"]) {
        given_inertia = vec3(sel["inertia"], ctx + ": inertia");
        if (!given_inertia) continue;
        source += ", inertia given";
      }
      // Principal axes, right-handed (world axes for a given inertia).
      const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (I + I.transpose()));
      Mat3 R = given_inertia ? Mat3::Identity() : Mat3(eig.eigenvectors());
      if (R.determinant() < 0) R.col(2) *= -1.0;
      const Quat q(R);
      YAML::Node body;
      body["name"] = it.name;
      body["mass"] = number_node(mass);
      body["inertia"] = vec_node(given_inertia ? *given_inertia : Vec3(eig.eigenvalues().cwiseMax(1e-30)));
      body["position"] = vec_node(com);
      YAML::Node quat(YAML::NodeType::Sequence);
      for (double c : {q.w(), q.x(), q.y(), q.z()}) quat.push_back(exact_number(c));
      quat.SetStyle(YAML::EmitterStyle::Flow);
      body["orientation"] = quat;
      bodies_.push_back(body);
      out_.choices.push_back("rigid body '" + it.name + "': mass " + short_number(mass) + " kg at " + fmt_vec(com) +
                             " from " + source);
      for (const importer::Part* p : members) out_.surfaces.push_back({p->name, it.name, false, world_mesh(*p)});
      register_item(std::move(it));
    }
  }

  void add_ground(const YAML::Node& sel, const std::vector<const importer::Part*>& parts) {
    Item it;
    it.kind = Item::Kind::Ground;
    it.name = "ground";
    it.parts = parts;
    it.selected_at = loc(sel);
    // The ground's parts stay in place in the outputs: the deformed assembly keeps its base.
    for (const importer::Part* p : parts) out_.surfaces.push_back({p->name, "ground", false, world_mesh(*p)});
    register_item(std::move(it));
  }

  std::string claim(const std::string& name, const YAML::Node& at) {
    if (used_.count(name)) error(at, "parts: name '" + name + "' is already used by another item");
    used_.insert(name);
    return name;
  }

  void register_item(Item it) {
    items_.push_back(std::move(it));
    const int k = static_cast<int>(items_.size()) - 1;
    const Item& x = items_.back();
    if (x.kind != Item::Kind::Ground) alias_[x.name] = k;
    // A part or URDF link that became several items (branches, a tube between housings) names the first;
    // a joint naming it takes the one nearest its origin (find_item).
    for (const importer::Part* p : x.parts)
      for (const std::string& name : {p->name, p->urdf_link}) {
        if (name.empty()) continue;
        auto& items = link_items_[name];
        if (std::find(items.begin(), items.end(), k) == items.end()) items.push_back(k);
        alias_.emplace(name, k);
      }
  }

  static importer::TriMesh world_mesh(const importer::Part& p) {
    importer::TriMesh m = p.mesh;
    const std::vector<Vec3> V = world_vertices(p);
    for (int i = 0; i < m.n_vertices(); ++i) m.V.row(i) = V[i].transpose();
    return m;
  }

  void append_items(YAML::Node& root) {
    if (!out_.beams.empty()) {
      YAML::Node beams = root["beams"] ? root["beams"] : YAML::Node(YAML::NodeType::Sequence);
      for (const auto& [name, b] : out_.beams) beams.push_back(beam_node(name, b));
      root["beams"] = beams;
    }
    if (!welds_.empty()) {
      YAML::Node joints = root["joints"] ? root["joints"] : YAML::Node(YAML::NodeType::Sequence);
      for (const auto& w : welds_) joints.push_back(w);
      root["joints"] = joints;
    }
    if (!bodies_.empty()) {
      YAML::Node bodies = root["rigid_bodies"] ? root["rigid_bodies"] : YAML::Node(YAML::NodeType::Sequence);
      for (const auto& b : bodies_) bodies.push_back(b);
      root["rigid_bodies"] = bodies;
    }
  }


  // --- references to parts ------------------------------------------------------------------------------
  // The item a name stands for. A URDF link whose parts became several items (a soft tube and the rigid
  // housings at its ends) stands for the one nearest `near` (a joint's origin), when given.
  // The geometry's marker frame named by `name`, or an error with the nearest name and the list.
  const importer::Frame* marker_frame(const YAML::Node& name, const std::string& ctx) {
    const importer::Frame* f = assembly_.find_frame(name.Scalar());
    if (f) return f;
    std::vector<std::string> names;
    for (const auto& x : assembly_.frames) names.push_back(x.name);
    const std::string guess = closest_match(name.Scalar(), names);
    error(name, ctx + ": no marker frame '" + name.Scalar() + "' in the geometry" +
                    (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                    (names.empty() ? "; the geometry has no marker frames (empty nodes)" : "; markers: " + join_names(names)));
    return nullptr;
  }

  const Item* find_item(const YAML::Node& ref, const std::optional<Vec3>& near = std::nullopt) const {
    if (!ref || !ref.IsScalar()) return nullptr;
    if (near)
      if (const auto l = link_items_.find(ref.Scalar()); l != link_items_.end() && l->second.size() > 1) {
        const Item* best = nullptr;
        double best_d = std::numeric_limits<double>::infinity();
        // Distance to a beam: to its stations (branches of one part share its surface); to a body: its surface.
        for (int k : l->second) {
          const Item& it = items_[k];
          if (it.kind == Item::Kind::Beam) {
            for (const auto& st : beam_of(it).stations)
              if ((st.X_WS.p - *near).norm() < best_d) best_d = (st.X_WS.p - *near).norm(), best = &it;
          } else {
            for (const importer::Part* p : it.parts)
              for (const Vec3& v : world_vertices(*p))
                if ((v - *near).norm() < best_d) best_d = (v - *near).norm(), best = &it;
          }
        }
        return best;
      }
    const auto it = alias_.find(ref.Scalar());
    return it == alias_.end() ? nullptr : &items_[it->second];
  }
  const topology::ExtractedBeam& beam_of(const Item& it) const { return out_.beams[it.beam].second; }

  // The end of a beam nearest to `x`.
  std::string nearest_end(const Item& it, const Vec3& x) const {
    const auto& S = beam_of(it).stations;
    return it.name + ((S.front().X_WS.p - x).norm() <= (S.back().X_WS.p - x).norm() ? ".start" : ".end");
  }

  // A point of the model for an item at `x` (a joint's place).
  std::string point_of(const Item& it, const std::optional<Vec3>& x, const YAML::Node& at, const std::string& ctx) {
    if (it.kind == Item::Kind::Ground) return "ground";
    if (it.kind == Item::Kind::Body) return it.name;
    if (!x) {
      error(at, ctx + ": '" + it.name + "' is a soft part: give the joint's position (position, marker, urdf or "
                      "contact) so that it can be attached at the nearer end");
      return it.name + ".start";
    }
    return nearest_end(it, *x);
  }

  std::pair<std::vector<Vec3>, Triangles> surface_of(const Item& it) const {
    std::vector<Vec3> V;
    Triangles F;
    for (const importer::Part* p : it.parts) {
      const int base = static_cast<int>(V.size());
      const auto Vp = world_vertices(*p);
      V.insert(V.end(), Vp.begin(), Vp.end());
      for (const auto& f : faces(*p)) F.push_back({f[0] + base, f[1] + base, f[2] + base});
    }
    return {V, F};
  }

  // --- joints -------------------------------------------------------------------------------------------
  void resolve_joints(const YAML::Node& list) {
    if (!list.IsSequence()) return;  // the model reader reports it
    for (size_t i = 0; i < list.size(); ++i) {
      YAML::Node j = list[i];
      if (!j.IsMap()) continue;
      std::string ctx = "joints[" + std::to_string(i) + "]";
      if (j["name"]) ctx += " '" + j["name"].Scalar() + "'";
      std::optional<Vec3> position, axis, x_axis;
      if (j["position"]) position = vec3(j["position"], ctx + ": position");
      if (j["axis"]) axis = vec3(j["axis"], ctx + ": axis");
      std::string frame_from;
      int sources = 0;
      for (const char* k : {"marker", "urdf", "contact"}) sources += j[k] ? 1 : 0;
      if (sources > 1 || (sources == 1 && j["position"])) {
        error(j, ctx + ": give the joint frame one way: position (and axis), marker, urdf or contact");
        continue;
      }
      // A project joint named after a URDF joint, with no frame of its own, is that joint.
      if (sources == 0 && !j["position"] && j["name"] && find_urdf_joint(j["name"].Scalar()) && !j["a"] && !j["b"])
        j["urdf"] = j["name"].Scalar();
      if (const YAML::Node u = j["urdf"]) {
        const importer::Joint* uj = find_urdf_joint(u.Scalar());
        if (!uj) {
          std::vector<std::string> names;
          for (const auto& x : assembly_.joints) names.push_back(x.name);
          const std::string guess = closest_match(u.Scalar(), names);
          error(u, ctx + ": no URDF joint '" + u.Scalar() + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                       (names.empty() ? "; the project's geometry has no URDF joints" : ""));
          continue;
        }
        referenced_urdf_.insert(uj->name);
        fill_from_urdf(j, *uj, ctx);
        position = uj->X_WJ.p;
        if (!axis && uj->axis_J.norm() > 0) axis = (uj->X_WJ.R * uj->axis_J).normalized();
        frame_from = "URDF joint '" + uj->name + "'";
        j.remove("urdf");
      } else if (const YAML::Node m = j["marker"]) {
        const importer::Frame* f = marker_frame(m, ctx);
        if (!f) continue;
        position = f->X_WF.p;
        if (!axis) axis = f->X_WF.R.col(2);
        if (!j["x_axis"]) x_axis = f->X_WF.R.col(0);
        frame_from = "marker '" + f->name + "'";
        j.remove("marker");
      } else if (const YAML::Node c = j["contact"]) {
        const Item* a = find_item(j["a"]);
        const Item* b = find_item(j["b"]);
        if (!a || !b) {
          error(c, ctx + ": contact needs parts as a and b (the joint is placed where their surfaces meet)");
          continue;
        }
        const auto [Va, Fa] = surface_of(*a);
        const auto [Vb, Fb] = surface_of(*b);
        const ContactFrame cf = find_contact_frame(Va, Fa, Vb, Fb);
        if (cf.n_region_vertices == 0) {
          error(c, ctx + ": parts '" + j["a"].Scalar() + "' and '" + j["b"].Scalar() + "' have no closest region");
          continue;
        }
        position = cf.position;
        const std::string type = j["type"] ? j["type"].Scalar() : "";
        const bool needs_axis = type == "revolute" || type == "prismatic" || type == "cylindrical" || type == "planar";
        if (!axis && needs_axis) {
          if (!cf.axis) {
            error(c, ctx + ": the contact region of '" + j["a"].Scalar() + "' and '" + j["b"].Scalar() +
                         "' is not cylindrical enough to infer an axis (quality " + short_number(cf.axis_quality) +
                         "); give 'axis'");
            continue;
          }
          axis = *cf.axis;
        }
        frame_from = "contact of '" + j["a"].Scalar() + "' and '" + j["b"].Scalar() + "' (gap " + short_number(cf.gap) +
                     " m, " + std::to_string(cf.n_region_vertices) + " vertices" +
                     (cf.axis && !j["axis"] ? ", cylinder axis inferred" : "") + ")";
        j.remove("contact");
      }
      if (position) j["position"] = vec_node(*position);
      if (axis && (frame_from.size() || !j["axis"])) j["axis"] = vec_node(*axis);
      if (x_axis) j["x_axis"] = vec_node(*x_axis);
      for (const char* side : {"a", "b"}) {
        const YAML::Node ref = j[side];
        if (const Item* it = find_item(ref, position)) j[side] = point_of(*it, position, ref, ctx);
      }
      if (!frame_from.empty())
        out_.choices.push_back(ctx + ": frame from " + frame_from + ", origin " + fmt_vec(*position) +
                               (axis ? ", axis " + fmt_vec(*axis) : ""));
    }
  }

  const importer::Joint* find_urdf_joint(const std::string& name) const {
    for (const auto& j : assembly_.joints)
      if (j.name == name) return &j;
    return nullptr;
  }

  // Type, a and b from the URDF joint unless the project gives them.
  void fill_from_urdf(YAML::Node& j, const importer::Joint& uj, const std::string& ctx) {
    if (!j["type"]) {
      const std::string t = uj.type == "continuous" ? "revolute" : uj.type;
      if (t != "revolute" && t != "prismatic" && t != "fixed" && t != "planar")
        error(j, ctx + ": URDF joint '" + uj.name + "' is " + uj.type + "; give the joint's type");
      j["type"] = t;
    }
    if (!j["a"]) j["a"] = uj.parent_link;
    if (!j["b"]) j["b"] = uj.child_link;
  }

  void add_urdf_joints(YAML::Node& root) {
    if (assembly_.joints.empty()) return;
    YAML::Node list = root["joints"] ? root["joints"] : YAML::Node(YAML::NodeType::Sequence);
    bool added = false;
    for (const auto& uj : assembly_.joints) {
      if (referenced_urdf_.count(uj.name)) continue;
      const auto pa = alias_.find(uj.parent_link), pb = alias_.find(uj.child_link);
      if (pa == alias_.end() || pb == alias_.end()) {
        sink_.warning(SourceLoc{file_}, "URDF joint '" + uj.name + "' left out: link '" +
                                            (pa == alias_.end() ? uj.parent_link : uj.child_link) +
                                            "' is not selected as a part");
        continue;
      }
      if (uj.type == "floating") {
        sink_.warning(SourceLoc{file_}, "URDF joint '" + uj.name + "' is floating: left out (the bodies move freely)");
        continue;
      }
      YAML::Node j;
      j["name"] = uj.name;
      fill_from_urdf(j, uj, "URDF joint '" + uj.name + "'");
      const Vec3 x = uj.X_WJ.p;
      j["a"] = point_of(*find_item(YAML::Node(uj.parent_link), x), x, j, "URDF joint '" + uj.name + "'");
      j["b"] = point_of(*find_item(YAML::Node(uj.child_link), x), x, j, "URDF joint '" + uj.name + "'");
      j["position"] = vec_node(x);
      if (uj.axis_J.norm() > 0) j["axis"] = vec_node((uj.X_WJ.R * uj.axis_J).normalized());  // none for fixed
      list.push_back(j);
      added = true;
      out_.choices.push_back("URDF joint '" + uj.name + "': " + j["type"].Scalar() + " between " + j["a"].Scalar() +
                             " and " + j["b"].Scalar() + " at " + fmt_vec(x));
    }
    if (added) root["joints"] = list;
  }

  // --- supports -----------------------------------------------------------------------------------------
  // Station indices of beam `it` whose centerline point passes `inside`.
  template <class Pred>
  std::vector<int> stations_where(const Item& it, Pred inside) const {
    std::vector<int> k;
    const auto& S = beam_of(it).stations;
    for (size_t i = 0; i < S.size(); ++i)
      if (inside(S[i].X_WS.p)) k.push_back(static_cast<int>(i));
    return k;
  }
  template <class Pred>
  bool any_vertex(const Item& it, Pred inside) const {
    for (const importer::Part* p : it.parts)
      for (const Vec3& v : world_vertices(*p))
        if (inside(v)) return true;
    return false;
  }

  // The free ends of a soft part's beams but the first one's start (the root): an unbranched part's end, a
  // branched one's tips, in the order of its beams.
  std::vector<std::string> tips_of(const Item& it) const {
    std::vector<std::string> points;
    const importer::Part* part = it.parts[0];
    bool root = true;
    for (int k : link_items_.at(part->name)) {
      const Item& beam = items_[k];
      if (beam.kind != Item::Kind::Beam || beam.parts[0] != part) continue;
      const auto& branches = beam_of(beam).centerline.branches;
      const bool start_free = branches.empty() || branches[0].start_junction < 0;
      const bool end_free = branches.empty() || branches[0].end_junction < 0;
      if (start_free && !root) points.push_back(beam.name + ".start");
      if (end_free) points.push_back(beam.name + ".end");
      root = false;
    }
    return points;
  }

  // A copy of a map without some keys (children shared, so their marks stay).
  static YAML::Node without(const YAML::Node& n, const std::vector<std::string>& drop) {
    YAML::Node out(YAML::NodeType::Map);
    for (auto it = n.begin(); it != n.end(); ++it)
      if (std::find(drop.begin(), drop.end(), it->first.Scalar()) == drop.end()) out[it->first.Scalar()] = it->second;
    return out;
  }

  YAML::Node resolve_supports(const YAML::Node& list, YAML::Node& root) {
    if (!list.IsSequence()) return list;
    YAML::Node out(YAML::NodeType::Sequence);
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node s = list[i];
      const std::string ctx = "supports[" + std::to_string(i) + "]";
      if (!s.IsMap() || !s["part"]) {
        out.push_back(s);
        continue;
      }
      if (!check_keys(s, ctx, {"part", "end", "inside_box", "near_plane", "type", "motion", "axis", "along"})) continue;
      const Item* it = find_item(s["part"]);
      if (!it) {
        unknown_part(s["part"], ctx);
        continue;
      }
      if (s["point"]) error(s["point"], ctx + ": give 'part' or 'point', not both");
      int forms = (s["end"] ? 1 : 0) + (s["inside_box"] ? 1 : 0) + (s["near_plane"] ? 1 : 0);
      if (forms > 1) {
        error(s, ctx + ": give one of end, inside_box, near_plane");
        continue;
      }
      if (it->kind == Item::Kind::Ground) {
        error(s["part"], ctx + ": part '" + s["part"].Scalar() + "' is ground: it is fixed already");
        continue;
      }
      std::function<bool(const Vec3&)> inside;
      std::string where;
      if (const YAML::Node box = s["inside_box"]) {
        if (!check_keys(box, ctx + ": inside_box", {"min", "max"}) || !box["min"] || !box["max"]) {
          if (box.IsMap()) error(box, ctx + ": inside_box needs min and max");
          continue;
        }
        const auto lo = vec3(box["min"], ctx + ": inside_box: min"), hi = vec3(box["max"], ctx + ": inside_box: max");
        if (!lo || !hi) continue;
        inside = [lo = *lo, hi = *hi](const Vec3& x) { return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all(); };
        where = "inside the box " + fmt_vec(*lo) + " to " + fmt_vec(*hi);
      } else if (const YAML::Node pl = s["near_plane"]) {
        if (!check_keys(pl, ctx + ": near_plane", {"point", "normal", "distance"}) || !pl["point"] || !pl["normal"] ||
            !pl["distance"]) {
          if (pl.IsMap()) error(pl, ctx + ": near_plane needs point, normal and distance");
          continue;
        }
        const auto p0 = vec3(pl["point"], ctx + ": near_plane: point");
        const auto nrm = vec3(pl["normal"], ctx + ": near_plane: normal");
        const auto d = number(pl["distance"], ctx + ": near_plane: distance");
        if (!p0 || !nrm || !d) continue;
        if (nrm->norm() == 0 || *d < 0) {
          error(pl, ctx + ": near_plane: the normal must be nonzero and the distance not negative");
          continue;
        }
        inside = [p0 = *p0, n = nrm->normalized(), d = *d](const Vec3& x) { return std::abs(n.dot(x - p0)) <= d; };
        where = "within " + short_number(*d) + " m of the plane through " + fmt_vec(*p0);
      }
      std::vector<std::string> points;
      if (it->kind == Item::Kind::Body) {
        if (s["end"]) {
          error(s["end"], ctx + ": 'end' is for soft parts; '" + it->name + "' is rigid");
          continue;
        }
        if (inside && !any_vertex(*it, inside)) {
          error(s, ctx + ": no point of rigid part '" + s["part"].Scalar() + "' lies " + where);
          continue;
        }
        points.push_back(it->name);
      } else if (const YAML::Node e = s["end"]) {
        if (e.Scalar() != "start" && e.Scalar() != "end" && e.Scalar() != "tips") {
          error(e, ctx + ": end must be start, end or tips, not '" + e.Scalar() + "'");
          continue;
        }
        points = e.Scalar() == "tips" ? tips_of(*it) : std::vector<std::string>{it->name + "." + e.Scalar()};
      } else if (inside) {
        for (int k : stations_where(*it, inside)) points.push_back(it->name + "." + std::to_string(k));
        if (points.empty()) {
          const auto& S = beam_of(*it).stations;
          error(s, ctx + ": no station of soft part '" + s["part"].Scalar() + "' lies " + where + " (its stations run from " +
                       fmt_vec(S.front().X_WS.p) + " to " + fmt_vec(S.back().X_WS.p) + ")");
          continue;
        }
        out_.choices.push_back(ctx + ": " + std::to_string(points.size()) + " station(s) of '" + it->name + "' " + where);
      } else {
        error(s, ctx + ": '" + s["part"].Scalar() + "' is a soft part: say where to hold it (end: start|end, "
                       "inside_box or near_plane)");
        continue;
      }
      if (s["motion"]) {
        // Prescribed motion: a driven joint to the ground that holds every other direction.
        if (points.size() != 1 || !s["axis"]) {
          error(s, ctx + ": a prescribed motion moves one point (a rigid part, or a soft part's end) along or about "
                         "an 'axis'");
          continue;
        }
        const std::string along = s["along"] ? s["along"].Scalar() : "translation";
        if (along != "translation" && along != "rotation") {
          error(s["along"], ctx + ": along must be translation or rotation, not '" + along + "'");
          continue;
        }
        if (s["type"]) {
          error(s["type"], ctx + ": 'type' is for held points; a prescribed motion holds all but its own direction");
          continue;
        }
        YAML::Node j;
        j["name"] = "move_" + std::to_string(i);
        j["type"] = along == "translation" ? "prismatic" : "revolute";
        j["a"] = "ground";
        j["b"] = points[0];
        j["axis"] = s["axis"];
        j["motion"] = s["motion"];
        YAML::Node joints = root["joints"] ? root["joints"] : YAML::Node(YAML::NodeType::Sequence);
        joints.push_back(j);
        root["joints"] = joints;
        out_.choices.push_back(ctx + ": prescribed " + along + " of " + points[0] + " (joint 'move_" + std::to_string(i) +
                               "' to the ground)");
        continue;
      }
      if (s["axis"] || s["along"]) {
        error(s["axis"] ? s["axis"] : s["along"], ctx + ": 'axis' and 'along' go with 'motion'");
        continue;
      }
      for (const auto& p : points) {
        YAML::Node item = without(s, {"part", "end", "inside_box", "near_plane"});
        item["point"] = p;
        out.push_back(item);
      }
    }
    return out;
  }

  void unknown_part(const YAML::Node& ref, const std::string& ctx) {
    if (left_out_names_.count(ref.Scalar())) {
      out_.choices.push_back(ctx + ": left out with part '" + ref.Scalar() + "', which became no beam");
      return;
    }
    std::vector<std::string> names;
    for (const auto& [k, v] : alias_) names.push_back(k);
    const std::string guess = closest_match(ref.Scalar(), names);
    error(ref, ctx + ": no part '" + ref.Scalar() + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                   (names.empty() ? "; no part is selected in the parts section" : ""));
  }

  // --- loads --------------------------------------------------------------------------------------------
  YAML::Node resolve_loads(const YAML::Node& list) {
    if (!list.IsSequence()) return list;
    YAML::Node out(YAML::NodeType::Sequence);
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node l = list[i];
      const std::string ctx = "loads[" + std::to_string(i) + "]";
      const std::string type = l.IsMap() && l["type"] ? l["type"].Scalar() : "";
      if (type == "bending_actuation") {
        bending_actuation(l, ctx, out);
        continue;
      }
      if (!l.IsMap() || !l["part"]) {
        out.push_back(l);
        continue;
      }
      const Item* it = find_item(l["part"]);
      if (!it) {
        unknown_part(l["part"], ctx);
        continue;
      }
      if (it->kind == Item::Kind::Ground) {
        error(l["part"], ctx + ": part '" + l["part"].Scalar() + "' is ground: a load on it does nothing");
        continue;
      }
      YAML::Node item = without(l, {"part", "end"});
      if (type == "distributed_force" || type == "distributed_moment") {
        if (it->kind != Item::Kind::Beam) {
          error(l["part"], ctx + ": a " + type + " load acts along a soft part; '" + it->name + "' is rigid");
          continue;
        }
        item["beam"] = it->name;
      } else if (type == "force" || type == "moment") {
        if (it->kind == Item::Kind::Body) {
          item["point"] = it->name;
        } else {
          const std::string end = l["end"] ? l["end"].Scalar() : "";
          if (end != "start" && end != "end") {
            error(l["end"] ? l["end"] : l, ctx + ": a load on soft part '" + it->name + "' needs end: start or end");
            continue;
          }
          item["point"] = it->name + "." + end;
        }
      } else {
        error(l["part"], ctx + ": 'part' is not allowed for a " + (type.empty() ? std::string("load without a type") : type + " load"));
        continue;
      }
      out.push_back(item);
    }
    return out;
  }

  void bending_actuation(const YAML::Node& l, const std::string& ctx, YAML::Node& out) {
    if (!check_keys(l, ctx, {"type", "part", "moment", "pressure", "chamber_area", "lever_arm", "from", "to", "profile",
                             "axial_force"}))
      return;
    if (!l["part"]) {
      error(l, ctx + ": bending_actuation needs 'part' (the soft part it bends)");
      return;
    }
    const Item* it = find_item(l["part"]);
    if (!it) {
      unknown_part(l["part"], ctx);
      return;
    }
    if (it->kind != Item::Kind::Beam) {
      error(l["part"], ctx + ": bending_actuation acts on a soft part; '" + l["part"].Scalar() + "' is not one");
      return;
    }
    if (auto load = resolve_bending_actuation(l, ctx, it->name, beam_of(*it), y_, out_.choices)) out.push_back(*load);
  }

  std::string file_, dir_;
  DiagnosticSink& sink_;
  ResolvedProject& out_;
  ProjectYaml y_;
  importer::Assembly assembly_;
  std::vector<Item> items_;
  std::map<std::string, int> alias_;
  std::map<std::string, std::vector<int>> link_items_;  // part or URDF link -> the items it became
  std::set<std::string> used_;
  bool leave_out_failed_ = false;
  std::set<std::string> left_out_names_;  // names of the soft parts left out (leave_out_failed_parts)
  std::set<std::string> referenced_urdf_;
  std::vector<YAML::Node> bodies_;
  std::vector<YAML::Node> welds_;  // fixed joints between the branches of branched soft parts
};

}  // namespace

ResolvedProject resolve_project_text(const std::string& yaml, const std::string& name, const ResolveOptions& options,
                                     DiagnosticSink& sink) {
  ResolvedProject out;
  out.file = name;
  std::optional<YAML::Node> root = model::parse_yaml_document(yaml, name, sink, "project file");
  if (!root) return out;
  const std::string dir = fs::path(name).parent_path().string();
  Resolver resolver(name, dir, sink, out);
  try {
    resolver.run(*root, options);
  } catch (const std::exception& e) {  // a yaml-cpp surprise must not escape as a crash
    sink.error(SourceLoc{name}, std::string("internal error while resolving the project: ") + e.what());
  }
  out.model = *root;
  if (!sink.has_errors()) out.spec = model::read_spec_from_node(out.model, name, sink);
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

namespace {
// Profile tables (`file:` in a table or spline profile) are relative to the file that names them.
void rebase_files(YAML::Node n, const fs::path& from, const fs::path& to) {
  if (n.IsMap()) {
    if (n["file"] && n["file"].IsScalar() && n["type"]) {
      const fs::path f(n["file"].Scalar());
      if (f.is_relative()) n["file"] = fs::relative(fs::absolute(from / f), fs::absolute(to)).string();
    }
    for (auto it = n.begin(); it != n.end(); ++it) rebase_files(it->second, from, to);
  } else if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i) rebase_files(n[i], from, to);
  }
}
}  // namespace

std::string emit_model(const ResolvedProject& project, const std::string& out_dir) {
  YAML::Node model = YAML::Clone(project.model);
  rebase_files(model, fs::path(project.file).parent_path(), fs::path(out_dir));
  YAML::Emitter e;
  e.SetIndent(2);
  e << YAML::Comment("Written by `rodforge build " + fs::path(project.file).filename().string() +
                     "`: the project resolved into an explicit model (rodforge solve runs it; edit freely)")
    << YAML::Newline << model;
  return std::string(e.c_str()) + "\n";
}

}  // namespace rf::tagging
