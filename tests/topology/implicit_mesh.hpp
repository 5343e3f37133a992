// tests/topology/implicit_mesh.hpp — closed triangle surfaces of implicit solids (signed distance < 0 inside)
// by marching tetrahedra, for skeleton tests and benchmarks: unions of capsules (a Y), torus segments,
// bars with through holes, which the primitive meshes of the importer do not cover.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <vector>

#include "importer/assembly.hpp"

namespace rf::topology::test {

using Sdf = std::function<double(const Vec3&)>;

/// Distance from p to the segment ab.
inline double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

inline Sdf capsule(const Vec3& a, const Vec3& b, double r) {
  return [=](const Vec3& p) { return segment_distance(p, a, b) - r; };
}

/// Tube of radius r around the arc of radius R in the xy plane from angle 0 to `angle`, with round ends.
inline Sdf torus_segment(double R, double r, double angle) {
  return [=](const Vec3& p) {
    const double phi = std::atan2(p.y(), p.x());
    if (phi >= 0.0 && phi <= angle) return std::hypot(std::hypot(p.x(), p.y()) - R, p.z()) - r;
    const Vec3 a(R, 0, 0), b(R * std::cos(angle), R * std::sin(angle), 0);
    return std::min((p - a).norm(), (p - b).norm()) - r;
  };
}

/// Axis-aligned box of half sizes h centred at the origin (exact signed distance).
inline Sdf box(const Vec3& h) {
  return [=](const Vec3& p) {
    const Vec3 q = p.cwiseAbs() - h;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  };
}

inline Sdf unite(std::vector<Sdf> parts) {
  return [=](const Vec3& p) {
    double d = parts[0](p);
    for (size_t i = 1; i < parts.size(); ++i) d = std::min(d, parts[i](p));
    return d;
  };
}

/// `solid` minus an infinite cylinder of radius r along z through (x, y).
inline Sdf drill_z(Sdf solid, double x, double y, double r) {
  return [=](const Vec3& p) { return std::max(solid(p), r - std::hypot(p.x() - x, p.y() - y)); };
}

/// Marching tetrahedra on a grid of `cell` spacing over [lo, hi] (the solid must lie strictly inside):
/// each cube is split into the six Kuhn tetrahedra around its main diagonal, which neighbouring cubes share,
/// so the surface is closed and manifold; triangles face outward (from negative to positive values).
inline importer::TriMesh mesh_implicit(const Sdf& f, const Vec3& lo, const Vec3& hi, double cell) {
  const Eigen::Vector3i n = ((hi - lo) / cell).array().ceil().cast<int>();
  auto id = [&](int i, int j, int k) { return (static_cast<long>(k) * (n.y() + 1) + j) * (n.x() + 1) + i; };
  std::vector<double> value(static_cast<size_t>((n.x() + 1) * (n.y() + 1) * (n.z() + 1)));
  auto position = [&](long g) {
    const long i = g % (n.x() + 1), j = (g / (n.x() + 1)) % (n.y() + 1), k = g / ((n.x() + 1) * (n.y() + 1));
    return Vec3(lo + cell * Vec3(double(i), double(j), double(k)));
  };
  for (long g = 0; g < static_cast<long>(value.size()); ++g) {
    const double v = f(position(g));
    value[g] = std::abs(v) < 1e-12 ? 1e-12 : v;  // no vertex exactly on the surface
  }
  std::map<std::pair<long, long>, int> edge_vertex;
  std::vector<Vec3> verts;
  std::vector<std::array<int, 3>> tris;
  auto cut = [&](long a, long b) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    auto it = edge_vertex.find(key);
    if (it != edge_vertex.end()) return it->second;
    const double t = value[a] / (value[a] - value[b]);
    verts.push_back(position(a) + t * (position(b) - position(a)));
    return edge_vertex[key] = static_cast<int>(verts.size()) - 1;
  };
  auto emit = [&](int a, int b, int c, const Vec3& outward) {
    const Vec3 nrm = (verts[b] - verts[a]).cross(verts[c] - verts[a]);
    if (nrm.dot(outward) < 0) std::swap(b, c);
    tris.push_back({a, b, c});
  };
  static const int kTets[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i) {
        long corner[8];
        for (int c = 0; c < 8; ++c) corner[c] = id(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
        for (const auto& tet : kTets) {
          std::vector<long> in, out;
          for (int c : tet) (value[corner[c]] < 0 ? in : out).push_back(corner[c]);
          if (in.empty() || out.empty()) continue;
          Vec3 ci = Vec3::Zero(), co = Vec3::Zero();
          for (long g : in) ci += position(g) / double(in.size());
          for (long g : out) co += position(g) / double(out.size());
          const Vec3 outward = co - ci;
          if (in.size() == 1 || out.size() == 1) {
            const long apex = in.size() == 1 ? in[0] : out[0];
            const auto& others = in.size() == 1 ? out : in;
            emit(cut(apex, others[0]), cut(apex, others[1]), cut(apex, others[2]), outward);
          } else {
            const int a = cut(in[0], out[0]), b = cut(in[0], out[1]), c = cut(in[1], out[1]), d = cut(in[1], out[0]);
            emit(a, b, c, outward);
            emit(a, c, d, outward);
          }
        }
      }
  importer::TriMesh m;
  m.V.resize(static_cast<long>(verts.size()), 3);
  for (size_t v = 0; v < verts.size(); ++v) m.V.row(static_cast<long>(v)) = verts[v].transpose();
  m.F.resize(static_cast<long>(tris.size()), 3);
  for (size_t t = 0; t < tris.size(); ++t) m.F.row(static_cast<long>(t)) << tris[t][0], tris[t][1], tris[t][2];
  return m;
}

}  // namespace rf::topology::test
