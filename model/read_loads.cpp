// model/read_loads.cpp — supports, and loads: point forces and moments, gravity, distributed forces and
// moments along a beam, and active stresses inside one.
#include <cmath>

#include "model/model_keys.hpp"
#include "model/read_items.hpp"

namespace rf::model::detail {

namespace {

// What a load acts on, by its type: a point, a beam, or nothing (gravity acts on everything).
void read_load_target(MapReader& m, const std::string& type, LoadSpec& load) {
  const bool point_load = load.kind == LoadSpec::Kind::PointForce || load.kind == LoadSpec::Kind::PointMoment;
  const bool gravity = load.kind == LoadSpec::Kind::Gravity;
  const std::string what = gravity ? "for gravity" : "for a " + type + " load";
  if (point_load) {
    if (m.has("beam")) m.not_allowed("beam", what + " (it acts at a 'point')");
    if (const auto pt = m.ref("point", kPointName, true)) {
      load.point = *pt;
      load.target_src = m.value_loc("point");
    }
  } else if (!gravity) {
    if (m.has("point")) m.not_allowed("point", what + " (it acts along a 'beam')");
    if (const auto beam = m.ref("beam", "a beam name", true)) {
      load.beam = *beam;
      load.target_src = m.value_loc("beam");
    }
  } else {
    for (const char* key : {"point", "beam", "follower"})
      if (m.has(key)) m.not_allowed(key, what);
  }
}

// An internal stress of the section: no value, no follower flag (it lives in the section frame).
void read_active_stress(Reader& r, MapReader& m, LoadSpec& load) {
  for (const char* key : {"value", "follower"})
    if (m.has(key)) m.not_allowed(key, "for an active_stress load (give 'stress': [N, V2, V3, T, M2, M3])");
  if (m.require("stress"))
    if (const auto s = read_numbers(r, m.value("stress"), m.value_loc("stress"), m.label("stress"), 6))
      load.stress = *s;
  if (!m.has("stations")) return;
  load.stations_src = m.value_loc("stations");
  const auto k = read_numbers(r, m.value("stations"), load.stations_src, m.label("stations"), 2);
  if (!k) return;
  const Range& index = m.range("stations");
  if ((*k)[0] != std::floor((*k)[0]) || (*k)[1] != std::floor((*k)[1]) || !index.contains((*k)[0]) ||
      (*k)[1] <= (*k)[0])
    r.error(load.stations_src, m.label("stations") + ": expected [first, last], whole station indices with "
                                                     "first < last");
  else
    load.first_station = static_cast<int>((*k)[0]), load.last_station = static_cast<int>((*k)[1]);
}

}  // namespace

SupportSpec read_support(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx) {
  SupportSpec sup;
  sup.src = at;
  MapReader m(r, n, at, ctx, kSupportKeys);
  if (!m.valid()) return sup;
  if (const auto pt = m.ref("point", kPointName)) {
    sup.point = *pt;
    sup.point_src = m.value_loc("point");
  }
  if (const auto type = m.choice("type"))
    sup.kind = *type == "pin" ? SupportSpec::Kind::Pin : SupportSpec::Kind::Clamp;
  return sup;
}

LoadSpec read_load(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx) {
  LoadSpec load;
  load.src = at;
  MapReader m(r, n, at, ctx, kLoadKeys);
  if (!m.valid()) return load;
  if (m.has("profile")) {
    load.profile_src = m.value_loc("profile");
    if (auto p = read_time_profile(r, m.value("profile"), m.value_loc("profile"), m.label("profile"), load.profile_file))
      load.profile = *p;
  }
  static const std::vector<std::pair<std::string, LoadSpec::Kind>> kKinds = {
      {"force", LoadSpec::Kind::PointForce},
      {"moment", LoadSpec::Kind::PointMoment},
      {"gravity", LoadSpec::Kind::Gravity},
      {"distributed_force", LoadSpec::Kind::DistributedForce},
      {"distributed_moment", LoadSpec::Kind::DistributedMoment},
      {"active_stress", LoadSpec::Kind::ActiveStress}};
  const auto type = m.choice("type");
  if (type)
    for (const auto& k : kKinds)
      if (k.first == *type) load.kind = k.second;

  if (type) {
    read_load_target(m, *type, load);
  } else {
    // Unknown type: still check the types of what is there.
    m.ref("point", kPointName);
    m.ref("beam", "a beam name");
  }
  if (type && load.kind == LoadSpec::Kind::ActiveStress) {
    read_active_stress(r, m, load);
    return load;
  }
  if (m.has("stress")) m.not_allowed("stress", "here (it is for an active_stress load)");
  if (m.has("stations")) m.not_allowed("stations", "here (it is for an active_stress load)");
  if (const auto v = m.vec3("value", true)) load.value = *v;
  if (!(type && load.kind == LoadSpec::Kind::Gravity)) load.follower = m.boolean_or_default("follower");
  return load;
}

}  // namespace rf::model::detail
