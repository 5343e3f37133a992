// topology/extract_beam.cpp — stations along a centerline: cut, properties, continuous frames, stiffness.
#include "topology/extract_beam.hpp"

#include <cmath>
#include <sstream>

#include "importer/mass_properties.hpp"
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

std::string where(const std::string& part, int i, double s) {
  std::ostringstream o;
  o << "part '" << part << "', station " << i << " (s = " << s << " m)";
  return o.str();
}

}  // namespace

std::optional<ExtractedBeam> extract_beam(const importer::Part& part, const BeamExtractionOptions& opt,
                                          DiagnosticSink& sink) {
  const std::string& name = part.name;
  if (!part.repair.closed()) {
    std::ostringstream o;
    o << "part '" << name << "': the surface is not closed (" << part.repair.n_boundary_loops << " hole(s), "
      << part.repair.n_non_manifold_edges << " non-manifold edge(s)); sections need a closed solid";
    sink.error({part.source_file, 0, 0}, o.str());
    return std::nullopt;
  }
  const importer::TriMesh mesh = importer::world_mesh(part);
  const MeshSlicer slicer(mesh);
  ExtractedBeam beam;
  beam.part = name;
  beam.mesh_volume = importer::compute_polyhedron_mass_properties(mesh, 1.0).volume;
  if (opt.centerline) {
    if (opt.centerline->branches.empty() || opt.centerline->branches[0].points.size() < 2) {
      sink.error({}, "part '" + name + "': the given centerline needs at least two points");
      return std::nullopt;
    }
    beam.centerline = *opt.centerline;
  } else {
    DiagnosticSink fp_sink;
    auto fp = compute_fast_path_centerline(mesh, slicer, name, opt.fast_path, fp_sink);
    for (const auto& d : fp_sink.diagnostics()) sink.error(d.loc.file.empty() ? SourceLoc{part.source_file, 0, 0} : d.loc, d.message);
    if (!fp || !fp->applicable) return std::nullopt;
    beam.centerline = fp->centerline;
    beam.slenderness = fp->slenderness;
  }
  const std::vector<Vec3>& P = beam.centerline.branches[0].points;
  const std::vector<double> cum = cumulative_length(P);
  beam.length = cum.back();
  if (!(beam.length > 0.0)) {
    sink.error({}, "part '" + name + "': the centerline has zero length");
    return std::nullopt;
  }

  const int n = std::max(opt.n_stations, 2);
  Vec3 y_prev = Vec3::Zero();
  bool ok = true;
  double max_size = 0.0;
  for (int i = 0; i < n; ++i) {
    BeamStation st;
    st.s = beam.length * i / (n - 1);
    Vec3 p, t;
    sample_polyline(P, cum, st.s, p, t);
    // End stations sit on the end faces; their cut is taken just inside.
    const double inset = opt.end_inset * beam.length;
    const Vec3 cut_at = i == 0 ? Vec3(p + inset * t) : (i == n - 1 ? Vec3(p - inset * t) : p);
    // In-plane y: the previous station's carried over (rotation-minimising), any normal at the start.
    Vec3 y = y_prev - y_prev.dot(t) * t;
    if (y.norm() < 1e-6) {
      const Vec3 a = std::abs(t.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
      y = a - a.dot(t) * t;
    }
    y.normalize();
    const SectionPlane plane{cut_at, t, y};
    SectionCut cut;
    if (!slice_section(slicer, plane, where(name, i, st.s), cut, sink) || cut.shape.empty()) {
      ok = false;
      y_prev = y;
      continue;
    }
    CrossSectionProperties a = compute_section_properties(cut.shape, opt.torsion);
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
    st.X_WS.p = p;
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
    max_size = std::max(max_size, a.max_width);
    beam.stations.push_back(std::move(st));
  }
  if (!ok) return std::nullopt;
  if (beam.slenderness == 0.0) {
    beam.slenderness = beam.length / max_size;
    if (beam.slenderness < opt.fast_path.min_slenderness) {
      std::ostringstream o;
      o.precision(3);
      o << "part '" << name << "' is not slender enough for a beam along the given centerline (length over section "
        << "size " << beam.slenderness << " < " << opt.fast_path.min_slenderness << "); suggest making it a rigid body";
      sink.error({part.source_file, 0, 0}, o.str());
      return std::nullopt;
    }
  }
  for (size_t i = 0; i + 1 < beam.stations.size(); ++i)
    beam.section_volume += 0.5 * (beam.stations[i].properties.area + beam.stations[i + 1].properties.area) *
                           (beam.stations[i + 1].s - beam.stations[i].s);
  return beam;
}

}  // namespace rf::topology
