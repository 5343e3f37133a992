// tagging/make_beams.cpp — soft parts extracted into beams, and those beams in the model's station-by-station form.
#include "tagging/make_beams.hpp"

#include <algorithm>
#include <cmath>

#include "common/format_number.hpp"
#include "common/item_names.hpp"
#include "topology/separate_bodies.hpp"

namespace rf::tagging {
namespace {

// stations/elements and centerline of a soft entry, as extraction options; nullopt after an error.
std::optional<topology::BeamExtractionOptions> extraction_options(const YAML::Node& sel, const std::string& ctx,
                                                                  size_t n_parts, const PartMaterial& mat,
                                                                  ProjectYaml& y, const ProjectItems& found) {
  topology::BeamExtractionOptions ex;
  ex.material = {mat.E, mat.nu, mat.density};
  if (sel["stations"] && sel["elements"]) {
    y.error(sel["elements"], ctx + ": give stations or elements, not both");
    return std::nullopt;
  }
  if (sel["stations"] || sel["elements"]) {
    const YAML::Node n = sel["stations"] ? sel["stations"] : sel["elements"];
    const auto x = y.number(n, ctx + (sel["stations"] ? ": stations" : ": elements"));
    if (!x) return std::nullopt;
    const int k = static_cast<int>(*x) + (sel["stations"] ? 0 : 1);
    if (*x != std::floor(*x) || k < 2) {
      y.error(n, ctx + ": needs at least 2 stations (1 element), as a whole number");
      return std::nullopt;
    }
    if (*x > topology::BeamExtractionOptions::kMaxStations) {
      y.error(n, ctx + ": at most " + std::to_string(topology::BeamExtractionOptions::kMaxStations) +
                     " stations (each slices the whole mesh), got " + format_significant(*x, 6));
      return std::nullopt;
    }
    ex.n_stations = k;
  }
  const YAML::Node c = sel["centerline"];
  if (!c) return ex;
  if (!c.IsSequence()) {
    if (c.Scalar() == "auto") ex.method = topology::CenterlineMethod::Auto;
    else if (c.Scalar() == "fast") ex.method = topology::CenterlineMethod::FastPath;
    else if (c.Scalar() == "skeleton") ex.method = topology::CenterlineMethod::Skeleton;
    else {
      y.error(c, ctx + ": centerline must be auto, fast, skeleton or a list of points and marker names, not '" +
                     c.Scalar() + "'");
      return std::nullopt;
    }
    return ex;
  }
  topology::Centerline user;
  user.method = "user";
  user.branches.emplace_back();
  // Each point given, or a marker frame of the geometry (an empty node placed in the CAD tool).
  for (size_t k = 0; k < c.size(); ++k) {
    const std::string where = ctx + ": centerline[" + std::to_string(k) + "]";
    if (c[k].IsScalar()) {
      const importer::Frame* f = marker_frame(found, c[k], where, y);
      if (!f) return std::nullopt;
      user.branches[0].points.push_back(f->X_WF.p);
    } else if (const auto v = y.vec3(c[k], where)) {
      user.branches[0].points.push_back(*v);
    } else {
      return std::nullopt;
    }
  }
  if (user.branches[0].points.size() < 2) {
    y.error(c, ctx + ": centerline: needs at least two points");
    return std::nullopt;
  }
  if (n_parts > 1) {
    y.error(c, ctx + ": a given centerline is for a selector that matches one part");
    return std::nullopt;
  }
  ex.centerline = user;
  return ex;
}

std::string beam_choice(const importer::Part& p, const std::string& name, const topology::ExtractedPart& part,
                        const topology::ExtractedBeam& beam) {
  return "part '" + p.name + "': soft, beam '" + name + "' of " + std::to_string(beam.stations.size()) + " stations (" +
         part.method + " centerline), length " + short_number(beam.length) + " m" +
         (part.beams.size() == 1 && beam.mesh_volume > 0
              ? ", sections hold " + short_number(100.0 * beam.section_volume / beam.mesh_volume) + " % of the volume"
              : "");
}

// The beams of one extracted part (or one body of a part): named, registered, with the part's surface and the
// welds of its branches. `whole` is the part a body was separated from (nullptr for a whole part); its name
// then stands for the body's beams too.
void add_part_beams(const YAML::Node& sel, const importer::Part& p, topology::ExtractedPart& extracted,
                    const std::string& base, bool given, const importer::Part* whole, ProjectYaml& y,
                    ProjectItems& found) {
  auto& beams = extracted.beams;
  std::vector<std::string> names;
  for (size_t k = 0; k < beams.size(); ++k) {
    const std::string n = beams.size() == 1 ? base : base + "_" + std::to_string(k + 1);
    names.push_back(given ? claim_name(found, n, sel["name"], y) : unique_item_name(n, found.used_names));
  }
  const SourceLoc at = y.loc(sel);
  for (size_t k = 0; k < beams.size(); ++k) {
    PartItem it;
    it.kind = PartItem::Kind::Beam;
    it.name = names[k];
    it.parts = {&p};
    it.beam = static_cast<int>(found.beams.size());
    it.selected_at = at;
    found.choices.push_back(beam_choice(p, it.name, extracted, beams[k]));
    found.beam_specs.push_back(beam_spec(it.name, beams[k], at));
    found.beams.emplace_back(it.name, std::move(beams[k]));
    register_item(found, std::move(it), whole ? whole->name : "");
  }
  // The surface follows its beam, or all the branches of a branched part (bound across their welds).
  found.surfaces.push_back({p.name, names[0], true, world_mesh(p), beams.size() > 1 ? names : std::vector<std::string>{}});
  // Branches are welded where they meet.
  auto end_point = [&](const topology::BeamEnd& e) { return names[e.beam] + (e.at_start ? ".start" : ".end"); };
  int n_welds = 0;
  for (const auto& jn : extracted.junctions)
    for (size_t i = 1; i < jn.ends.size(); ++i) {
      model::JointSpec w;
      w.src = w.a_src = w.b_src = at;
      w.name = names[0] + "_weld_" + std::to_string(++n_welds);
      w.type = "fixed";
      w.a = end_point(jn.ends[0]);
      w.b = end_point(jn.ends[i]);
      found.welds.push_back(w);
    }
}

// topology::extract_part; with leave_out_failed_parts, a part that becomes no beam is left out (under every name
// that refers to it) with its problems, instead of failing the project.
std::optional<topology::ExtractedPart> extract_soft(const importer::Part& p, const topology::BeamExtractionOptions& ex,
                                                    const std::string& given_name, ProjectYaml& y, ProjectItems& found) {
  if (!found.leave_out_failed_parts) return topology::extract_part(p, ex, y.sink());
  DiagnosticSink part_sink;
  auto extracted = topology::extract_part(p, ex, part_sink);
  if (extracted && !part_sink.has_errors()) {
    for (const Diagnostic& d : part_sink.diagnostics()) y.sink().warning(d.loc, d.message);  // warnings only
    return extracted;
  }
  found.left_out_parts.push_back(p.name);
  for (const Diagnostic& d : part_sink.diagnostics()) found.left_out_problems.push_back(d);
  for (const std::string& name : {p.name, p.urdf_link, given_name})
    if (!name.empty()) found.left_out_names.insert(name);
  return std::nullopt;
}

}  // namespace

void make_beams(const YAML::Node& sel, const std::string& ctx, const std::vector<const importer::Part*>& parts,
                const std::optional<PartMaterial>& mat, const std::string& given_name, ProjectYaml& y,
                ProjectItems& found) {
  if (!mat) {
    y.error(sel, ctx + ": a soft part needs a material");
    return;
  }
  if (!given_name.empty() && parts.size() > 1) {
    y.error(sel["name"], ctx + ": 'name' is for a selector that matches one part; this one matches " +
                             std::to_string(parts.size()) + " (" + parts[0]->name + ", " + parts[1]->name + ", ...)");
    return;
  }
  const auto ex = extraction_options(sel, ctx, parts.size(), *mat, y, found);
  if (!ex) return;
  std::optional<Vec3> start_near;
  if (sel["start_near"]) {
    start_near = y.vec3(sel["start_near"], ctx + ": start_near");
    if (!start_near) return;
  }
  for (const importer::Part* whole : parts) {
    // Named as the user says, else after its URDF link, else after the part; branches get _1, _2, ...
    const std::string base = !given_name.empty()         ? given_name
                             : !whole->urdf_link.empty() ? whole->urdf_link
                                                         : whole->name;
    // Bodies that do not touch, cut as one beam, would be welded into one section: each is a beam of its own.
    std::vector<importer::Part> bodies = topology::separate_bodies(*whole);
    const bool several = bodies.size() > 1;
    if (several) {
      std::string names;
      for (size_t b = 0; b < bodies.size(); ++b) names += (b ? ", " : "") + base + "_" + std::to_string(b + 1);
      y.sink().warning(y.loc(sel), ctx + ": part '" + whole->name + "' holds " + std::to_string(bodies.size()) +
                                       " separate bodies (shells that do not touch): each becomes a soft part of " +
                                       "its own (beams " + names + ", largest first), not one section welding " +
                                       "them together");
    }
    for (size_t b = 0; b < bodies.size(); ++b) {
      const importer::Part* p = whole;
      if (several) {
        found.body_parts.push_back(std::move(bodies[b]));
        p = &found.body_parts.back();
        for (const std::string& name : {whole->name, whole->urdf_link})
          if (!name.empty()) found.separate_bodies[name].push_back(p->name);
      }
      auto extracted = extract_soft(*p, *ex, given_name, y, found);
      if (!extracted) continue;  // extract_part said why, naming the part (or body) and the station
      auto& beams = extracted->beams;
      // The first beam starts at the part's root; start_near may turn a single beam around.
      if (start_near && beams.size() == 1 &&
          (beams[0].stations.back().X_WS.p - *start_near).norm() <
              (beams[0].stations.front().X_WS.p - *start_near).norm())
        reverse_beam(beams[0]);
      add_part_beams(sel, *p, *extracted, several ? base + "_" + std::to_string(b + 1) : base, !given_name.empty(),
                     several ? whole : nullptr, y, found);
    }
  }
}

model::BeamSpec beam_spec(const std::string& name, const topology::ExtractedBeam& b, const SourceLoc& src) {
  model::BeamSpec spec;
  spec.src = spec.stations_src = src;
  spec.name = name;
  for (const auto& st : b.stations) {
    model::BeamStationSpec s;
    s.src = s.section.src = src;
    s.position = st.X_WS.p;
    s.z_axis = Vec3(st.X_WS.R.col(2));
    Mat6 C;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) C(i, j) = 0.5 * (st.stiffness.C(i, j) + st.stiffness.C(j, i));
    s.section.stiffness = C;
    s.section.mass_per_length = st.stiffness.M(0);
    s.section.rotary_inertia = Vec3(st.stiffness.M.tail<3>());
    // For the fibre strains and stresses of the outputs: the outline's corners in the station frame, and the
    // modulus the stiffness was made of (EA / A: the axial term does not change with the centroid's offset).
    for (const topology::Vec2& v : topology::convex_outline(st.shape)) s.section.fibres.push_back(v);
    if (st.properties.area > 0.0) s.section.modulus = st.stiffness.C(0, 0) / st.properties.area;
    spec.stations.push_back(s);
  }
  spec.elements = static_cast<int>(spec.stations.size()) - 1;
  return spec;
}

