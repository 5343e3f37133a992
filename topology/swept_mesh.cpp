// topology/swept_mesh.cpp — structured sweeps and polygon extrusions (generated, so tests know the exact shape).
#include "topology/swept_mesh.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace rf::topology {

SweepPath straight_path(const Vec3& start, const Vec3& end) {
  const Vec3 d = end - start;
  return {[=](double t) { return Vec3(start + t * d); }, [=](double) { return Vec3(d.normalized()); }};
}

SweepPath arc_path(double radius, double angle) {
  return {[=](double t) { return Vec3(radius * std::cos(angle * t), radius * std::sin(angle * t), 0.0); },
          [=](double t) { return Vec3(-std::sin(angle * t), std::cos(angle * t), 0.0); }};
}

namespace {
struct MeshBuilder {
  std::vector<Vec3> V;
  std::vector<Eigen::Vector3i> F;
  int add(const Vec3& p) {
    V.push_back(p);
    return static_cast<int>(V.size()) - 1;
  }
  void tri(int a, int b, int c) { F.emplace_back(a, b, c); }
  void quad(int a, int b, int c, int d) { tri(a, b, c), tri(a, c, d); }
  importer::TriMesh mesh() const {
    importer::TriMesh m;
    m.V.resize(V.size(), 3);
    m.F.resize(F.size(), 3);
    for (size_t i = 0; i < V.size(); ++i) m.V.row(i) = V[i].transpose();
    for (size_t i = 0; i < F.size(); ++i) m.F.row(i) = F[i].transpose();
    return m;
  }
};
}  // namespace

