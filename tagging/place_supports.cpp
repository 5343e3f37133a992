// tagging/place_supports.cpp — supports on parts resolved into model points, and prescribed motions.
#include "tagging/place_supports.hpp"

#include <cmath>
#include <functional>

namespace rf::tagging {
namespace {

using Region = std::function<bool(const Vec3&)>;

// The region of an entry's inside_box or near_plane (with words for messages); false after an error. An entry
// with neither leaves `inside` empty.
bool read_region(const YAML::Node& s, const std::string& ctx, Region& inside, std::string& where, ProjectYaml& y) {
  if (const YAML::Node box = s["inside_box"]) {
    if (!y.check_keys(box, ctx + ": inside_box", {"min", "max"}) || !box["min"] || !box["max"]) {
      if (box.IsMap()) y.error(box, ctx + ": inside_box needs min and max");
      return false;
    }
    const auto lo = y.vec3(box["min"], ctx + ": inside_box: min"), hi = y.vec3(box["max"], ctx + ": inside_box: max");
    if (!lo || !hi) return false;
    inside = [lo = *lo, hi = *hi](const Vec3& x) { return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all(); };
    where = "inside the box " + fmt_vec(*lo) + " to " + fmt_vec(*hi);
  } else if (const YAML::Node pl = s["near_plane"]) {
    if (!y.check_keys(pl, ctx + ": near_plane", {"point", "normal", "distance"}) || !pl["point"] || !pl["normal"] ||
        !pl["distance"]) {
      if (pl.IsMap()) y.error(pl, ctx + ": near_plane needs point, normal and distance");
      return false;
    }
    const auto p0 = y.vec3(pl["point"], ctx + ": near_plane: point");
    const auto nrm = y.vec3(pl["normal"], ctx + ": near_plane: normal");
    const auto d = y.number(pl["distance"], ctx + ": near_plane: distance");
    if (!p0 || !nrm || !d) return false;
    if (nrm->norm() == 0 || *d < 0) {
      y.error(pl, ctx + ": near_plane: the normal must be nonzero and the distance not negative");
      return false;
    }
    inside = [p0 = *p0, n = nrm->normalized(), d = *d](const Vec3& x) { return std::abs(n.dot(x - p0)) <= d; };
    where = "within " + short_number(*d) + " m of the plane through " + fmt_vec(*p0);
  }
  return true;
}

// The free ends of a soft part's beams but the first one's start (the root): an unbranched part's end, a branched
// one's tips, in the order of its beams.
std::vector<std::string> tips_of(const ProjectItems& found, const PartItem& it) {
  std::vector<std::string> points;
  const importer::Part* part = it.parts[0];
  bool root = true;
  for (int k : found.link_items.at(part->name)) {
    const PartItem& beam = found.items[static_cast<size_t>(k)];
    if (beam.kind != PartItem::Kind::Beam || beam.parts[0] != part) continue;
    const auto& branches = beam_of(found, beam).centerline.branches;
    const bool start_free = branches.empty() || branches[0].start_junction < 0;
    const bool end_free = branches.empty() || branches[0].end_junction < 0;
    if (start_free && !root) points.push_back(beam.name + ".start");
    if (end_free) points.push_back(beam.name + ".end");
    root = false;
  }
  return points;
}

bool any_vertex(const PartItem& it, const Region& inside) {
  for (const importer::Part* p : it.parts)
    for (const Vec3& v : world_vertices(*p))
      if (inside(v)) return true;
  return false;
}

// The model points an entry holds on item `it`; empty after an error.
std::vector<std::string> held_points(const YAML::Node& s, const std::string& ctx, const PartItem& it,
                                     const Region& inside, const std::string& where, ProjectYaml& y,
                                     ProjectItems& found) {
  if (it.kind == PartItem::Kind::Body) {
    if (s["end"]) {
      y.error(s["end"], ctx + ": 'end' is for soft parts; '" + it.name + "' is rigid");
      return {};
    }
    if (inside && !any_vertex(it, inside)) {
      y.error(s, ctx + ": no point of rigid part '" + s["part"].Scalar() + "' lies " + where);
      return {};
    }
    return {it.name};
  }
  if (const YAML::Node e = s["end"]) {
    if (e.Scalar() != "start" && e.Scalar() != "end" && e.Scalar() != "tips") {
      y.error(e, ctx + ": end must be start, end or tips, not '" + e.Scalar() + "'");
      return {};
    }
    if (e.Scalar() == "tips") return tips_of(found, it);
    return {it.name + "." + e.Scalar()};
  }
  if (!inside) {
    y.error(s, ctx + ": '" + s["part"].Scalar() + "' is a soft part: say where to hold it (end: start|end, "
                     "inside_box or near_plane)");
    return {};
  }
  std::vector<std::string> points;
  const auto& S = beam_of(found, it).stations;
  for (size_t k = 0; k < S.size(); ++k)
    if (inside(S[k].X_WS.p)) points.push_back(it.name + "." + std::to_string(k));
  if (points.empty()) {
    y.error(s, ctx + ": no station of soft part '" + s["part"].Scalar() + "' lies " + where + " (its stations run from " +
                   fmt_vec(S.front().X_WS.p) + " to " + fmt_vec(S.back().X_WS.p) + ")");
    return {};
  }
  found.choices.push_back(ctx + ": " + std::to_string(points.size()) + " station(s) of '" + it.name + "' " + where);
  return points;
}

// A prescribed motion: a driven joint to the ground that holds every other direction. Failed after an error.
SupportPlacement moved(const YAML::Node& s, const std::string& ctx, size_t index, std::vector<std::string> points,
                       ProjectYaml& y, ProjectItems& found) {
  if (points.size() != 1 || !s["axis"]) {
    y.error(s, ctx + ": a prescribed motion moves one point (a rigid part, or a soft part's end) along or about "
                     "an 'axis'");
    return {SupportPlacement::Kind::Failed, {}, {}};
  }
  const std::string along = s["along"] ? s["along"].Scalar() : "translation";
  if (along != "translation" && along != "rotation") {
    y.error(s["along"], ctx + ": along must be translation or rotation, not '" + along + "'");
    return {SupportPlacement::Kind::Failed, {}, {}};
  }
  if (s["type"]) {
    y.error(s["type"], ctx + ": 'type' is for held points; a prescribed motion holds all but its own direction");
    return {SupportPlacement::Kind::Failed, {}, {}};
  }
  found.choices.push_back(ctx + ": prescribed " + along + " of " + points[0] + " (joint '" + motion_joint_name(index) +
                          "' to the ground)");
  return {SupportPlacement::Kind::Moved, std::move(points), along};
}

SupportPlacement place_support(const YAML::Node& s, const std::string& ctx, size_t index, ProjectYaml& y,
                               ProjectItems& found) {
  const SupportPlacement failed{SupportPlacement::Kind::Failed, {}, {}};
  if (!y.check_keys(s, ctx, {"part", "end", "inside_box", "near_plane", "type", "motion", "axis", "along"})) return failed;
  const PartItem* it = find_item(found, s["part"]);
  if (!it) {
    report_unknown_part(found, s["part"], ctx, y);
    return failed;
  }
  if (s["point"]) y.error(s["point"], ctx + ": give 'part' or 'point', not both");
  const int forms = (s["end"] ? 1 : 0) + (s["inside_box"] ? 1 : 0) + (s["near_plane"] ? 1 : 0);
  if (forms > 1) {
    y.error(s, ctx + ": give one of end, inside_box, near_plane");
    return failed;
  }
  if (it->kind == PartItem::Kind::Ground) {
    y.error(s["part"], ctx + ": part '" + s["part"].Scalar() + "' is ground: it is fixed already");
    return failed;
  }
  Region inside;
  std::string where;
  if (!read_region(s, ctx, inside, where, y)) return failed;
  std::vector<std::string> points;
  // A soft part of separate bodies: an end of each, or the stations of any in the region.
  if (const auto bodies = separate_body_items(found, s["part"].Scalar()); !bodies.empty() && !s["motion"]) {
    for (const PartItem* body : bodies) {
      if (s["end"]) {
        const auto p = held_points(s, ctx, *body, inside, where, y, found);
        if (p.empty()) return failed;
        points.insert(points.end(), p.begin(), p.end());
      } else if (inside) {
        const auto& S = beam_of(found, *body).stations;
        for (size_t k = 0; k < S.size(); ++k)
          if (inside(S[k].X_WS.p)) points.push_back(body->name + "." + std::to_string(k));
      }
    }
    if (!points.empty() && !s["end"])
      found.choices.push_back(ctx + ": " + std::to_string(points.size()) + " station(s) of the bodies of '" +
                              s["part"].Scalar() + "' " + where);
    if (points.empty() && !s["end"]) {
      if (!inside)
        held_points(s, ctx, *it, inside, where, y, found);  // says where to hold it
      else
        y.error(s, ctx + ": no station of the bodies of soft part '" + s["part"].Scalar() + "' lies " + where);
      return failed;
    }
  } else {
    if (s["motion"] && refuse_separate_bodies(found, s["part"], ctx, y)) return failed;
    points = held_points(s, ctx, *it, inside, where, y, found);
  }
  if (points.empty()) return failed;
  if (s["motion"]) return moved(s, ctx, index, std::move(points), y, found);
  if (s["axis"] || s["along"]) {
    y.error(s["axis"] ? s["axis"] : s["along"], ctx + ": 'axis' and 'along' go with 'motion'");
    return failed;
  }
  return {SupportPlacement::Kind::Held, std::move(points), {}};
}

}  // namespace

std::string motion_joint_name(size_t index) { return "move_" + std::to_string(index); }

std::vector<SupportPlacement> place_supports(const YAML::Node& list, ProjectYaml& y, ProjectItems& found) {
  std::vector<SupportPlacement> out;
  if (!list.IsSequence()) return out;
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node s = list[i];
    if (!s.IsMap() || !s["part"]) out.push_back({});
    else out.push_back(place_support(s, "supports[" + std::to_string(i) + "]", i, y, found));
  }
  return out;
}

}  // namespace rf::tagging
