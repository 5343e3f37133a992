// topology/extract_beam.cpp — a part's centerline (fast path, skeleton or given), stations along each branch:
// cut, properties, continuous frames, stiffness; junction zones and the junctions that weld branches.
#include "topology/extract_beam.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/format_number.hpp"
#include "importer/mass_properties.hpp"
#include "topology/fill_holes.hpp"
#include "topology/polyline.hpp"
#include "topology/slice_section.hpp"

namespace rf::topology {

namespace {

Mat3 frame(const Vec3& x, const Vec3& y) {
  Mat3 R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = x.cross(y);
  return R;
}

// Rotates a section's 2D data by -angle (so an axis at `angle` becomes the new y axis).
Vec2 to_station(const Vec2& q, double angle) { return Eigen::Rotation2Dd(-angle) * q; }

/// Copies `from`'s diagnostics into `to`, each error followed by `error_suffix`.
void forward(const DiagnosticSink& from, DiagnosticSink& to, const SourceLoc& fallback,
             const std::string& error_suffix = "") {
  for (const auto& d : from.diagnostics()) {
    const SourceLoc& loc = d.loc.file.empty() ? fallback : d.loc;
    if (d.severity == Severity::Error)
      to.error(loc, d.message + error_suffix);
    else to.warning(loc, d.message);
  }
}

/// One station's cut, before junction zones are known: its own diagnostics are kept apart, since a cut
/// through a junction is expected to be odd and is then not reported.
struct StationCut {
  BeamStation station;
  bool ok = false;
  DiagnosticSink diagnostics;
};

/// Cuts normal to polyline P at n stations evenly spaced in arc length, frames carried along (see the header
/// of extract_beam.hpp). `single_region` keeps only the region the centerline passes through.
std::vector<StationCut> cut_stations(const std::vector<Vec3>& P, const std::vector<double>& cum,
                                     const MeshSlicer& slicer, const std::string& label, bool single_region,
                                     const BeamExtractionOptions& opt) {
  const double length = cum.back();
  const int n = std::max(opt.n_stations, 2);
  std::vector<StationCut> cuts(n);
  Vec3 y_prev = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    StationCut& sc = cuts[i];
    BeamStation& st = sc.station;
    st.s = length * i / (n - 1);
    Vec3 p, t;
    sample_polyline(P, cum, st.s, p, t);
    // End stations sit on the end faces; their cut is taken just inside.
    const double inset = opt.end_inset * length;
    const Vec3 cut_at = i == 0 ? Vec3(p + inset * t) : (i == n - 1 ? Vec3(p - inset * t) : p);
    // In-plane y: the previous station's carried over (rotation-minimising), any normal at the start.
    Vec3 y = y_prev - y_prev.dot(t) * t;
    if (y.norm() < 1e-6) {
      const Vec3 a = std::abs(t.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
      y = a - a.dot(t) * t;
    }
    y.normalize();
    st.X_WS.R = frame(t, y);
    st.X_WS.p = p;
    y_prev = y;
    const SectionPlane plane{cut_at, t, y};
    std::ostringstream where;
    where << label << ", station " << i << " (s = " << st.s << " m)";
    SectionCut cut;
    if (!slice_section(slicer, plane, where.str(), cut, sc.diagnostics) || cut.shape.empty()) continue;
    if (single_region) cut.shape = region_at(cut.shape, Vec2::Zero());
    CrossSectionProperties a;
    try {
      a = compute_section_properties(cut.shape, opt.torsion);
    } catch (const std::exception& e) {  // a torsion mesh or solve that fails names its station, never escapes
      sc.diagnostics.error({}, where.str() + ": " + e.what());
      continue;
    }
    // Frame: principal axes for non-round sections, the axis (or its perpendicular, either sign) closest to
    // the carried-over y so that frames never flip or swap; the carried-over frame for round ones.
    double angle = 0.0;
    if (std::abs(a.I_1 - a.I_2) > opt.round_tolerance * std::max(a.I_1, a.I_2)) {
      angle = a.principal_angle;
      for (double cand : {a.principal_angle + M_PI / 2, a.principal_angle + M_PI, a.principal_angle - M_PI / 2})
        if (std::cos(cand) > std::cos(angle)) angle = cand;
      angle = std::remainder(angle, 2 * M_PI);
    }
    const Vec3 y_st = std::cos(angle) * plane.y_axis + std::sin(angle) * plane.z_axis();
    y_prev = y_st;
    const Vec2 c = a.centroid;
    st.X_WS.R = frame(t, y_st);
    for (const auto& r : cut.shape.regions) {
      SectionRegion out;
      for (const Vec2& q : r.outer) out.outer.push_back(to_station(q, angle));
      for (const auto& h : r.holes) {
        out.holes.emplace_back();
        for (const Vec2& q : h) out.holes.back().push_back(to_station(q, angle));
      }
      st.shape.regions.push_back(std::move(out));
    }
    // Moments in the station axes (rotation of the second-moment tensor); J, A and the polar moment are
    // invariant.
    Eigen::Matrix2d S;
    S << a.I_z, a.I_yz, a.I_yz, a.I_y;
    const Eigen::Matrix2d Rm = Eigen::Rotation2Dd(-angle).toRotationMatrix();
    const Eigen::Matrix2d Sr = Rm * S * Rm.transpose();
    a.I_z = Sr(0, 0);
    a.I_yz = Sr(0, 1);
    a.I_y = Sr(1, 1);
    a.principal_angle -= angle;
    a.centroid = Rm * c;
    st.properties = a;
    st.stiffness = compute_section_stiffness(a, opt.material, opt.round_tolerance);
    sc.ok = true;
  }
  return cuts;
}

double median_width(const std::vector<StationCut>& cuts) {
  std::vector<double> w;
  for (const auto& c : cuts)
    if (c.ok) w.push_back(c.station.properties.max_width);
  if (w.empty()) return 0.0;
  std::nth_element(w.begin(), w.begin() + w.size() / 2, w.end());
  return w[w.size() / 2];
}

/// Whether a station lies nearer a free end of its branch than its own radius. A plane there that is tilted
/// from the part's axis (up to 45 degrees: the skeleton's end curls) clips the end face, as a vessel's filled
/// cap, and the clipped section's centroid lies off the axis; recentring on it bends the line towards the
/// face's rim, the next cut tilts further, and the carotid's end station came to cut the vessel lengthwise.
bool near_free_end(const CenterlineBranch& br, const StationCut& c, double length) {
  const double r = c.station.properties.max_radius;
  return (br.start_junction < 0 && c.station.s < r) || (br.end_junction < 0 && length - c.station.s < r);
}

/// Unit direction out of polyline Q at its start (`at_start`) or end: the chord over the last `window` of
/// arc length, so that one centroid off the axis cannot turn it as it turns the last segment.
Vec3 end_chord(const std::vector<Vec3>& Q, const std::vector<double>& cq, bool at_start, double window) {
  const double s = at_start ? std::min(window, cq.back()) : std::max(cq.back() - window, 0.0);
  Vec3 p, t;
  sample_polyline(Q, cq, s, p, t);
  const Vec3 chord = at_start ? Vec3(Q.front() - p) : Vec3(Q.back() - p);
  return chord.norm() > 0.0 ? chord.normalized() : Vec3(at_start ? -t : t);
}

/// The part's centerline by the options' method, or nullopt with the reason in `sink`. `slenderness` is the
/// fast path's when it was used (0 otherwise).
std::optional<Centerline> find_centerline(const importer::Part& part, const importer::TriMesh& mesh,
                                          const MeshSlicer& slicer, const BeamExtractionOptions& opt,
                                          DiagnosticSink& sink, double& slenderness) {
  const std::string& name = part.name;
  const SourceLoc at{part.source_file, 0, 0};
  std::ostringstream open;
  open << "part '" << name << "': the surface is not closed (" << part.repair.n_boundary_loops << " hole(s), "
       << part.repair.n_non_manifold_edges << " non-manifold edge(s))";
  // Filling mends holes, not edges shared by more than two triangles: then no option of ours helps.
  const bool non_manifold = part.repair.n_non_manifold_edges > 0;
  const std::string repair_it =
      "; sections need a closed manifold solid, and a non-manifold edge (one shared by "
      "more than two triangles: solids touching along an edge, or a broken export) is "
      "not mended by any centerline option: repair the mesh or export it again";
  if (opt.centerline) {
    if (!part.repair.closed()) {
      sink.error(at, open.str() + (non_manifold ? repair_it : "; sections need a closed solid"));
      return std::nullopt;
    }
    if (opt.centerline->branches.empty() || opt.centerline->branches[0].points.size() < 2) {
      sink.error({}, "part '" + name + "': the given centerline needs at least two points");
      return std::nullopt;
    }
    Centerline c = *opt.centerline;
    c.branches.resize(1);
    c.method = "user";
    return c;
  }
  bool skeleton = opt.method == CenterlineMethod::Skeleton;
  if (!part.repair.closed()) {
    if (non_manifold) {
      sink.error(at, open.str() + repair_it);
      return std::nullopt;
    }
    // Only when asked for: the skeleton fills a vessel's open ends, and cuts away from them still close.
    if (!skeleton) {
      sink.error(at, open.str() + "; sections need a closed solid (the skeleton centerline fills small holes such "
                                  "as a vessel's open ends: choose it to go on)");
      return std::nullopt;
    }
    sink.warning(at, open.str() + "; its holes are filled (as a vessel's ends) for the skeleton and the cuts");
  }
  if (!skeleton) {
    DiagnosticSink fp_sink;
    auto fp = compute_fast_path_centerline(mesh, slicer, name, opt.fast_path, fp_sink);
    if (fp && fp->applicable) {
      forward(fp_sink, sink, at);
      slenderness = fp->slenderness;
      return fp->centerline;
    }
    // Too stocky and yet gently curved along the fast path's centroid line: a compact part (a block, a stocky
    // finger: bend 0.06-0.13). A curled or branched part's line turns sharply (an arc of 270 degrees 0.48, a
    // Y 0.89) and its length is the skeleton's to judge.
    const bool compact = fp && fp->slenderness < opt.fast_path.min_slenderness && fp->max_bend <= opt.fast_path.max_bend;
    if (opt.method == CenterlineMethod::FastPath || compact) {
      // Auto does not try the skeleton on a compact part (its medial axis need not run from base to tip: on a
      // hairpin-shaped finger it is a U), but the user may want it.
      forward(fp_sink, sink, at,
              compact && opt.method == CenterlineMethod::Auto
                  ? ", or choose the skeleton centerline (centerline: skeleton; build --centerline skeleton), "
                    "which follows the part's medial axis wherever it runs (on a stocky part not necessarily from "
                    "base to tip: check it in the outputs)"
                  : "");
      return std::nullopt;
    }
    sink.warning(at, "part '" + name + "' is not a straight or gently curved prismatic part (" +
                         (fp ? "slenderness " + format_significant(fp->slenderness, 3) + ", bend " +
                                   format_significant(fp->max_bend, 3)
                             : "no fast path") +
                         "): its centerline comes from the skeleton");
  }
  Centerline c = skeleton_centerline(mesh, opt.skeleton, sink, name);
  if (c.branches.empty()) return std::nullopt;
  return c;
}

}  // namespace

std::optional<ExtractedPart> extract_part(const importer::Part& part, const BeamExtractionOptions& opt,
                                          DiagnosticSink& sink) {
  const std::string& name = part.name;
  importer::TriMesh mesh = importer::world_mesh(part);
  // An open surface goes on only to the skeleton (find_centerline says so); its holes are filled first so
  // that cuts near them close.
  const bool filled = !part.repair.closed() && part.repair.n_non_manifold_edges == 0 &&
                      opt.method == CenterlineMethod::Skeleton && !opt.centerline;
  if (filled) {
    auto closed = fill_holes(mesh, opt.skeleton.max_hole_perimeter, sink, name);
    if (!closed) return std::nullopt;
    mesh = std::move(*closed);
  }
  const MeshSlicer slicer(mesh);
  double fast_path_slenderness = 0.0;
  std::optional<Centerline> centerline = find_centerline(part, mesh, slicer, opt, sink, fast_path_slenderness);
  if (!centerline) return std::nullopt;
  Centerline& cl = *centerline;
  // The first beam starts at a free end of the part: its root, where a clamp at "start" belongs. The skeleton
  // orients it from its thicker end, which on a branched part may be a junction.
  if (cl.branches.size() > 1 && cl.branches[0].start_junction >= 0 && cl.branches[0].end_junction < 0) {
    std::reverse(cl.branches[0].points.begin(), cl.branches[0].points.end());
    std::swap(cl.branches[0].start_junction, cl.branches[0].end_junction);
  }
  const bool single_region = cl.method == "skeleton";
  const bool branched = cl.branches.size() > 1;
  const double mesh_volume = importer::compute_polyhedron_mass_properties(mesh, 1.0).volume;

  ExtractedPart out;
  out.method = cl.method;
  std::vector<std::vector<StationCut>> cuts(cl.branches.size());
  std::vector<std::vector<double>> cums(cl.branches.size());
  for (size_t k = 0; k < cl.branches.size(); ++k) {
    const auto& P = cl.branches[k].points;
    cums[k] = cumulative_length(P);
    if (P.size() < 2 || !(cums[k].back() > 0.0)) {
      sink.error({}, "part '" + name + "': the centerline" + (branched ? " branch " + std::to_string(k + 1) : "") +
                         " has zero length");
      return std::nullopt;
    }
    const std::string label = "part '" + name + "'" + (branched ? ", branch " + std::to_string(k + 1) : "");
    cuts[k] = cut_stations(P, cums[k], slicer, label, single_region, opt);
  }
  // Junction zones: the widest branch at each junction sets how far its blob reaches along every branch.
  std::vector<double> zone(cl.junctions.size(), 0.0);
  for (size_t k = 0; k < cl.branches.size(); ++k)
    for (int j : {cl.branches[k].start_junction, cl.branches[k].end_junction})
      if (j >= 0 && j < int(zone.size())) zone[j] = std::max(zone[j], opt.junction_zone * median_width(cuts[k]));
  auto zone_at = [&](const CenterlineBranch& br, double s, double length) {
    return (br.start_junction >= 0 && s < zone[br.start_junction]) ||
           (br.end_junction >= 0 && length - s < zone[br.end_junction]);
  };
  // A skeleton is the medial axis of the flowed surface, not the line of section centroids, and its ends curl
  // towards the corners of a flat end face: recentre each branch on its cuts' centroids (junction ends kept
  // at the junction), extend free ends along the new end tangent to the farthest surface crossing (as the
  // fast path does), and cut again normal to that line.
  // Two passes: the first's cuts are normal to the skeleton, whose end curls, so stations nearer a free end
  // than their own radius are left out of the first pass's line (see near_free_end); the second's cuts are
  // normal to that line and all count.
  for (int pass = 0; pass < (cl.method == "skeleton" ? 2 : 0); ++pass) {
    for (size_t k = 0; k < cl.branches.size(); ++k) {
      CenterlineBranch& br = cl.branches[k];
      std::vector<Vec3> Q;
      double r_first = 0.0, r_last = 0.0;
      if (br.start_junction >= 0) Q.push_back(cl.junctions[br.start_junction]);
      for (size_t i = 0; i < cuts[k].size(); ++i) {
        const StationCut& c = cuts[k][i];
        if (!c.ok || (pass == 0 && near_free_end(br, c, cums[k].back())) || zone_at(br, c.station.s, cums[k].back()))
          continue;
        const Vec2& g = c.station.properties.centroid;
        Q.push_back(c.station.X_WS.p + g.x() * c.station.X_WS.R.col(1) + g.y() * c.station.X_WS.R.col(2));
        if (r_first == 0.0) r_first = c.station.properties.max_radius;
        r_last = c.station.properties.max_radius;
      }
      if (br.end_junction >= 0) Q.push_back(cl.junctions[br.end_junction]);
      if (Q.size() < 3) continue;  // too few clean cuts to do better than the skeleton
      const std::vector<double> cq = cumulative_length(Q);
      const double spacing = cq.back() / double(Q.size() - 1);
      Vec3 t;
      if (br.start_junction < 0) {
        t = end_chord(Q, cq, true, 2 * r_first);
        Q.front() += distance_to_end(mesh, Q.front(), t, 1.5 * r_first, 2 * spacing + 3 * r_first) * t;
      }
      if (br.end_junction < 0) {
        t = end_chord(Q, cq, false, 2 * r_last);
        Q.back() += distance_to_end(mesh, Q.back(), t, 1.5 * r_last, 2 * spacing + 3 * r_last) * t;
      }
      br.points = std::move(Q);
      cums[k] = cumulative_length(br.points);
      const std::string label = "part '" + name + "'" + (branched ? ", branch " + std::to_string(k + 1) : "");
      cuts[k] = cut_stations(br.points, cums[k], slicer, label, single_region, opt);
    }
  }

  bool ok = true;
  for (size_t k = 0; k < cl.branches.size(); ++k) {
    const CenterlineBranch& br = cl.branches[k];
    const double length = cums[k].back();
    const double zone_start = br.start_junction >= 0 ? zone[br.start_junction] : 0.0;
    const double zone_end = br.end_junction >= 0 ? zone[br.end_junction] : 0.0;
    auto in_zone = [&](const StationCut& c) { return zone_at(br, c.station.s, length); };
    const std::string label = "part '" + name + "'" + (branched ? ", branch " + std::to_string(k + 1) : "");
    int first_clean = -1, last_clean = -1;
    bool branch_ok = true;
    for (int i = 0; i < int(cuts[k].size()); ++i) {
      if (in_zone(cuts[k][i])) continue;
      forward(cuts[k][i].diagnostics, sink, {});
      if (!cuts[k][i].ok) {
        branch_ok = false;
        continue;
      }
      if (first_clean < 0) first_clean = i;
      last_clean = i;
    }
    if (first_clean < 0) {
      sink.error({}, label + ": all " + std::to_string(cuts[k].size()) + " stations lie within " +
                         format_significant(std::max(zone_start, zone_end), 3) + " m of a junction (the branch is " +
                         format_significant(length, 3) +
                         " m long), so none has a well-defined section; the branch is too short for a beam");
      branch_ok = false;
    }
    if (!branch_ok) {
      ok = false;
      continue;
    }
    ExtractedBeam beam;
    beam.part = name;
    beam.centerline.branches = {br};
    beam.centerline.junctions = cl.junctions;
    beam.centerline.method = cl.method;
    beam.length = length;
    beam.mesh_volume = mesh_volume;
    // A station in a junction zone keeps its place and tangent and takes the section (shape, properties,
    // stiffness) of the branch's nearest clean station, its y axis carried over from there.
    std::vector<int> borrowed;
    for (int i = 0; i < int(cuts[k].size()); ++i) {
      BeamStation st = cuts[k][i].station;
      if (in_zone(cuts[k][i])) {
        const int from = i < first_clean ? first_clean : last_clean;
        const BeamStation& src = cuts[k][from].station;
        const Vec3 t = st.X_WS.R.col(0);
        Vec3 y = src.X_WS.R.col(1) - src.X_WS.R.col(1).dot(t) * t;
        st.X_WS.R = frame(t, y.normalized());
        st.shape = src.shape;
        st.properties = src.properties;
        st.stiffness = src.stiffness;
        st.section_from = from;
        borrowed.push_back(i);
      }
      beam.stations.push_back(std::move(st));
    }
    if (!borrowed.empty()) {
      std::ostringstream o;
      o << label << ": " << borrowed.size() << " station(s) (";
      for (size_t b = 0; b < borrowed.size(); ++b) o << (b ? ", " : "") << borrowed[b];
      o << ") lie within " << format_significant(std::max(zone_start, zone_end), 3)
        << " m of a junction, where a plane cut is "
        << "ill-defined; they take the section of the nearest station outside (" << first_clean
        << (first_clean != last_clean ? " or " + std::to_string(last_clean) : "") << ")";
      sink.warning({}, o.str());
    }
    double max_size = 0.0;
    for (const auto& st : beam.stations) max_size = std::max(max_size, st.properties.max_width);
    beam.slenderness = fast_path_slenderness > 0.0 ? fast_path_slenderness : length / max_size;
    for (size_t i = 0; i + 1 < beam.stations.size(); ++i)
      beam.section_volume += 0.5 * (beam.stations[i].properties.area + beam.stations[i + 1].properties.area) *
                             (beam.stations[i + 1].s - beam.stations[i].s);
    out.beams.push_back(std::move(beam));
  }
  if (!ok) return std::nullopt;
  // The skeleton judged the slenderness of its whole centerline; a given one is judged here.
  if (cl.method == "user" && out.beams[0].slenderness < opt.fast_path.min_slenderness) {
    std::ostringstream o;
    o.precision(3);
    o << "part '" << name << "' is not slender enough for a beam along the given centerline (length over section "
      << "size " << out.beams[0].slenderness << " < " << opt.fast_path.min_slenderness
      << "); suggest making it a rigid body";
    sink.error({part.source_file, 0, 0}, o.str());
    return std::nullopt;
  }
  for (size_t j = 0; j < cl.junctions.size(); ++j) {
    BeamJunction junction;
    junction.position = cl.junctions[j];
    for (size_t k = 0; k < cl.branches.size(); ++k) {
      if (cl.branches[k].start_junction == int(j)) junction.ends.push_back({int(k), true});
      if (cl.branches[k].end_junction == int(j)) junction.ends.push_back({int(k), false});
    }
    if (junction.ends.size() >= 2) out.junctions.push_back(std::move(junction));
  }
  return out;
}

std::optional<ExtractedBeam> extract_beam(const importer::Part& part, const BeamExtractionOptions& opt,
                                          DiagnosticSink& sink) {
  auto extracted = extract_part(part, opt, sink);
  if (!extracted) return std::nullopt;
  if (extracted->beams.size() > 1)
    sink.warning({part.source_file, 0, 0}, "part '" + part.name + "' branches into " +
                                               std::to_string(extracted->beams.size()) +
                                               " beams; only the first is used here");
  return std::move(extracted->beams.front());
}

}  // namespace rf::topology
