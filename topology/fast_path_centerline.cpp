// topology/fast_path_centerline.cpp — principal axis, cuts, centroid line, end extension, applicability.
#include "topology/fast_path_centerline.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "importer/mass_properties.hpp"
#include "topology/section_properties.hpp"

namespace rf::topology {

namespace {

std::string station_name(const std::string& part, int i, double s) {
  std::ostringstream o;
  o << "part '" << part << "', fast-path cut " << i << " (s = " << s << " m)";
  return o.str();
}

// A unit vector normal to `n`, continuing `previous` when possible (parallel transport by projection).
Vec3 normal_to(const Vec3& n, const Vec3& previous) {
  Vec3 y = previous - previous.dot(n) * n;
  if (y.norm() < 1e-6) {
    const Vec3 a = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    y = a - a.dot(n) * n;
  }
  return y.normalized();
}

// Tangents of a polyline: central differences inside, one-sided at the ends.
std::vector<Vec3> polyline_tangents(const std::vector<Vec3>& P) {
  const size_t n = P.size();
  std::vector<Vec3> T(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3 d = P[std::min(i + 1, n - 1)] - P[i == 0 ? 0 : i - 1];
    T[i] = d.normalized();
  }
  return T;
}

}  // namespace

double distance_to_end(const importer::TriMesh& mesh, const Vec3& from, const Vec3& dir, double radius,
                       double reach) {
  double d = 0.0;
  for (int i = 0; i < mesh.n_vertices(); ++i) {
    const Vec3 r = mesh.V.row(i).transpose() - from;
    const double a = r.dot(dir);
    if (a <= d || a > reach) continue;
    if ((r - a * dir).norm() <= radius) d = a;
  }
  return d;
}

std::optional<FastPathCenterline> compute_fast_path_centerline(const importer::TriMesh& mesh,
                                                               const MeshSlicer& slicer, const std::string& part,
                                                               const FastPathOptions& opt, DiagnosticSink& sink) {
  const int n = std::max(opt.n_slices, 4);
  // Principal axis: the axis of least inertia of the solid (volume moments of the closed surface).
  const importer::MassProperties mp = importer::compute_polyhedron_mass_properties(mesh, 1.0);
  if (!(mp.volume > 0.0)) {
    sink.error({}, "part '" + part + "': the surface encloses no volume; a beam needs a closed solid");
    return std::nullopt;
  }
  Eigen::SelfAdjointEigenSolver<Mat3> eig(mp.I_com_W);
  const Vec3 axis = eig.eigenvectors().col(0).normalized();
  double t_min = 1e300, t_max = -1e300;
  for (int i = 0; i < mesh.n_vertices(); ++i) {
    const double t = (mesh.V.row(i).transpose() - mp.com_W).dot(axis);
    t_min = std::min(t_min, t), t_max = std::max(t_max, t);
  }
  std::vector<Vec3> P(n), T(n, axis);
  for (int i = 0; i < n; ++i) P[i] = mp.com_W + (t_min + (t_max - t_min) * (i + 0.5) / n) * axis;

  std::vector<double> radius(n, 0.0);
  Vec3 y_prev = normal_to(axis, Vec3::UnitZ());
  bool all_closed = true;
  for (int pass = 0; pass < std::max(opt.passes, 1); ++pass) {
    DiagnosticSink pass_sink;  // only the last pass reports: earlier cuts are estimates
    std::vector<Vec3> C;
    std::vector<double> R;
    all_closed = true;
    for (int i = 0; i < n; ++i) {
      SectionPlane plane{P[i], T[i], normal_to(T[i], y_prev)};
      y_prev = plane.y_axis;
      SectionCut cut;
      const double s_est = (P[i] - P[0]).norm();
      if (!slice_section(slicer, plane, station_name(part, i, s_est), cut, pass_sink)) {
        all_closed = false;
        continue;
      }
      if (cut.shape.empty()) continue;
      const CrossSectionProperties a = compute_area_moments(cut.shape);
      C.push_back(plane.to_world(a.centroid));
      R.push_back(a.max_radius);
    }
    if (pass + 1 == std::max(opt.passes, 1))
      for (const auto& d : pass_sink.diagnostics()) sink.error(d.loc, d.message);
    if (C.size() < 2) {
      sink.error({}, "part '" + part + "': fewer than two closed sections along the principal axis; "
                     "the fast path does not apply (give a centerline or use the skeleton)");
      return std::nullopt;
    }
    P = C;
    radius = R;
    T = polyline_tangents(P);
  }

  // Extend both ends along the end tangents to the part's surface.
  FastPathCenterline out;
  const size_t m = P.size();
  const double spacing = (P.back() - P.front()).norm() / std::max<size_t>(m - 1, 1);
  const double d0 = distance_to_end(mesh, P.front(), -T.front(), 1.5 * radius.front(), 2 * spacing + 2 * radius.front());
  const double d1 = distance_to_end(mesh, P.back(), T.back(), 1.5 * radius.back(), 2 * spacing + 2 * radius.back());
  CenterlineBranch branch;
  branch.points.push_back(P.front() - d0 * T.front());
  for (const Vec3& p : P) branch.points.push_back(p);
  branch.points.push_back(P.back() + d1 * T.back());
  for (size_t i = 0; i + 1 < branch.points.size(); ++i) out.length += (branch.points[i + 1] - branch.points[i]).norm();
  double r_max = 0.0;
  for (double r : radius) r_max = std::max(r_max, r);
  out.max_section_size = 2.0 * r_max;
  out.slenderness = out.length / out.max_section_size;
  for (size_t i = 1; i + 1 < m; ++i) {
    const double ds = 0.5 * ((P[i + 1] - P[i]).norm() + (P[i] - P[i - 1]).norm());
    const double turn = std::acos(std::clamp(T[i - 1].dot(T[i + 1]), -1.0, 1.0)) / 2.0;
    out.max_bend = std::max(out.max_bend, turn / ds * radius[i]);
  }
  out.centerline.branches.push_back(std::move(branch));
  out.centerline.method = "fast path";

  std::ostringstream why;
  why.precision(3);
  out.applicable = all_closed;
  if (out.slenderness < opt.min_slenderness) {
    why << "part '" << part << "' is not slender enough for a beam: length " << out.length << " m over section size "
        << out.max_section_size << " m is " << out.slenderness << " (at least " << opt.min_slenderness
        << " needed); suggest making it a rigid body";
    sink.error({}, why.str());
    out.applicable = false;
  } else if (out.max_bend > opt.max_bend) {
    why << "part '" << part << "' bends too much for the fast path (curvature x section radius " << out.max_bend
        << " > " << opt.max_bend << "); give a centerline or use the skeleton";
    sink.error({}, why.str());
    out.applicable = false;
  }
  return out;
}

}  // namespace rf::topology
