// tagging/place_loads.cpp — loads on parts resolved into the model's point, beam and active-stress loads.
#include "tagging/place_loads.hpp"

#include "tagging/bending_actuation.hpp"

namespace rf::tagging {
namespace {

LoadPlacement failed() { return {LoadPlacement::Kind::Failed, {}, {}, {}}; }

LoadPlacement place_actuation(const YAML::Node& l, const std::string& ctx, ProjectYaml& y, ProjectItems& found) {
  if (!y.check_keys(l, ctx, {"type", "part", "moment", "pressure", "chamber_area", "lever_arm", "from", "to", "profile",
                             "axial_force"}))
    return failed();
  if (!l["part"]) {
    y.error(l, ctx + ": bending_actuation needs 'part' (the soft part it bends)");
    return failed();
  }
  const PartItem* it = find_item(found, l["part"]);
  if (!it) {
    report_unknown_part(found, l["part"], ctx, y);
    return failed();
  }
  if (refuse_separate_bodies(found, l["part"], ctx, y)) return failed();
  if (it->kind != PartItem::Kind::Beam) {
    y.error(l["part"], ctx + ": bending_actuation acts on a soft part; '" + l["part"].Scalar() + "' is not one");
    return failed();
  }
  auto load = resolve_bending_actuation(l, ctx, it->name, beam_of(found, *it), y, found.choices);
  if (!load) return failed();
  return {LoadPlacement::Kind::Actuation, {}, {}, *load};
}

LoadPlacement place_load(const YAML::Node& l, const std::string& ctx, const std::string& type, ProjectYaml& y,
                         ProjectItems& found) {
  const PartItem* it = find_item(found, l["part"]);
  if (!it) {
    report_unknown_part(found, l["part"], ctx, y);
    return failed();
  }
  if (refuse_separate_bodies(found, l["part"], ctx, y)) return failed();
  if (it->kind == PartItem::Kind::Ground) {
    y.error(l["part"], ctx + ": part '" + l["part"].Scalar() + "' is ground: a load on it does nothing");
    return failed();
  }
  LoadPlacement out{LoadPlacement::Kind::OnPart, {}, {}, {}};
  if (type == "distributed_force" || type == "distributed_moment") {
    if (it->kind != PartItem::Kind::Beam) {
      y.error(l["part"], ctx + ": a " + type + " load acts along a soft part; '" + it->name + "' is rigid");
      return failed();
    }
    out.beam = it->name;
  } else if (type == "force" || type == "moment") {
    if (it->kind == PartItem::Kind::Body) {
      out.point = it->name;
    } else {
      const std::string end = l["end"] ? l["end"].Scalar() : "";
      if (end != "start" && end != "end") {
        y.error(l["end"] ? l["end"] : l, ctx + ": a load on soft part '" + it->name + "' needs end: start or end");
        return failed();
      }
      out.point = it->name + "." + end;
    }
  } else {
    y.error(l["part"], ctx + ": 'part' is not allowed for a " +
                           (type.empty() ? std::string("load without a type") : type + " load"));
    return failed();
  }
  return out;
}

}  // namespace

std::vector<LoadPlacement> place_loads(const YAML::Node& list, ProjectYaml& y, ProjectItems& found) {
  std::vector<LoadPlacement> out;
  if (!list.IsSequence()) return out;
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node l = list[i];
    const std::string ctx = "loads[" + std::to_string(i) + "]";
    const std::string type = l.IsMap() && l["type"] ? l["type"].Scalar() : "";
    if (type == "bending_actuation") out.push_back(place_actuation(l, ctx, y, found));
    else if (!l.IsMap() || !l["part"]) out.push_back({});
    else out.push_back(place_load(l, ctx, type, y, found));
  }
  return out;
}

}  // namespace rf::tagging
