// topology/section_properties.cpp — polygon integrals for the moments; a quadratic-triangle warping solve for J.
#include "topology/section_properties.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <array>
#include <cmath>
#include <list>
#include <map>
#include <stdexcept>
#include <vector>

namespace rf::topology {

namespace {

// Green's theorem sums of one closed loop about the origin `o`: A, int y, int z, int y^2, int z^2, int yz.
void add_loop_integrals(const Polygon2& p, const Vec2& o, double s[6]) {
  for (size_t i = 0, n = p.size(); i < n; ++i) {
    const Vec2 a = p[i] - o, b = p[(i + 1) % n] - o;
    const double c = a.x() * b.y() - b.x() * a.y();
    s[0] += c / 2.0;
    s[1] += (a.x() + b.x()) * c / 6.0;
    s[2] += (a.y() + b.y()) * c / 6.0;
    s[3] += (a.x() * a.x() + a.x() * b.x() + b.x() * b.x()) * c / 12.0;
    s[4] += (a.y() * a.y() + a.y() * b.y() + b.y() * b.y()) * c / 12.0;
    s[5] += (a.x() * b.y() + 2.0 * a.x() * a.y() + 2.0 * b.x() * b.y() + b.x() * a.y()) * c / 24.0;
  }
}

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;
using Mesher = CGAL::Delaunay_mesher_2<Cdt, Criteria>;

// Marks faces inside material: flood fill by nesting level across constrained edges, odd levels are
// material (the outer boundary is crossed once, a hole twice). Same scheme as CGAL's polygon
// triangulation example; done here so the mesher refines material only.
void mark_material(Cdt& cdt) {
  std::map<Cdt::Face_handle, int> level;
  std::list<Cdt::Edge> border;
  auto flood = [&](Cdt::Face_handle start, int index) {
    std::list<Cdt::Face_handle> queue{start};
    while (!queue.empty()) {
      Cdt::Face_handle f = queue.front();
      queue.pop_front();
      if (level.count(f)) continue;
      level[f] = index;
      for (int i = 0; i < 3; ++i) {
        Cdt::Face_handle n = f->neighbor(i);
        if (level.count(n)) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i)))
          border.push_back(Cdt::Edge(f, i));
        else
          queue.push_back(n);
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!border.empty()) {
    const Cdt::Edge e = border.front();
    border.pop_front();
    Cdt::Face_handle n = e.first->neighbor(e.second);
    if (!level.count(n)) flood(n, level[e.first] + 1);
  }
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) {
    auto it = level.find(f);
    f->set_in_domain(it != level.end() && it->second % 2 == 1);
  }
}

// Douglas-Peucker simplification of a closed loop to within `tol`: a slice of a finely tessellated part has
// many nearly collinear points, some a hair apart, which would only force a needlessly fine (and slow)
// section mesh. Moments are still integrated on the exact loop; only the torsion mesh uses this one.
Polygon2 simplify_loop(const Polygon2& p, double tol) {
  const size_t n = p.size();
  if (n <= 4) return p;
  size_t far = 0;
  for (size_t i = 1; i < n; ++i)
    if ((p[i] - p[0]).squaredNorm() > (p[far] - p[0]).squaredNorm()) far = i;
  std::vector<char> keep(n, 0);
  keep[0] = keep[far] = 1;
  std::vector<std::pair<size_t, size_t>> stack{{0, far}, {far, n}};  // index n stands for 0 again
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const Vec2 pa = p[a], pb = p[b % n], ab = pb - pa;
    double worst = -1.0;
    size_t at = a;
    for (size_t i = a + 1; i < b; ++i) {
      const Vec2 ap = p[i] - pa;
      const double len2 = ab.squaredNorm();
      const double d = len2 > 0 ? std::abs(ab.x() * ap.y() - ab.y() * ap.x()) / std::sqrt(len2) : ap.norm();
      if (d > worst) worst = d, at = i;
    }
    if (worst > tol) {
      keep[at] = 1;
      stack.push_back({a, at});
      stack.push_back({at, b});
    }
  }
  Polygon2 out;
  for (size_t i = 0; i < n; ++i)
    if (keep[i]) out.push_back(p[i]);
  return out.size() >= 3 ? out : p;
}

}  // namespace

