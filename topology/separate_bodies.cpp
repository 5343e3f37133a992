// topology/separate_bodies.cpp — shells grouped into bodies by contact (union-find over the pairs of shells
// whose boxes meet), each body made a part of its own.
#include "topology/separate_bodies.hpp"

#include <algorithm>
#include <memory>
#include <numeric>

#include "importer/mass_properties.hpp"
#include "importer/repair_mesh.hpp"
#include "topology/inside_surface.hpp"

namespace rf::topology {
namespace {

struct ShellMesh {
  importer::TriMesh mesh;
  bool closed = false;
  bool void_ = false;  // closed and turned inward by repair_mesh: a cavity of the shell around it
  double volume = 0.0;
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  std::unique_ptr<InsideSurface> surface_;
  const InsideSurface& surface() {
    if (!surface_) surface_ = std::make_unique<InsideSurface>(mesh);
    return *surface_;
  }
};

// The faces `faces` of `m` as a mesh of their own (vertices renumbered in order of first use).
importer::TriMesh sub_mesh(const importer::TriMesh& m, const std::vector<int>& faces) {
  std::vector<int> new_index(m.n_vertices(), -1);
  std::vector<int> used;
  importer::TriMesh out;
  out.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      int& v = new_index[m.F(faces[i], k)];
      if (v < 0) {
        v = static_cast<int>(used.size());
        used.push_back(m.F(faces[i], k));
      }
      out.F(static_cast<Eigen::Index>(i), k) = v;
    }
  out.V.resize(static_cast<Eigen::Index>(used.size()), 3);
  for (size_t i = 0; i < used.size(); ++i) out.V.row(static_cast<Eigen::Index>(i)) = m.V.row(used[i]);
  return out;
}

bool boxes_meet(const ShellMesh& a, const ShellMesh& b, double tol) {
  return ((a.lo.array() - tol) <= b.hi.array()).all() && ((b.lo.array() - tol) <= a.hi.array()).all();
}

// A candidate body: an outer shell (closed outward, or open) with the cavities inside it.
struct Candidate {
  int outer = -1;
  std::vector<int> voids;
};

// Does an edge of body `a` cross a shell of body `b`, or a vertex of `a` lie in b's material (inside its outer
// shell, outside its cavities) or within `tol` of one of b's shells?
bool reaches(const Candidate& a, const Candidate& b, std::vector<ShellMesh>& shells, double tol) {
  std::vector<int> a_shells = a.voids, b_shells = b.voids;
  a_shells.push_back(a.outer);
  b_shells.push_back(b.outer);
  ShellMesh& b_outer = shells[b.outer];
  for (int sa : a_shells) {
    if (!boxes_meet(shells[sa], b_outer, tol)) continue;
    const importer::TriMesh& m = shells[sa].mesh;
    // Solids that cross with no corner inside the other (two bars in a cross): an edge meets b's surface.
    for (int f = 0; f < m.n_faces(); ++f)
      for (int k = 0; k < 3; ++k) {
        const Vec3 p = m.V.row(m.F(f, k)).transpose(), q = m.V.row(m.F(f, (k + 1) % 3)).transpose();
        for (int sb : b_shells)
          if (boxes_meet(shells[sa], shells[sb], tol) && shells[sb].surface().crossed_by(p, q)) return true;
      }
    for (int i = 0; i < m.n_vertices(); ++i) {
      const Vec3 p = m.V.row(i).transpose();
      for (int sb : b_shells)
        if (boxes_meet(shells[sa], shells[sb], tol) && shells[sb].surface().distance(p) <= tol) return true;
      if (!b_outer.closed || !b_outer.surface().contains(p)) continue;
      bool in_cavity = false;
      for (int v : b.voids) in_cavity = in_cavity || shells[v].surface().contains(p);
      if (!in_cavity) return true;
    }
  }
  return false;
}

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

std::vector<importer::Part> separate_bodies(const importer::Part& part, double touch_relative_tolerance) {
  int n_shells = 0;
  const std::vector<int> shell_of_face = importer::face_shells(part.mesh, &n_shells);
  if (n_shells <= 1) return {part};

  std::vector<std::vector<int>> faces(n_shells);
  for (int f = 0; f < part.mesh.n_faces(); ++f) faces[shell_of_face[f]].push_back(f);
  std::vector<ShellMesh> shells(n_shells);
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (int s = 0; s < n_shells; ++s) {
    ShellMesh& sh = shells[s];
    sh.mesh = sub_mesh(part.mesh, faces[s]);
    importer::TriMesh copy = sh.mesh;
    sh.closed = importer::repair_mesh(copy).closed();
    // part.mesh is repaired: closed shells face outward, cavities inward.
    sh.volume = sh.closed ? importer::compute_polyhedron_mass_properties(sh.mesh, 1.0).volume : 0.0;
    sh.void_ = sh.volume < 0.0;
    sh.lo = sh.mesh.V.colwise().minCoeff().transpose();
    sh.hi = sh.mesh.V.colwise().maxCoeff().transpose();
    lo = lo.cwiseMin(sh.lo);
    hi = hi.cwiseMax(sh.hi);
  }
  const double tol = std::max(touch_relative_tolerance * (hi - lo).norm(), part.repair.weld_tolerance);

  // Each cavity belongs to the smallest outward closed shell around it.
  std::vector<Candidate> candidates;
  std::vector<int> candidate_of(n_shells, -1);
  for (int s = 0; s < n_shells; ++s)
    if (!shells[s].void_) {
      candidate_of[s] = static_cast<int>(candidates.size());
      candidates.push_back({s, {}});
    }
  for (int s = 0; s < n_shells; ++s) {
    if (!shells[s].void_) continue;
    const Vec3 p = shells[s].mesh.V.row(0).transpose();
    int around = -1;
    for (int o = 0; o < n_shells; ++o)
      if (!shells[o].void_ && shells[o].closed && boxes_meet(shells[s], shells[o], 0.0) &&
          (around < 0 || shells[o].volume < shells[around].volume) && shells[o].surface().contains(p))
        around = o;
    if (around >= 0)
      candidates[candidate_of[around]].voids.push_back(s);
    else
      candidates.push_back({s, {}});  // an inward shell in nothing: left as it is, a body of its own
  }
  // Candidates that touch are one body (union-find; only pairs whose boxes, grown by tol, meet are tested,
  // found by sweeping along x: a part of many small shells apart is not quadratic).
  const int nc = static_cast<int>(candidates.size());
  std::vector<int> parent(nc), by_x(nc);
  std::iota(parent.begin(), parent.end(), 0);
  std::iota(by_x.begin(), by_x.end(), 0);
  auto outer_of = [&](int c) -> const ShellMesh& { return shells[candidates[c].outer]; };
  std::sort(by_x.begin(), by_x.end(), [&](int i, int j) { return outer_of(i).lo.x() < outer_of(j).lo.x(); });
  for (int i = 0; i < nc; ++i)
    for (int j = i + 1; j < nc && outer_of(by_x[j]).lo.x() <= outer_of(by_x[i]).hi.x() + tol; ++j) {
      const int a = by_x[i], b = by_x[j];
      if (find_root(parent, a) == find_root(parent, b)) continue;
      if (!boxes_meet(shells[candidates[a].outer], shells[candidates[b].outer], tol)) continue;
      if (reaches(candidates[a], candidates[b], shells, tol) || reaches(candidates[b], candidates[a], shells, tol))
        parent[find_root(parent, a)] = find_root(parent, b);
    }

  std::vector<std::vector<int>> body_faces;
  std::vector<int> body_of_root(nc, -1);
  for (int c = 0; c < nc; ++c) {
    int& b = body_of_root[find_root(parent, c)];
    if (b < 0) {
      b = static_cast<int>(body_faces.size());
      body_faces.emplace_back();
    }
    std::vector<int> members = candidates[c].voids;
    members.push_back(candidates[c].outer);
    for (int s : members) body_faces[b].insert(body_faces[b].end(), faces[s].begin(), faces[s].end());
  }
  if (body_faces.size() == 1) return {part};

  std::vector<importer::Part> bodies;
  std::vector<std::pair<double, double>> size;  // (volume, area) to order them
  for (auto& fs : body_faces) {
    std::sort(fs.begin(), fs.end());  // the part's face order within each body
    importer::Part body;
    body.X_WP = part.X_WP;
    body.scale = part.scale;
    body.source_file = part.source_file;
    body.urdf_link = part.urdf_link;
    body.role = part.role;
    body.mesh = sub_mesh(part.mesh, fs);
    body.repair = importer::repair_mesh(body.mesh);
    const auto mp = importer::compute_polyhedron_mass_properties(body.mesh, 1.0);
    size.emplace_back(body.repair.closed() ? mp.volume : 0.0, mp.area);
    bodies.push_back(std::move(body));
  }
  std::vector<size_t> order(bodies.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t i, size_t j) { return size[i] > size[j]; });
  std::vector<importer::Part> sorted;
  for (size_t k = 0; k < order.size(); ++k) {
    sorted.push_back(std::move(bodies[order[k]]));
    sorted.back().name = part.name + "/body_" + std::to_string(k + 1);
  }
  return sorted;
}

}  // namespace rf::topology
