// model/read_beams.cpp — a beam: its geometry (start + end, points, start + arc, or station by station), its
// element count, section axis hint and section.
#include <cmath>

#include "model/model_keys.hpp"
#include "model/read_items.hpp"

namespace rf::model::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::optional<ArcSpec> read_arc(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx) {
  MapReader m(r, n, at, ctx + ": arc", kArcKeys);
  if (!m.valid()) return std::nullopt;
  ArcSpec arc;
  arc.src = at;
  bool ok = true;
  if (const auto c = m.vec3("center")) arc.center = *c; else ok = false;
  if (m.has("axis")) {
    const auto a = m.vec3("axis");
    if (a && a->norm() == 0.0) r.error(m.value_loc("axis"), m.label("axis") + " must be a nonzero vector");
    if (a && a->norm() > 0.0) arc.axis = a->normalized(); else ok = false;
  }
  // |angle| <= 2 pi: a full circle at most (the keys' range); the sign gives the direction about the axis.
  const auto angle = m.number_within("angle", kAnyNumber);
  const auto angle_deg = m.number_within("angle_deg", kAnyNumber);
  if (m.has("angle") && m.has("angle_deg")) {
    r.error(m.key_loc("angle_deg"), m.prefix() + "give either 'angle' [rad] or 'angle_deg', not both");
    ok = false;
  } else if (!m.has("angle") && !m.has("angle_deg")) {
    m.missing("angle", " (or 'angle_deg')");
    ok = false;
  } else if (angle) {
    if (*angle == 0.0 || !m.range("angle").contains(*angle)) {
      r.error(m.value_loc("angle"), m.label("angle") + " must be nonzero and at most 2*pi in magnitude, got " +
                                        m.value("angle").Scalar());
      ok = false;
    } else {
      arc.angle = *angle;
    }
  } else if (angle_deg) {
    if (*angle_deg == 0.0 || !m.range("angle_deg").contains(*angle_deg)) {
      r.error(m.value_loc("angle_deg"), m.label("angle_deg") + " must be nonzero and at most 360 in magnitude, got " +
                                            m.value("angle_deg").Scalar());
      ok = false;
    } else {
      arc.angle = *angle_deg * (kPi / 180.0);
    }
  } else {
    ok = false;
  }
  return ok ? std::optional<ArcSpec>(arc) : std::nullopt;
}

// `stations:` positions, section axes and sections together; nothing else describes the beam's shape.
void read_stations(Reader& r, MapReader& m, BeamSpec& b) {
  for (const char* key : {"start", "end", "points", "arc", "elements", "z_axis", "section"})
    if (m.has(key)) m.not_allowed(key, "together with 'stations' (each station gives its position and section)");
  b.stations_src = m.value_loc("stations");
  const YAML::Node list = m.value("stations");
  if (!list.IsSequence() || list.size() < 2) {
    r.error(b.stations_src, m.label("stations") + ": expected a list of at least 2 stations, got " + describe(list));
    return;
  }
  for (size_t i = 0; i < list.size(); ++i) {
    const SourceLoc st_at = r.value_loc(list[i], b.stations_src);
    const std::string st_ctx = m.ctx() + ".stations[" + std::to_string(i) + "]";
    MapReader sm(r, list[i], st_at, st_ctx, kBeamStationKeys);
    if (!sm.valid()) continue;
    BeamStationSpec st;
    st.src = st_at;
    if (sm.require("position"))
      if (auto v = sm.vec3("position")) st.position = *v;
    if (sm.has("z_axis")) {
      st.z_axis = sm.vec3("z_axis");
      if (st.z_axis && st.z_axis->norm() == 0.0) {
        r.error(sm.value_loc("z_axis"), sm.label("z_axis") + " must be a nonzero vector");
        st.z_axis.reset();
      }
    }
    if (sm.require("section")) {
      st.section = read_section(r, sm.value("section"), sm.value_loc("section"), st_ctx);
      if (!st.section.material.empty())
        r.error(sm.value_loc("section"), sm.label("section") + ": a station's section is given explicitly "
                                                                "(EA ... EI3 or stiffness), not by material and shape");
    }
    if (!b.stations.empty() && st.position == b.stations.back().position)
      r.error(st_at, st_ctx + ": same position as the previous station (zero-length element)");
    b.stations.push_back(st);
  }
  b.elements = static_cast<int>(b.stations.size()) - 1;
}