CrossSectionProperties compute_area_moments(const SectionShape& shape) {
  if (shape.empty()) throw std::invalid_argument("compute_area_moments: empty section");
  const Vec2 o = shape.regions.front().outer.front();  // a nearby origin keeps the sums well conditioned
  double s[6] = {0, 0, 0, 0, 0, 0};
  for (const auto& r : shape.regions) {
    add_loop_integrals(r.outer, o, s);
    for (const auto& h : r.holes) add_loop_integrals(h, o, s);
  }
  CrossSectionProperties p;
  p.area = s[0];
  const Vec2 c(s[1] / s[0], s[2] / s[0]);
  p.centroid = o + c;
  p.I_z = s[3] - p.area * c.x() * c.x();
  p.I_y = s[4] - p.area * c.y() * c.y();
  p.I_yz = s[5] - p.area * c.x() * c.y();
  p.polar = p.I_y + p.I_z;
  // Principal axes: eigenvectors of the second-moment matrix [[int y^2, int yz], [int yz, int z^2]];
  // axis 1 is the direction of largest spread, so I_1 (about axis 1) is the smaller moment.
  Eigen::Matrix2d S;
  S << p.I_z, p.I_yz, p.I_yz, p.I_y;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(S);
  const Vec2 u1 = eig.eigenvectors().col(1);
  p.principal_angle = std::atan2(u1.y(), u1.x());
  p.I_1 = eig.eigenvalues()(0);  // int (distance from axis 1)^2
  p.I_2 = eig.eigenvalues()(1);
  const Vec2 u2(-u1.y(), u1.x());
  Vec2 lo = Vec2::Constant(1e300), hi = Vec2::Constant(-1e300);
  for (const auto& r : shape.regions)
    for (const auto& q : r.outer) {
      p.max_radius = std::max(p.max_radius, (q - p.centroid).norm());
      const Vec2 a(q.dot(u1), q.dot(u2));
      lo = lo.cwiseMin(a), hi = hi.cwiseMax(a);
    }
  p.max_width = (hi - lo).maxCoeff();
  return p;
}

