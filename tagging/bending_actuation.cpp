// tagging/bending_actuation.cpp — `bending_actuation` of a soft part resolved into an `active_stress` load.
#include "tagging/bending_actuation.hpp"

#include <cmath>

namespace rf::tagging {
namespace {

using topology::Vec2;

// Centroid of a plane polygon (either orientation).
Vec2 polygon_centroid(const topology::Polygon2& p) {
  double a = 0.0;
  Vec2 c = Vec2::Zero();
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2& u = p[i];
    const Vec2& v = p[(i + 1) % p.size()];
    const double w = u.x() * v.y() - v.x() * u.y();
    a += w;
    c += w * (u + v);
  }
  return a != 0.0 ? Vec2(c / (3.0 * a)) : p.front();
}

// The actuation's own values: a moment (and axial force) in world axes, or a pressure (with a chamber area and
// lever arm, or neither). False after an error.
struct ActuationInput {
  std::optional<Vec3> moment_W, lever_W;
  double axial = 0.0, pressure = 0.0, area = 0.0;
};
bool read_actuation(const YAML::Node& l, const std::string& ctx, ProjectYaml& y, ActuationInput& in) {
  if (l["moment"]) {
    if (l["pressure"] || l["chamber_area"] || l["lever_arm"]) {
      y.error(l["moment"], ctx + ": give moment, or pressure (with chamber_area and lever_arm, or neither), not both");
      return false;
    }
    in.moment_W = y.vec3(l["moment"], ctx + ": moment");
    if (!in.moment_W) return false;
    if (l["axial_force"]) {
      const auto f = y.number(l["axial_force"], ctx + ": axial_force");
      if (!f) return false;
      in.axial = *f;
    }
  } else {
    if (!l["pressure"] || (l["chamber_area"] && !l["lever_arm"]) || (!l["chamber_area"] && l["lever_arm"])) {
      y.error(l, ctx + ": bending_actuation needs moment [N m, world axes], or pressure [Pa] (with chamber_area and "
                     "lever_arm, or neither to take the chamber from the part's cavity)");
      return false;
    }
    const auto p = y.number(l["pressure"], ctx + ": pressure");
    if (!p) return false;
    in.pressure = *p;
    if (l["chamber_area"]) {
      const auto A = y.number(l["chamber_area"], ctx + ": chamber_area");
      in.lever_W = y.vec3(l["lever_arm"], ctx + ": lever_arm");
      if (!A || !in.lever_W) return false;
      if (!(*A > 0)) {
        y.error(l["chamber_area"], ctx + ": chamber_area must be positive");
        return false;
      }
      in.area = *A;
    }
  }
  return true;
}

}  // namespace

