// model/read_surfaces.cpp — the CAD surfaces a model carries (`surfaces:`), each bound to a beam, to the
// beams of a branched soft part, to a rigid body or to the ground.
#include <algorithm>
#include <filesystem>
#include <map>

#include "common/item_names.hpp"
#include "common/regular_file.hpp"
#include "model/model_keys.hpp"
#include "model/read_items.hpp"

namespace rf::model::detail {

// `surfaces:` item: {name, mesh, beam | beams | body} (beams: the branches of one soft part; body: ground for a
// static part). The mesh must exist (relative to the model file's folder);
// the beam or body name is checked against this file's items in read_model, once they are all read.
SurfaceSpec read_surface(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx) {
  SurfaceSpec sur;
  sur.src = at;
  MapReader m(r, n, at, ctx, kSurfaceKeys);
  if (!m.valid()) return sur;
  if (const auto name = m.string("name")) {
    sur.name = *name;
    if (name->empty()) r.error(m.value_loc("name"), m.label("name") + " must not be empty");
    if (name->size() > kMaxItemNameLength)
      r.error(m.value_loc("name"), m.label("name") + " is " + std::to_string(name->size()) +
                                       " characters long; names are at most " + std::to_string(kMaxItemNameLength) +
                                       " (the surface's mesh file is named after it)");
  }
  if (const auto mesh = m.string("mesh")) {
    sur.mesh = *mesh;
    sur.mesh_src = m.value_loc("mesh");
    std::filesystem::path file(*mesh);
    if (file.is_relative() && !r.file.empty()) file = std::filesystem::path(r.file).parent_path() / file;
    if (mesh->empty())
      r.error(sur.mesh_src, m.label("mesh") + " must name a mesh file");
    else if (const std::string problem = regular_file_problem(file); !problem.empty())
      r.error(sur.mesh_src, m.label("mesh") + ": cannot read '" + file.string() + "': " + problem +
                                " (relative paths are taken from the model file's folder)");
  }
  const int n_targets = m.has("beam") + m.has("beams") + m.has("body");
  if (n_targets > 1) {
    const char* second = m.has("beam") && m.has("beams") ? "beams" : "body";
    m.not_allowed(second, std::string("together with '") + (m.has("beam") ? "beam" : "beams") +
                              "' (a surface is bound to one beam, to the beams of one branched part, or to one "
                              "rigid body)");
  } else if (n_targets == 0) {
    m.missing("beam', 'beams' or 'body", " (the beam a soft part is skinned onto, the beams a branched soft part "
                                         "became, the rigid body a rigid part moves with, or 'ground' for a part "
                                         "that stays in place)");
  } else if (m.has("beams")) {
    sur.target_src = m.value_loc("beams");
    const YAML::Node list = m.value("beams");
    if (!list.IsSequence() || list.size() == 0) {
      r.error(sur.target_src, m.label("beams") + ": expected a non-empty list of beam names (the branches of one "
                                                 "soft part), got " + (list.IsSequence() ? "an empty list" : describe(list)));
    } else {
      for (size_t i = 0; i < list.size(); ++i) {
        const YAML::Node b = list[i];
        const SourceLoc b_at = r.value_loc(b, sur.target_src);
        const std::string label = m.label("beams") + "[" + std::to_string(i) + "]";
        const auto name = read_ref(r, b, b_at, label, "a beam name");
        if (!name) continue;
        if (std::find(sur.beams.begin(), sur.beams.end(), *name) != sur.beams.end()) {
          r.error(b_at, label + ": beam '" + *name + "' is listed twice");
          continue;
        }
        sur.beams.push_back(*name);
        sur.beams_src.push_back(b_at);
      }
    }
  } else if (m.has("beam")) {
    if (const auto b = m.ref("beam", "a beam name")) sur.beam = *b, sur.target_src = m.value_loc("beam");
  } else {
    if (const auto b = m.ref("body", "a rigid body name or 'ground'")) sur.body = *b, sur.target_src = m.value_loc("body");
  }
  return sur;
}

void check_surface_targets(Reader& r, const Spec& spec) {
  std::vector<std::string> beams, bodies;
  for (const auto& b : spec.beams) beams.push_back(b.name);
  for (const auto& b : spec.bodies) bodies.push_back(b.name);
  auto has = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  std::map<std::string, size_t> beam_surface;
  for (size_t i = 0; i < spec.surfaces.size(); ++i) {
    const SurfaceSpec& s = spec.surfaces[i];
    const std::string ctx = "surfaces[" + std::to_string(i) + "]" + (s.name.empty() ? "" : " '" + s.name + "'");
    if (s.on_ground()) continue;  // the ground, as in joints' 'a: ground'
    const bool to_beam = s.body.empty();
    // Targets with their places: one beam, each of `beams`, or one body.
    std::vector<std::pair<std::string, SourceLoc>> targets;
    if (!s.beams.empty())
      for (size_t k = 0; k < s.beams.size(); ++k) targets.emplace_back(s.beams[k], s.beams_src[k]);
    else if (!(to_beam ? s.beam : s.body).empty())
      targets.emplace_back(to_beam ? s.beam : s.body, s.target_src);
    const auto& own = to_beam ? beams : bodies;
    const auto& other = to_beam ? bodies : beams;
    for (const auto& [target, at] : targets) {
      if (has(own, target)) {
        if (to_beam) {
          const auto [it, first] = beam_surface.emplace(target, i);
          if (!first)
            r.error(at, ctx + ": beam '" + target + "' already carries surfaces[" + std::to_string(it->second) +
                            "]; a beam is skinned with one soft part");
        }
        continue;
      }
      if (has(other, target)) {
        r.error(at, ctx + ": '" + target + "' is a " + (to_beam ? "rigid body" : "beam") + ", not a " +
                        (to_beam ? "beam (write 'body: " : "rigid body (write 'beam: ") + target + "')");
        continue;
      }
      const std::string guess = closest_match(target, own);
      r.error(at, ctx + ": unknown " + (to_beam ? "beam" : "rigid body") + " '" + target + "'" +
                      (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                      (own.empty() ? std::string("; the model has no ") + (to_beam ? "beams" : "rigid bodies")
                                   : "; known: " + join(own)));
    }
  }
}

}  // namespace rf::model::detail