namespace {

struct WarpingSolution {
  double torsion_constant = 0.0;
  int n_triangles = 0;
  bool has_shear = false;
  double shear_energy_1[2] = {0, 0}, shear_energy_2[2] = {0, 0};
  double I_1 = 0.0, I_2 = 0.0, area = 0.0;
};

// Degree-4 rule on the triangle (Dunavant 1985, 6 points): the flexure loads and energies hold y^2 and
// products of gradients with it, beyond the 3-point rule's degree 2.
constexpr double kDunavant4[6][4] = {
    {0.108103018168070, 0.445948490915965, 0.445948490915965, 0.223381589678011},
    {0.445948490915965, 0.108103018168070, 0.445948490915965, 0.223381589678011},
    {0.445948490915965, 0.445948490915965, 0.108103018168070, 0.223381589678011},
    {0.816847572980459, 0.091576213509771, 0.091576213509771, 0.109951743655322},
    {0.091576213509771, 0.816847572980459, 0.091576213509771, 0.109951743655322},
    {0.091576213509771, 0.091576213509771, 0.816847572980459, 0.109951743655322}};

// Values and gradients of the 6-node triangle's shape functions at barycentric point L.
void quadratic_shape(const double L[3], const Vec2 gL[3], double N[6], Vec2 g[6]) {
  for (int i = 0; i < 3; ++i) {
    N[i] = L[i] * (2.0 * L[i] - 1.0);
    g[i] = (4.0 * L[i] - 1.0) * gL[i];
  }
  N[3] = 4.0 * L[0] * L[1];
  N[4] = 4.0 * L[1] * L[2];
  N[5] = 4.0 * L[2] * L[0];
  g[3] = 4.0 * (L[1] * gL[0] + L[0] * gL[1]);
  g[4] = 4.0 * (L[2] * gL[1] + L[1] * gL[2]);
  g[5] = 4.0 * (L[0] * gL[2] + L[2] * gL[0]);
}

// One triangulation and factorisation for the torsion warping and, with `shear`, the four flexure solves.
// The mesh is in principal axes through the centroid: x along axis 1, y along axis 2.
WarpingSolution solve_warping(const SectionShape& shape, const TorsionOptions& options, bool shear) {
  const CrossSectionProperties m = compute_area_moments(shape);
  const Vec2 c = m.centroid;
  const Eigen::Matrix2d R_T = Eigen::Rotation2Dd(-m.principal_angle).toRotationMatrix();
  Cdt cdt;
  const double tol = 2e-5 * std::max(m.max_width, std::sqrt(m.area));
  auto insert_loop = [&](const Polygon2& loop) {
    std::vector<K::Point_2> pts;
    for (const Vec2& q : simplify_loop(loop, tol)) {
      const Vec2 x = R_T * (q - c);
      pts.emplace_back(x.x(), x.y());
    }
    cdt.insert_constraint(pts.begin(), pts.end(), true);
  };
  for (const auto& r : shape.regions) {
    insert_loop(r.outer);
    for (const auto& h : r.holes) insert_loop(h);
  }
  mark_material(cdt);
  // Refinement: angle bound B = 0.125 (about 20.7 degrees), edges no longer than what gives about
  // target_triangles triangles of that quality over the area.
  const double size = std::sqrt(m.area / (0.3 * std::max(options.target_triangles, 10)));
  Mesher mesher(cdt, Criteria(0.125, size));
  mesher.init(true);
  // Step by step with a cap: on degenerate loops (a self-intersecting vessel's cut, slivers a hair apart) the
  // angle bound makes the mesher refine towards zero size and run for minutes; such a section is reported.
  const std::size_t cap = cdt.number_of_vertices() + 50 * static_cast<std::size_t>(std::max(options.target_triangles, 10));
  while (mesher.step_by_step_refine_mesh())
    if (cdt.number_of_vertices() > cap)
      throw std::runtime_error("the torsion mesh did not settle within " + std::to_string(cap) +
                               " vertices (the section's outline is degenerate or self-intersecting)");

  // Quadratic (6-node) triangles: corner nodes are the triangulation vertices, mid-edge nodes are added.
  std::map<Cdt::Vertex_handle, int> corner;
  std::map<std::pair<int, int>, int> midside;
  struct Element { int n[6]; Vec2 x[3]; };
  std::vector<Element> elements;
  int n_nodes = 0;
  auto corner_id = [&](Cdt::Vertex_handle v) {
    auto it = corner.find(v);
    if (it != corner.end()) return it->second;
    corner[v] = n_nodes;
    return n_nodes++;
  };
  auto mid_id = [&](int a, int b) {
    const std::pair<int, int> key(std::min(a, b), std::max(a, b));
    auto it = midside.find(key);
    if (it != midside.end()) return it->second;
    midside[key] = n_nodes;
    return n_nodes++;
  };
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    Element e;
    for (int i = 0; i < 3; ++i) {
      e.n[i] = corner_id(f->vertex(i));
      e.x[i] = Vec2(f->vertex(i)->point().x(), f->vertex(i)->point().y());
    }
    e.n[3] = mid_id(e.n[0], e.n[1]);
    e.n[4] = mid_id(e.n[1], e.n[2]);
    e.n[5] = mid_id(e.n[2], e.n[0]);
    elements.push_back(e);
  }
  WarpingSolution out;
  out.n_triangles = static_cast<int>(elements.size());

  // Gradients of the barycentric coordinates, per element (zero-area slivers add nothing).
  std::vector<std::array<Vec2, 3>> grads(elements.size());
  std::vector<double> areas(elements.size(), 0.0);
  for (std::size_t k = 0; k < elements.size(); ++k) {
    const Vec2 &a = elements[k].x[0], &b = elements[k].x[1], &d = elements[k].x[2];
    const double twice_area = (b - a).x() * (d - a).y() - (d - a).x() * (b - a).y();
    if (twice_area <= 0.0) continue;
    areas[k] = twice_area / 2.0;
    grads[k][0] = Vec2(b.y() - d.y(), d.x() - b.x()) / twice_area;
    grads[k][1] = Vec2(d.y() - a.y(), a.x() - d.x()) / twice_area;
    grads[k][2] = Vec2(a.y() - b.y(), b.x() - a.x()) / twice_area;
  }

