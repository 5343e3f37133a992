// topology/fast_path_centerline.cpp — principal axis, cuts, centroid line, end extension, applicability.
#include "topology/fast_path_centerline.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "importer/mass_properties.hpp"
#include "topology/polyline.hpp"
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

}  // namespace

double distance_to_end(const importer::TriMesh& mesh, const Vec3& from, const Vec3& dir, double radius,
                       double reach) {
  // The farthest crossing of the ray with the surface within reach (Moller-Trumbore per triangle; two rays
  // per pass do not need a tree). It is exact for an end face even when the ray is not quite normal to it.
  double d_ray = 0.0;
  for (int f = 0; f < mesh.n_faces(); ++f) {
    const Vec3 a = mesh.V.row(mesh.F(f, 0)).transpose(), b = mesh.V.row(mesh.F(f, 1)).transpose(),
               c = mesh.V.row(mesh.F(f, 2)).transpose();
    const Vec3 e1 = b - a, e2 = c - a, q = dir.cross(e2);
    const double det = e1.dot(q);
    if (std::abs(det) < 1e-300) continue;
    const Vec3 r = from - a;
    const double u = r.dot(q) / det;
    if (u < 0.0 || u > 1.0) continue;
    const Vec3 w = r.cross(e1);
    const double v = dir.dot(w) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double t = e2.dot(w) / det;
    if (t > d_ray && t <= reach) d_ray = t;
  }
  if (d_ray > 0.0) return d_ray;
  // No crossing (the ray runs down a tube's bore): the farthest vertex near the ray.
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
  // Pass 1 cuts normal to the axis over its middle 80 %: near the ends of a curved part such a plane would
  // also cut the end face.
  std::vector<Vec3> P(n), T(n, axis);
  for (int i = 0; i < n; ++i) P[i] = mp.com_W + (t_min + (t_max - t_min) * (0.1 + 0.8 * i / (n - 1.0))) * axis;

  FastPathCenterline out;
  std::vector<Vec3> C;       // centroids of the last pass
  std::vector<double> R;     // section radii there
  std::vector<double> W;     // section widths there
  std::vector<Vec3> line;    // the smoothed centroid line extended to the end faces
  Vec3 y_prev = normal_to(axis, Vec3::UnitZ());
  bool all_closed = true;
  const int passes = std::max(opt.passes, 1);
  for (int pass = 0; pass < passes; ++pass) {
    DiagnosticSink pass_sink;  // only the last pass reports: earlier cuts are estimates
    C.clear(), R.clear(), W.clear();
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
      W.push_back(a.max_width);
    }
    if (pass + 1 == passes)
      for (const auto& d : pass_sink.diagnostics()) sink.error(d.loc, d.message);
    if (C.size() < 2) {
      sink.error({}, "part '" + part + "': fewer than two closed sections along the principal axis; "
                     "the fast path does not apply (give a centerline or use the skeleton)");
      return std::nullopt;
    }
    // A local quadratic fit of the centroids against the axis coordinate (tricube weights over a window of a
    // section width, and at least three cuts, each side: LOESS): gentle curvature is followed closely, while
    // centroids that jump with ridges, notches or chambers (shorter than a section) do not tilt the cuts.
    const int m = static_cast<int>(C.size());
    std::vector<double> tau(m);
    for (int i = 0; i < m; ++i) tau[i] = (C[i] - mp.com_W).dot(axis);
    const double tau0 = *std::min_element(tau.begin(), tau.end()), tau1 = *std::max_element(tau.begin(), tau.end());
    const double window = std::max(*std::max_element(W.begin(), W.end()), 3.5 * (tau1 - tau0) / std::max(m - 1, 1));
    // Beyond the first or last centroid the boundary fit is extended (a fit centred outside the data would
    // have too few points).
    auto curve = [&](double x, Vec3& p, Vec3& t) {
      const double xc = std::clamp(x, tau0, tau1);
      Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
      Eigen::Matrix3d B = Eigen::Matrix3d::Zero();  // rows: basis 1, u, u^2; columns: x, y, z
      for (int i = 0; i < m; ++i) {
        const double u = (tau[i] - xc) / window;
        if (std::abs(u) >= 1.0) continue;
        const double w = std::pow(1.0 - std::pow(std::abs(u), 3), 3);
        const Eigen::Vector3d phi(1.0, u, u * u);
        A += w * phi * phi.transpose();
        B += w * phi * C[i].transpose();
      }
      A(2, 2) += 1e-9 * A(0, 0);  // with only two cuts in the window the fit falls back to a line
      A(1, 1) += 1e-12 * A(0, 0);
      const Eigen::Matrix3d c = A.ldlt().solve(B);
      const double v = (x - xc) / window;
      p = (c.row(0) + v * c.row(1) + v * v * c.row(2)).transpose();
      t = (c.row(1) + 2.0 * v * c.row(2)).transpose().normalized();
    };
    Vec3 p_first, t_first, p_last, t_last;
    curve(tau0, p_first, t_first);
    curve(tau1, p_last, t_last);
    // Extend both ends along the end tangents to the part's surface (pass 1 left a tenth of the axis out at
    // each end, later passes a section radius at most).
    const double spacing = (p_last - p_first).norm() / (m - 1);
    const double reach = 2 * spacing + 0.15 * (t_max - t_min);
    const double d0 = distance_to_end(mesh, p_first, -t_first, 1.5 * R.front(), reach + 2 * R.front());
    const double d1 = distance_to_end(mesh, p_last, t_last, 1.5 * R.back(), reach + 2 * R.back());
    line.resize(n + 2);
    line.front() = p_first - d0 * t_first;
    line.back() = p_last + d1 * t_last;
    for (int i = 0; i < n; ++i) {
      Vec3 t;
      curve(tau0 + (tau1 - tau0) * i / (n - 1.0), line[i + 1], t);
    }
    // Next pass: cuts normal to this line, evenly spaced, one section radius from the ends after pass 1
    // (whose tangents are rough), a quarter of that after each further pass: the straight extension beyond
    // the last cut then hardly departs from a curved part's axis.
    const std::vector<double> cum = cumulative_length(line);
    const double margin = std::min(*std::max_element(R.begin(), R.end()), 0.25 * cum.back()) / std::pow(4.0, pass);
    for (int i = 0; i < n; ++i)
      sample_polyline(line, cum, margin + (cum.back() - 2 * margin) * i / (n - 1.0), P[i], T[i]);
  }

  for (const Vec3& q : line)
    if (!q.allFinite()) {
      sink.error({}, "part '" + part + "': the fast path found no usable centroid line (too few sections); "
                     "give a centerline or use the skeleton");
      return std::nullopt;
    }
  CenterlineBranch branch;
  branch.points = line;
  out.length = cumulative_length(line).back();
  out.max_section_size = *std::max_element(W.begin(), W.end());
  out.slenderness = out.length / out.max_section_size;
  // Bending: turning of the centroid line resampled at a spacing of at least the section size, so that
  // centroids moving with ridges or chambers (shorter than a section) do not count as curvature.
  {
    const std::vector<double> cum = cumulative_length(line);
    const double h = std::max(out.max_section_size, cum.back() / 16);
    const int m = std::max(2, static_cast<int>(std::floor(cum.back() / h)));
    std::vector<Vec3> Q(m + 1);
    Vec3 t;
    for (int i = 0; i <= m; ++i) sample_polyline(line, cum, cum.back() * i / m, Q[i], t);
    const double r_max = *std::max_element(R.begin(), R.end());
    for (int i = 1; i < m; ++i) {
      const Vec3 a = (Q[i] - Q[i - 1]).normalized(), b = (Q[i + 1] - Q[i]).normalized();
      out.max_bend = std::max(out.max_bend, std::acos(std::clamp(a.dot(b), -1.0, 1.0)) / (cum.back() / m) * r_max);
    }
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