// Exactly one of start + end, points, start + arc: reports two forms, a half form or none.
void check_geometry_form(Reader& r, const MapReader& m) {
  const bool s = m.has("start"), e = m.has("end"), p = m.has("points"), a = m.has("arc");
  std::vector<std::string> forms;
  if (s && e) forms.push_back("'start' + 'end'");
  if (p) forms.push_back("'points'");
  if (s && a) forms.push_back("'start' + 'arc'");
  const std::string choices = "give exactly one of 'start' + 'end' (straight), 'points' (polyline), "
                              "'start' + 'arc' (circular arc) or 'stations'";
  if (forms.size() > 1) {
    r.error(m.key_loc(p ? "points" : "arc"), m.prefix() + "two geometry forms given (" + join(forms, " and ") +
                                                 "); " + choices);
  } else if (forms.size() == 1 && p) {
    for (const char* key : {"start", "end", "arc"})
      if (m.has(key)) m.not_allowed(key, "together with 'points'; " + choices);
  } else if (forms.empty()) {
    if (s)
      r.error(m.key_loc("start"), m.prefix() + "'start' needs 'end' (straight beam) or 'arc' (circular arc)");
    else if (e || a)
      r.error(m.key_loc(e ? "end" : "arc"), m.prefix() + "'" + (e ? "end" : "arc") + "' needs 'start'");
    else
      r.error(m.loc(), m.prefix() + "missing geometry: " + choices);
  }
}

// `points:` a polyline of at least 2 coordinate triples, consecutive points distinct; all or nothing.
void read_polyline(Reader& r, const MapReader& m, BeamSpec& b) {
  b.points_src = m.value_loc("points");
  const YAML::Node pts = m.value("points");
  if (!pts.IsSequence()) {
    r.error(b.points_src, m.label("points") + ": expected a list of points (each a list of 3 numbers), got " +
                              describe(pts));
    return;
  }
  if (pts.size() < 2) {
    r.error(b.points_src, m.label("points") + ": a polyline needs at least 2 points, got " +
                              std::to_string(pts.size()));
    return;
  }
  std::optional<Vec3> previous;  // the point just before this one, when it was readable
  for (size_t i = 0; i < pts.size(); ++i) {
    const YAML::Node pt = pts[i];
    const std::optional<Vec3> before = previous;
    previous.reset();
    const SourceLoc pt_at = r.value_loc(pt, b.points_src);
    const std::string label = m.label("points") + "[" + std::to_string(i) + "]";
    if (pt.IsScalar() && read_point(r, pt, pt_at, label)) {
      r.error(pt_at, label + ": point names are not allowed in 'points' (connect with 'start'/'end' instead)");
      continue;
    }
    if (pt.IsScalar()) continue;  // already reported by read_point
    const auto v = read_vec3(r, pt, pt_at, label);
    if (!v) continue;
    if (before && *v == *before)
      r.error(pt_at, label + " is the same as the previous point (zero-length segment)");
    previous = v;
    b.points.push_back(*v);
  }
  if (b.points.size() != pts.size()) b.points.clear();  // incomplete: do not pretend otherwise
}

}  // namespace

std::optional<PointOrRef> read_point(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& label) {
  PointOrRef p;
  p.src = at;
  if (n.IsSequence()) {
    p.coords = read_vec3(r, n, at, label);
    return p.coords ? std::optional<PointOrRef>(p) : std::nullopt;
  }
  if (is_string_scalar(n)) {
    const auto ref = read_ref(r, n, at, label, kPointName);
    if (!ref) return std::nullopt;
    p.ref = *ref;
    return p;
  }
  r.error(at, label + ": expected a list of 3 numbers or a point name, got " + describe(n));
  return std::nullopt;
}

BeamSpec read_beam(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& item,
                   const std::string& ctx, NameTable& names) {
  BeamSpec b;
  b.src = at;
  MapReader m(r, n, at, ctx, kBeamKeys);
  if (!m.valid()) return b;
  b.name = read_name(r, m, item, names);
  if (m.has("stations")) {
    read_stations(r, m, b);
    return b;
  }

  check_geometry_form(r, m);
  const bool s = m.has("start"), e = m.has("end");
  if (s)
    if (auto pt = read_point(r, m.value("start"), m.value_loc("start"), m.label("start"))) b.start = *pt;
  if (e) b.end = read_point(r, m.value("end"), m.value_loc("end"), m.label("end"));
  if (s && e && b.start.coords && b.end && b.end->coords && *b.start.coords == *b.end->coords)
    r.error(m.value_loc("end"), m.prefix() + "'end' is the same point as 'start' (zero length)");
  if (m.has("points")) read_polyline(r, m, b);
  if (m.has("arc")) {
    b.arc = read_arc(r, m.value("arc"), m.value_loc("arc"), m.ctx());
    if (b.arc && s && b.start.coords) {
      const Vec3 d = *b.start.coords - b.arc->center;
      const double radius = (d - d.dot(b.arc->axis) * b.arc->axis).norm();
      if (radius <= 1e-12 * d.norm())
        r.error(m.value_loc("arc"), m.prefix() + "arc: radius is zero ('start' lies on the axis through 'center')");
    }
  }

  if (const auto ne = m.integer("elements", true)) b.elements = *ne;
  if (m.has("elements")) b.elements_src = m.value_loc("elements");
  if (m.has("z_axis")) {
    b.z_axis = m.vec3("z_axis");
    if (b.z_axis && b.z_axis->norm() == 0.0) {
      r.error(m.value_loc("z_axis"), m.label("z_axis") + " must be a nonzero vector");
      b.z_axis.reset();
    }
  }
  if (m.require("section")) b.section = read_section(r, m.value("section"), m.value_loc("section"), m.ctx());
  return b;
}

}  // namespace rf::model::detail