  // Stiffness and torsion load with the 3-point interior rule (degree 2), exact for both (gradients are
  // linear; the load is a coordinate times a gradient).
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(elements.size() * 36);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n_nodes);
  const double qp[3][3] = {{2.0 / 3, 1.0 / 6, 1.0 / 6}, {1.0 / 6, 2.0 / 3, 1.0 / 6}, {1.0 / 6, 1.0 / 6, 2.0 / 3}};
  for (std::size_t k = 0; k < elements.size(); ++k) {
    if (areas[k] == 0.0) continue;
    const Element& e = elements[k];
    Eigen::Matrix<double, 6, 6> Ke = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> fe = Eigen::Matrix<double, 6, 1>::Zero();
    const double w = areas[k] / 3.0;
    for (const auto& L : qp) {
      double N[6];
      Vec2 g[6];
      quadratic_shape(L, grads[k].data(), N, g);
      const Vec2 x = L[0] * e.x[0] + L[1] * e.x[1] + L[2] * e.x[2];
      for (int i = 0; i < 6; ++i) {
        fe(i) += w * (x.y() * g[i].x() - x.x() * g[i].y());
        for (int j = 0; j < 6; ++j) Ke(i, j) += w * g[i].dot(g[j]);
      }
    }
    for (int i = 0; i < 6; ++i) {
      f(e.n[i]) += fe(i);
      for (int j = 0; j < 6; ++j) trip.emplace_back(e.n[i], e.n[j], Ke(i, j));
    }
  }
  // omega is defined up to a constant on each connected piece of the section: fix it at one node of each
  // by a unit diagonal (each piece's load is self-equilibrated, so the solution is unchanged elsewhere).
  std::vector<int> root(n_nodes);
  for (int i = 0; i < n_nodes; ++i) root[i] = i;
  auto find = [&](int i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  for (const Element& e : elements)
    for (int i = 1; i < 6; ++i) root[find(e.n[i])] = find(e.n[0]);
  std::vector<char> pinned(n_nodes, 0);
  int n_pieces = 0;
  for (int i = 0; i < n_nodes; ++i)
    if (!pinned[find(i)]) pinned[find(i)] = 1, ++n_pieces;
  Eigen::SparseMatrix<double> Kmat(n_nodes, n_nodes);
  Kmat.setFromTriplets(trip.begin(), trip.end());
  Kmat.prune([&](int i, int j, double) { return !pinned[i] && !pinned[j]; });
  for (int i = 0; i < n_nodes; ++i)
    if (pinned[i]) {
      Kmat.coeffRef(i, i) = 1.0;
      f(i) = 0.0;
    }
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(Kmat);
  if (solver.info() != Eigen::Success) throw std::runtime_error("torsion solve: factorisation failed");
  const Eigen::VectorXd omega = solver.solve(f);
  out.torsion_constant = m.polar - f.dot(omega);
  // Separate pieces do not share their shear flow: the flexure loads are not self-equilibrated piece by
  // piece, so the solve below does not apply to them.
  if (!shear || n_pieces != 1) return out;

  // Flexure. Every integral below runs over the degree-4 points of the mesh: shape values and gradients,
  // position, weight.
  auto for_each_point = [&](auto&& visit) {
    for (std::size_t k = 0; k < elements.size(); ++k) {
      if (areas[k] == 0.0) continue;
      const Element& e = elements[k];
      for (const auto& q : kDunavant4) {
        double N[6];
        Vec2 g[6];
        quadratic_shape(q, grads[k].data(), N, g);
        visit(e, N, g, Vec2(q[0] * e.x[0] + q[1] * e.x[1] + q[2] * e.x[2]), q[3] * areas[k]);
      }
    }
  };
  // Mesh moments first, so the loads balance exactly on this mesh (its loops are simplified).
  double A = 0.0;
  Vec2 first = Vec2::Zero(), second = Vec2::Zero();
  for_each_point([&](const Element&, const double*, const Vec2*, const Vec2& x, double w) {
    A += w;
    first += w * x;
  });
  const Vec2 c_mesh = first / A;
  for_each_point([&](const Element&, const double*, const Vec2*, const Vec2& x, double w) {
    second += w * (x - c_mesh).cwiseProduct(x - c_mesh);
  });
  // Load columns: for V along axis a (a = 0: axis 1 = x, a = 1: axis 2 = y), psi_a from laplace psi = -x_a
  // (weak form int grad psi . grad v = int x_a v) and psi_b from int grad psi . grad v = -int e . grad v, with
  // e = (x_b^2 / 2) along axis a, b the other axis: tau = grad psi_a + c (grad psi_b + e) then has
  // div = -x_a and, from Beltrami-Michell (laplace tau_a = -1 / (1 + nu)), curl d tau_b/dx_a - d tau_a/dx_b
  // = c x_b for a = 0 (-c x_b for a = 1); on the circle it is Timoshenko & Goodier's (§122) field.
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(n_nodes, 4);
  for_each_point([&](const Element& e, const double* N, const Vec2* g, const Vec2& x_mesh, double w) {
    const Vec2 x = x_mesh - c_mesh;
    for (int i = 0; i < 6; ++i) {
      F(e.n[i], 0) += w * x.x() * N[i];
      F(e.n[i], 1) -= w * 0.5 * x.y() * x.y() * g[i].x();
      F(e.n[i], 2) += w * x.y() * N[i];
      F(e.n[i], 3) -= w * 0.5 * x.x() * x.x() * g[i].y();
    }
  });
  for (int i = 0; i < n_nodes; ++i)
    if (pinned[i]) F.row(i).setZero();
  const Eigen::MatrixXd psi = solver.solve(F);
  // Energies S0 = int |grad psi_a|^2 and S2 = int |grad psi_b + e|^2. The cross term
  // int grad psi_a . (grad psi_b + e) is zero: it is psi_b's weak form tested with psi_a.
  double S[2][2] = {{0, 0}, {0, 0}};
  for_each_point([&](const Element& e, const double*, const Vec2* g, const Vec2& x_mesh, double w) {
    const Vec2 x = x_mesh - c_mesh;
    for (int a = 0; a < 2; ++a) {
      Vec2 ga = Vec2::Zero(), gb = Vec2::Zero();
      for (int i = 0; i < 6; ++i) ga += psi(e.n[i], 2 * a) * g[i], gb += psi(e.n[i], 2 * a + 1) * g[i];
      const double xb = a == 0 ? x.y() : x.x();
      gb[a] += 0.5 * xb * xb;
      S[a][0] += w * ga.squaredNorm();
      S[a][1] += w * gb.squaredNorm();
    }
  });
  out.has_shear = true;
  for (int j = 0; j < 2; ++j) out.shear_energy_1[j] = S[0][j], out.shear_energy_2[j] = S[1][j];
  out.area = A;
  out.I_1 = second.y();  // int (distance from axis 1)^2: carries the bending of shear along axis 2
  out.I_2 = second.x();
  return out;
}

}  // namespace

