// importer/mass_properties.cpp — closed-polyhedron and thin-shell mass properties, and the choice of method per part.
// Hand-written: none of our dependencies computes inertia of a triangle mesh (assimp does not; CGAL only
// gives volume), and the closed-form polyhedral integrals are short.
#include "importer/mass_properties.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "common/format_number.hpp"
#include "importer/part_label.hpp"
#include "importer/repair_mesh.hpp"

namespace rf::importer {
namespace {

Vec3 box_centre(const Eigen::MatrixXd& V) {
  if (V.rows() == 0) return Vec3::Zero();
  return 0.5 * (V.colwise().minCoeff() + V.colwise().maxCoeff()).transpose();
}

// Inertia about the centre of gravity from the second moment C = integral of (x - c)(x - c)^T dm.
Mat3 inertia_from_second_moment(const Mat3& C) { return C.trace() * Mat3::Identity() - C; }

}  // namespace

MassProperties compute_polyhedron_mass_properties(const TriMesh& mesh, double density) {
  MassProperties mp;
  mp.method = "closed polyhedron";
  const Vec3 c = box_centre(mesh.V);
  double intg[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};  // 1, x, y, z, x^2, y^2, z^2, xy, yz, zx
  auto sub = [](double w0, double w1, double w2, double& f1, double& f2, double& f3, double& g0, double& g1,
                double& g2) {
    const double t0 = w0 + w1, t1 = w0 * w0, t2 = t1 + w1 * t0;
    f1 = t0 + w2;
    f2 = t2 + w2 * f1;
    f3 = w0 * t1 + w1 * t2 + w2 * f2;
    g0 = f2 + w0 * (f1 + w0);
    g1 = f2 + w1 * (f1 + w1);
    g2 = f2 + w2 * (f1 + w2);
  };
  for (int f = 0; f < mesh.n_faces(); ++f) {
    const Vec3 p0 = mesh.V.row(mesh.F(f, 0)).transpose() - c, p1 = mesh.V.row(mesh.F(f, 1)).transpose() - c,
               p2 = mesh.V.row(mesh.F(f, 2)).transpose() - c;
    const Vec3 d = (p1 - p0).cross(p2 - p0);
    mp.area += 0.5 * d.norm();
    double f1x, f2x, f3x, g0x, g1x, g2x, f1y, f2y, f3y, g0y, g1y, g2y, f1z, f2z, f3z, g0z, g1z, g2z;
    sub(p0.x(), p1.x(), p2.x(), f1x, f2x, f3x, g0x, g1x, g2x);
    sub(p0.y(), p1.y(), p2.y(), f1y, f2y, f3y, g0y, g1y, g2y);
    sub(p0.z(), p1.z(), p2.z(), f1z, f2z, f3z, g0z, g1z, g2z);
    intg[0] += d.x() * f1x;
    intg[1] += d.x() * f2x;
    intg[2] += d.y() * f2y;
    intg[3] += d.z() * f2z;
    intg[4] += d.x() * f3x;
    intg[5] += d.y() * f3y;
    intg[6] += d.z() * f3z;
    intg[7] += d.x() * (p0.y() * g0x + p1.y() * g1x + p2.y() * g2x);
    intg[8] += d.y() * (p0.z() * g0y + p1.z() * g1y + p2.z() * g2y);
    intg[9] += d.z() * (p0.x() * g0z + p1.x() * g1z + p2.x() * g2z);
  }
  const double mult[10] = {1. / 6, 1. / 24, 1. / 24, 1. / 24, 1. / 60, 1. / 60, 1. / 60, 1. / 120, 1. / 120, 1. / 120};
  for (int i = 0; i < 10; ++i) intg[i] *= mult[i];
  mp.volume = intg[0];
  mp.mass = density * mp.volume;
  if (mp.volume == 0.0) {
    mp.com_W = c;
    return mp;
  }
  const Vec3 g(intg[1] / intg[0], intg[2] / intg[0], intg[3] / intg[0]);
  Mat3 S;  // integral of x x^T dV about the box centre
  S << intg[4], intg[7], intg[9], intg[7], intg[5], intg[8], intg[9], intg[8], intg[6];
  const Mat3 C = density * (S - intg[0] * g * g.transpose());
  mp.I_com_W = inertia_from_second_moment(C);
  mp.com_W = g + c;
  return mp;
}

MassProperties compute_thin_shell_mass_properties(const TriMesh& mesh, double thickness, double density) {
  MassProperties mp;
  mp.method = "thin shell";
  const Vec3 c = box_centre(mesh.V);
  Vec3 s1 = Vec3::Zero();
  Mat3 S2 = Mat3::Zero();
  for (int f = 0; f < mesh.n_faces(); ++f) {
    const Vec3 a = mesh.V.row(mesh.F(f, 0)).transpose() - c, b = mesh.V.row(mesh.F(f, 1)).transpose() - c,
               d = mesh.V.row(mesh.F(f, 2)).transpose() - c;
    const double A = 0.5 * (b - a).cross(d - a).norm();
    const Vec3 s = a + b + d;
    mp.area += A;
    s1 += A * s / 3.0;
    S2 += A / 12.0 * (a * a.transpose() + b * b.transpose() + d * d.transpose() + s * s.transpose());
  }
  mp.volume = mp.area * thickness;
  const double rho_t = density * thickness;
  mp.mass = rho_t * mp.area;
  if (mp.area == 0.0) {
    mp.com_W = c;
    return mp;
  }
  const Vec3 g = s1 / mp.area;
  mp.I_com_W = inertia_from_second_moment(rho_t * (S2 - mp.area * g * g.transpose()));
  mp.com_W = g + c;
  return mp;
}

TriMesh world_mesh(const Part& part) {
  TriMesh w;
  w.V.resize(part.mesh.V.rows(), 3);
  for (int v = 0; v < part.mesh.n_vertices(); ++v)
    w.V.row(v) = part.X_WP.act(part.scale.cwiseProduct(part.mesh.V.row(v).transpose())).transpose();
  w.F = part.mesh.F;
  if (part.scale.prod() < 0) w.F.col(1).swap(w.F.col(2));
  return w;
}

std::optional<MassProperties> compute_part_mass_properties(const Part& part, const ImportOptions& options,
                                                           const LinkInertial* link_inertial,
                                                           DiagnosticSink& sink) {
  const SourceLoc loc{part.source_file};
  const std::string who = part_label(part.name, part.source_file);
  const RepairReport& rep = part.repair;
  if (part.mesh.n_faces() == 0) return std::nullopt;
  const TriMesh W = world_mesh(part);
  auto from_inertial = [&](const std::string& why) {
    sink.warning(loc, who + why + "; using the <inertial> of URDF link '" + link_inertial->link + "' (mass " +
                          format_significant(link_inertial->mass, 4) + " kg) instead");
    MassProperties mp;
    mp.method = "urdf inertial";
    mp.mass = link_inertial->mass;
    mp.volume = options.density > 0 ? link_inertial->mass / options.density : 0.0;
    mp.com_W = link_inertial->com_W;
    mp.I_com_W = link_inertial->I_com_W;
    return mp;
  };
  if (rep.closed()) {
    if (rep.n_overlapping_shells > 0) {
      const std::string why = std::to_string(rep.n_overlapping_shells) +
                              " closed shells overlap, so adding their volumes would count the overlap twice";
      if (link_inertial && options.prefer_urdf_inertials) return from_inertial(why);
      std::vector<int> group(rep.shells.size());
      for (size_t s = 0; s < rep.shells.size(); ++s) {
        int g = static_cast<int>(s);
        for (int guard = 0; rep.shells[g].parent >= 0 && guard < 1000; ++guard) g = rep.shells[g].parent;
        group[s] = g;
      }
      bool exact = true;
      const std::vector<int> shell_of_face = face_shells(W);
      MassProperties mp = compute_union_mass_properties(W, shell_of_face, group, options.density,
                                                        options.union_max_slabs, &exact);
      const std::string accuracy =
          exact ? "exact for the polyhedra"
                : "approximate: more than " + std::to_string(options.union_max_slabs) +
                      " slab levels, merged; raise --union-slabs for an exact result";
      sink.warning(loc, who + why + "; mass properties integrated over their union (volume " +
                            format_significant(mp.volume, 4) + " m^3, " + accuracy + ")");
      return mp;
    }
    MassProperties mp = compute_polyhedron_mass_properties(W, options.density);
    if (!(mp.volume > 0)) {
      sink.warning(loc, who + "closed surface encloses no volume (" + format_significant(mp.volume, 4) +
                            " m^3); no mass properties");
      return std::nullopt;
    }
    return mp;
  }
  std::ostringstream why;
  why << "surface is open (" << rep.n_boundary_loops << " boundary loops, " << rep.n_boundary_edges
      << " boundary edges, " << rep.n_non_manifold_edges << " non-manifold edges)";
  if (link_inertial && options.prefer_urdf_inertials) return from_inertial(why.str());
  switch (options.open_part) {
    case OpenPartFallback::None:
      sink.warning(loc, who + why.str() + ", so it has no volume; no mass properties" +
                            (options.open_part_advice.empty() ? "" : " (" + options.open_part_advice + ")"));
      return std::nullopt;
    case OpenPartFallback::ThinShell: {
      MassProperties mp = compute_thin_shell_mass_properties(W, options.shell_thickness, options.density);
      sink.warning(loc, who + why.str() + "; mass properties of a thin shell " +
                            format_significant(options.shell_thickness, 4) + " m thick");
      return mp;
    }
    case OpenPartFallback::Given: {
      MassProperties mp = compute_thin_shell_mass_properties(W, 1.0, 1.0);
      const double k = mp.mass > 0 ? options.given_mass / mp.mass : 0.0;
      mp.I_com_W *= k;
      mp.mass = options.given_mass;
      mp.volume = 0.0;
      mp.method = "given";
      sink.warning(loc, who + why.str() + "; using the given mass " + format_significant(options.given_mass, 4) +
                            " kg spread over its surface");
      return mp;
    }
  }
  return std::nullopt;
}

}  // namespace rf::importer