// The same beam run the other way: stations reversed, each frame turned half a turn about its z axis
// (x -> -x, y -> -y), the stiffness transformed with it (C' = T C T, T = diag(Q, Q), Q = diag(-1, -1, 1)).
void reverse_beam(topology::ExtractedBeam& b) {
  std::reverse(b.stations.begin(), b.stations.end());
  const Vec3 q(-1.0, -1.0, 1.0);
  Vec6 t;
  t << q, q;
  for (auto& st : b.stations) {
    st.s = b.length - st.s;
    st.X_WS.R = st.X_WS.R * q.asDiagonal();
    st.stiffness.C = t.asDiagonal() * st.stiffness.C * t.asDiagonal();
    for (auto& r : st.shape.regions) {
      for (auto& v : r.outer) v.x() = -v.x();
      std::reverse(r.outer.begin(), r.outer.end());  // mirrored: keep counter-clockwise
      for (auto& h : r.holes) {
        for (auto& v : h) v.x() = -v.x();
        std::reverse(h.begin(), h.end());
      }
    }
    st.properties.centroid.x() = -st.properties.centroid.x();
    st.properties.I_yz = -st.properties.I_yz;
    st.properties.principal_angle = -st.properties.principal_angle;
  }
  for (auto& br : b.centerline.branches) std::reverse(br.points.begin(), br.points.end());
}

}  // namespace rf::tagging