importer::TriMesh make_swept_tube(const SweepPath& path, const std::function<double(double)>& r_outer,
                                  const std::function<double(double)>& r_inner, int n_around, int n_along) {
  if (n_around < 3 || n_along < 1) throw std::invalid_argument("make_swept_tube: too few segments");
  MeshBuilder b;
  // Section frames by parallel transport of a normal, so rings do not twist.
  const Vec3 t0 = path.tangent(0.0);
  Vec3 u = (std::abs(t0.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX()).cross(t0).normalized();
  Vec3 t_prev = t0;
  const bool hollow = r_inner(0.0) > 0.0;
  std::vector<std::vector<int>> outer(n_along + 1), inner(n_along + 1);
  for (int i = 0; i <= n_along; ++i) {
    const double t = static_cast<double>(i) / n_along;
    const Vec3 c = path.point(t), tan = path.tangent(t);
    u = Eigen::Quaterniond::FromTwoVectors(t_prev, tan) * u;
    u = (u - u.dot(tan) * tan).normalized();
    t_prev = tan;
    const Vec3 w = tan.cross(u);
    for (int k = 0; k < n_around; ++k) {
      const double phi = 2.0 * M_PI * k / n_around;
      const Vec3 dir = std::cos(phi) * u + std::sin(phi) * w;
      outer[i].push_back(b.add(c + r_outer(t) * dir));
      if (hollow) inner[i].push_back(b.add(c + r_inner(t) * dir));
    }
  }
  for (int i = 0; i < n_along; ++i)
    for (int k = 0; k < n_around; ++k) {
      const int k1 = (k + 1) % n_around;
      b.quad(outer[i][k], outer[i][k1], outer[i + 1][k1], outer[i + 1][k]);
      if (hollow) b.quad(inner[i][k], inner[i + 1][k], inner[i + 1][k1], inner[i][k1]);
    }
  if (hollow) {
    for (int k = 0; k < n_around; ++k) {
      const int k1 = (k + 1) % n_around;
      b.quad(outer[0][k], inner[0][k], inner[0][k1], outer[0][k1]);
      b.quad(outer[n_along][k], outer[n_along][k1], inner[n_along][k1], inner[n_along][k]);
    }
  } else {
    const int c0 = b.add(path.point(0.0)), c1 = b.add(path.point(1.0));
    for (int k = 0; k < n_around; ++k) {
      const int k1 = (k + 1) % n_around;
      b.tri(c0, outer[0][k1], outer[0][k]);
      b.tri(c1, outer[n_along][k], outer[n_along][k1]);
    }
  }
  return b.mesh();
}

importer::TriMesh make_y_tube(double r, double L, int n_around, int n_along) {
  if (n_around < 4 || n_around % 2 || n_along < 1) throw std::invalid_argument("make_y_tube: bad resolution");
  constexpr double kPi = 3.14159265358979323846;
  MeshBuilder b;
  const int n = n_around;
  // Section frame of branch k: axis d, u = z, w = d x u; phi counter-clockwise about d from u. The side
  // sin(phi) > 0 (towards w) faces branch k - 1, the other branch k + 1; mirroring across their bisecting
  // plane maps phi to -phi, so branch k's junction vertex j is branch k+1's n - j on the side they share.
  Vec3 d[3], w[3];
  for (int k = 0; k < 3; ++k) {
    d[k] = Vec3(std::cos(2 * kPi * k / 3), std::sin(2 * kPi * k / 3), 0.0);
    w[k] = d[k].cross(Vec3::UnitZ());
  }
  auto point = [&](int k, int j, double t) {
    const double phi = 2 * kPi * j / n;
    return Vec3(t * d[k] + r * (std::cos(phi) * Vec3::UnitZ() + std::sin(phi) * w[k]));
  };
  auto mitre = [&](int j) { return r * std::abs(std::sin(2 * kPi * j / n)) / std::sqrt(3.0); };
  const int top = b.add(Vec3(0, 0, r)), bottom = b.add(Vec3(0, 0, -r));  // on all three mitres
  std::vector<std::vector<int>> ring0(3, std::vector<int>(n, -1));
  for (int k = 0; k < 3; ++k)
    for (int j = 1; j < n / 2; ++j) ring0[k][j] = b.add(point(k, j, mitre(j)));  // the side towards k - 1
  for (int k = 0; k < 3; ++k) {
    ring0[k][0] = top;
    ring0[k][n / 2] = bottom;
    for (int j = n / 2 + 1; j < n; ++j) ring0[k][j] = ring0[(k + 1) % 3][n - j];
  }
  for (int k = 0; k < 3; ++k) {
    std::vector<int> prev = ring0[k], ring(n);
    for (int i = 1; i <= n_along; ++i) {
      for (int j = 0; j < n; ++j) ring[j] = b.add(point(k, j, mitre(j) + (L - mitre(j)) * i / n_along));
      for (int j = 0; j < n; ++j) {
        const int j1 = (j + 1) % n;
        b.tri(prev[j], prev[j1], ring[j1]);
        b.tri(prev[j], ring[j1], ring[j]);
      }
      prev = ring;
    }
    const int c = b.add(L * d[k]);
    for (int j = 0; j < n; ++j) b.tri(c, prev[(j + 1) % n], prev[j]);
  }
  return b.mesh();
}

namespace {
// Ear clipping of a simple counter-clockwise polygon (a test-mesh helper: O(n^2) is fine for outlines of
// a few dozen vertices, and it keeps CGAL out of the generators).
std::vector<Eigen::Vector3i> ear_clip(const Polygon2& p) {
  std::vector<int> idx(p.size());
  for (size_t i = 0; i < p.size(); ++i) idx[i] = static_cast<int>(i);
  auto cross = [](const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b - a).x() * (c - a).y() - (c - a).x() * (b - a).y();
  };
  std::vector<Eigen::Vector3i> tris;
  while (idx.size() > 3) {
    bool clipped = false;
    for (size_t i = 0; i < idx.size(); ++i) {
      const int a = idx[(i + idx.size() - 1) % idx.size()], b = idx[i], c = idx[(i + 1) % idx.size()];
      if (cross(p[a], p[b], p[c]) <= 0) continue;
      bool empty = true;
      for (int j : idx) {
        if (j == a || j == b || j == c) continue;
        if (cross(p[a], p[b], p[j]) >= 0 && cross(p[b], p[c], p[j]) >= 0 && cross(p[c], p[a], p[j]) >= 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      tris.emplace_back(a, b, c);
      idx.erase(idx.begin() + static_cast<long>(i));
      clipped = true;
      break;
    }
    if (!clipped) throw std::invalid_argument("extrude_polygon: outline is not a simple polygon");
  }
  tris.emplace_back(idx[0], idx[1], idx[2]);
  return tris;
}
}  // namespace

importer::TriMesh extrude_polygon(const Polygon2& outline, double length, int n_along) {
  if (signed_area(outline) <= 0) throw std::invalid_argument("extrude_polygon: outline must be counter-clockwise");
  MeshBuilder b;
  const int n = static_cast<int>(outline.size());
  for (int i = 0; i <= n_along; ++i)
    for (const Vec2& q : outline) b.add(Vec3(q.x(), q.y(), length * i / n_along));
  for (int i = 0; i < n_along; ++i)
    for (int k = 0; k < n; ++k) {
      const int k1 = (k + 1) % n;
      b.quad(i * n + k, i * n + k1, (i + 1) * n + k1, (i + 1) * n + k);
    }
  for (const auto& t : ear_clip(outline)) {
    b.tri(t(0), t(2), t(1));
    b.tri(n_along * n + t(0), n_along * n + t(1), n_along * n + t(2));
  }
  return b.mesh();
}

Polygon2 rectangle_polygon(double w, double h) {
  return {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}};
}

Polygon2 i_section_polygon(double b, double h, double tf, double tw) {
  const double y = b / 2, z = h / 2, w = tw / 2, zi = h / 2 - tf;
  return {{-y, -z}, {y, -z}, {y, -zi}, {w, -zi}, {w, zi}, {y, zi}, {y, z},
          {-y, z},  {-y, zi}, {-w, zi}, {-w, -zi}, {-y, -zi}};
}

Polygon2 circle_polygon(double r, int n, bool clockwise) {
  Polygon2 p;
  for (int k = 0; k < n; ++k) {
    const double phi = (clockwise ? -1.0 : 1.0) * 2.0 * M_PI * k / n;
    p.emplace_back(r * std::cos(phi), r * std::sin(phi));
  }
  return p;
}

}  // namespace rf::topology