Vec2 CrossSectionProperties::shear_coefficients(double nu) const {
  if (!has_shear) return Vec2::Zero();
  const double c = nu / (1.0 + nu);
  auto k = [&](const double s[2], double I) { return I * I / (shear_area * (s[0] + c * c * s[1])); };
  return Vec2(k(shear_energy_1, shear_I_2), k(shear_energy_2, shear_I_1));
}

double compute_torsion_constant(const SectionShape& shape, const TorsionOptions& options, int* n_triangles) {
  const WarpingSolution w = solve_warping(shape, options, false);
  if (n_triangles) *n_triangles = w.n_triangles;
  return w.torsion_constant;
}

CrossSectionProperties compute_section_properties(const SectionShape& shape, const TorsionOptions& options) {
  CrossSectionProperties p = compute_area_moments(shape);
  const WarpingSolution w = solve_warping(shape, options, true);
  p.torsion_constant = w.torsion_constant;
  p.n_triangles = w.n_triangles;
  p.has_shear = w.has_shear;
  for (int j = 0; j < 2; ++j) p.shear_energy_1[j] = w.shear_energy_1[j], p.shear_energy_2[j] = w.shear_energy_2[j];
  p.shear_I_1 = w.I_1;
  p.shear_I_2 = w.I_2;
  p.shear_area = w.area;
  return p;
}

}  // namespace rf::topology