// A pneumatic bending actuator, as the internal stress its pressure makes: the material around a chamber of
// area A at offset e from the centerline carries the gas's push on the end walls, a tension p A along the
// section's x axis and a moment p A (e x X), in every section between the walls. As an active stress
// (loads: type active_stress) it stays self-equilibrated however the part bends; end forces standing in for
// it would not (their lines of action part as the actuator curls), nor would a dead moment.
std::optional<model::LoadSpec> resolve_bending_actuation(const YAML::Node& l, const std::string& ctx,
                                                         const std::string& beam_name,
                                                         const topology::ExtractedBeam& beam, ProjectYaml& y,
                                                         std::vector<std::string>& choices) {
  // Given in world directions at the reference state (moment, lever_arm) and turned into each station's
  // section frame; or, with only a pressure, the chamber taken from the holes in the part's sections.
  ActuationInput in;
  if (!read_actuation(l, ctx, y, in)) return std::nullopt;
  std::optional<Vec3>& lever_W = in.lever_W;
  const std::optional<Vec3>& moment_W = in.moment_W;
  const double axial = in.axial, pressure = in.pressure;
  double area = in.area;
  const auto& S = beam.stations;
  const int n = static_cast<int>(S.size());
  auto station_at = [&](const char* key, double fallback) -> std::optional<int> {
    double f = fallback;
    if (l[key]) {
      const auto x = y.number(l[key], ctx + ": " + key);
      if (!x) return std::nullopt;
      if (*x < 0 || *x > 1) {
        y.error(l[key], ctx + ": " + key + " is a fraction of the part's length, in [0, 1]");
        return std::nullopt;
      }
      f = *x;
    }
    // The station nearest that fraction of the arc length.
    const double s = f * S.back().s;
    int best = 0;
    for (int k = 1; k < n; ++k)
      if (std::abs(S[k].s - s) < std::abs(S[best].s - s)) best = k;
    return best;
  };
  auto k0 = station_at("from", 0.0), k1 = station_at("to", 1.0);
  if (!k0 || !k1) return std::nullopt;
  // A chamber taken from the cavity acts where the cavity is: its end walls lie at the first and last
  // stations cut through it, unless from/to say otherwise.
  if (pressure != 0.0 && !lever_W) {
    std::vector<int> cut;
    for (int k = *k0; k <= *k1; ++k)
      for (const auto& region : S[k].shape.regions)
        if (!region.holes.empty()) {
          cut.push_back(k);
          break;
        }
    if (!cut.empty()) {
      if (!l["from"]) k0 = cut.front();
      if (!l["to"]) k1 = cut.back();
    }
  }
  if (*k0 >= *k1) {
    y.error(l, ctx + ": the actuated length is empty (from must be before to along the part)");
    return std::nullopt;
  }
  // The cavity: mean hole area and hole-centroid offset from the section centroid over the actuated stations.
  Vec2 lever_local = Vec2::Zero();
  if (pressure != 0.0 && !lever_W) {
    int count = 0;
    for (int k = *k0; k <= *k1; ++k) {
      double hole_area = 0.0;
      Vec2 moment_sum = Vec2::Zero();
      for (const auto& region : S[k].shape.regions)
        for (const auto& h : region.holes) {
          const double a = std::abs(topology::signed_area(h));
          hole_area += a;
          moment_sum += a * polygon_centroid(h);
        }
      if (hole_area <= 0.0) continue;
      area += hole_area;
      lever_local += moment_sum / hole_area - S[k].properties.centroid;
      ++count;
    }
    if (count == 0) {
      y.error(l, ctx + ": no cavity in the sections of '" + beam_name + "' between stations " + std::to_string(*k0) +
                   " and " + std::to_string(*k1) + ": give chamber_area and lever_arm");
      return std::nullopt;
    }
    area /= count;
    lever_local /= count;
  }
  // World directions turn into the section frame of the actuated length's middle station (the frames of a
  // straight or planar-bent part all agree there).
  const Mat3& R = S[(*k0 + *k1) / 2].X_WS.R;
  Vec3 m_local = Vec3::Zero();
  double f_axial = axial;
  if (moment_W) {
    m_local = R.transpose() * *moment_W;
  } else {
    const Vec3 e = lever_W ? Vec3(R.transpose() * *lever_W) : Vec3(0.0, lever_local.x(), lever_local.y());
    f_axial = pressure * area;
    m_local = f_axial * Vec3(0.0, e.y(), e.z()).cross(Vec3::UnitX());
  }
  model::LoadSpec act;
  act.kind = model::LoadSpec::Kind::ActiveStress;
  act.beam = beam_name;
  act.first_station = *k0;
  act.last_station = *k1;
  act.stress << f_axial, 0.0, 0.0, m_local.x(), m_local.y(), m_local.z();
  choices.push_back(ctx + ": bending actuation of '" + beam_name + "' between stations " + std::to_string(*k0) +
                         " and " + std::to_string(*k1) + ": active moment " + fmt_vec(m_local) +
                         " N m and axial force " + short_number(f_axial) + " N (section frame)" +
                         (pressure != 0.0 && !lever_W ? ", chamber from the cavity: area " + short_number(area) +
                                                            " m^2, offset " + fmt_vec(Vec3(0, lever_local.x(), lever_local.y())) + " m"
                                                      : ""));
  return act;
}

}  // namespace rf::tagging
