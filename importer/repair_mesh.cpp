// importer/repair_mesh.cpp — weld, clean, orient and check a triangle soup.
//
// Hand-written on purpose: assimp's JoinIdenticalVertices only merges bit-identical vertices with identical
// normals (which is why STL files stay unwelded), and CGAL's Polygon Mesh Processing (repair_polygon_soup,
// orient_polygon_soup) would add minutes of compile time to this translation unit and is several times
// slower than the sort-based passes below on the 1-million-triangle benchmark. The passes here are the
// textbook ones: a spatial hash for welding, a sorted edge list for adjacency, union-find for shells,
// breadth-first propagation for orientation, winding numbers for nesting.
#include "importer/repair_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <queue>
#include <utility>

namespace rf::importer {
namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

struct CellKey {
  int64_t x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
uint64_t cell_hash(const CellKey& k) {
  uint64_t h = static_cast<uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
  h ^= static_cast<uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
  h ^= static_cast<uint64_t>(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
  return h ^ (h >> 29);
}

// Maps each vertex to a representative within `tol` (greedy clustering: the first representative found
// within tol, else the vertex becomes one). Cells are 2 tol wide, so everything within tol of a vertex lies
// in its own cell or in the neighbour on its nearer side along each axis: 8 cells, not 27. The cell table is
// open addressing in flat arrays: std::unordered_map's node per cell made welding the 3 million corners of a
// 1-million-triangle STL 40 % of the import (perf).
std::vector<int> weld_map(const Eigen::MatrixXd& V, double tol, int* n_unique) {
  const int n = static_cast<int>(V.rows());
  std::vector<int> rep(n);
  std::iota(rep.begin(), rep.end(), 0);
  *n_unique = n;
  if (n == 0 || !(tol > 0.0)) return rep;
  const Vec3 lo = V.colwise().minCoeff().transpose();
  const double cell = 2.0 * tol;
  auto cell_of = [&](int v) {
    return CellKey{static_cast<int64_t>(std::floor((V(v, 0) - lo.x()) / cell)),
                   static_cast<int64_t>(std::floor((V(v, 1) - lo.y()) / cell)),
                   static_cast<int64_t>(std::floor((V(v, 2) - lo.z()) / cell))};
  };
  std::vector<int> slot(1024, -1);  // cell -> its most recent representative (head of the list in `next`)
  std::vector<CellKey> slot_key(slot.size());
  size_t used = 0;
  std::vector<int> next(n, -1);     // representatives of one cell, most recent first
  auto find_slot = [&](const CellKey& c) {
    const size_t mask = slot.size() - 1;
    for (size_t i = cell_hash(c) & mask;; i = (i + 1) & mask)
      if (slot[i] < 0 || slot_key[i] == c) return i;
  };
  auto grow = [&] {
    std::vector<int> old = std::move(slot);
    std::vector<CellKey> old_key = std::move(slot_key);
    slot.assign(2 * old.size(), -1);
    slot_key.resize(slot.size());
    for (size_t i = 0; i < old.size(); ++i)
      if (old[i] >= 0) {
        const size_t j = find_slot(old_key[i]);
        slot[j] = old[i];
        slot_key[j] = old_key[i];
      }
  };
  const double tol2 = tol * tol;
  auto search = [&](const CellKey& c, int v) {
    const size_t i = find_slot(c);
    for (int r = slot[i]; r >= 0; r = next[r])
      if ((V.row(r) - V.row(v)).squaredNorm() <= tol2) return r;
    return -1;
  };
  int unique = 0;
  for (int v = 0; v < n; ++v) {
    const CellKey c = cell_of(v);
    int r = search(c, v);
    if (r < 0) {
      // The nearer neighbour along each axis: -1 when the vertex lies in the lower half of its cell.
      const int64_t sx = (V(v, 0) - lo.x()) / cell - static_cast<double>(c.x) < 0.5 ? -1 : 1;
      const int64_t sy = (V(v, 1) - lo.y()) / cell - static_cast<double>(c.y) < 0.5 ? -1 : 1;
      const int64_t sz = (V(v, 2) - lo.z()) / cell - static_cast<double>(c.z) < 0.5 ? -1 : 1;
      for (int k = 1; r < 0 && k < 8; ++k)
        r = search({c.x + ((k & 1) ? sx : 0), c.y + ((k & 2) ? sy : 0), c.z + ((k & 4) ? sz : 0)}, v);
    }
    if (r >= 0) {
      rep[v] = r;
      continue;
    }
    const size_t i = find_slot(c);
    if (slot[i] < 0) {
      slot[i] = v;
      slot_key[i] = c;
      if (2 * ++used > slot.size()) grow();
    } else {
      next[v] = slot[i];
      slot[i] = v;
    }
    ++unique;
  }
  *n_unique = unique;
  return rep;
}

struct EdgeUse {
  uint64_t key;  // min vertex << 32 | max vertex
  int face;
  bool forward;  // the face traverses the edge from min to max
};

// Every face's three edges, sorted by vertex pair and, within a pair, by face. A least-significant-digit radix
// sort on the pair (11 bits a pass) instead of std::sort: on the 3 million edges of a 1-million-triangle mesh
// std::sort took a third of the repair time (its introsort fell back to heapsort on the sphere's regular
// numbering); the radix passes are linear and stable, so the face order of the input survives.
std::vector<EdgeUse> sorted_edges(const Eigen::MatrixXi& F) {
  std::vector<EdgeUse> e(static_cast<size_t>(F.rows()) * 3);
  uint32_t max_vertex = 0;
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = static_cast<uint32_t>(F(f, k)), b = static_cast<uint32_t>(F(f, (k + 1) % 3));
      e[3 * f + k] = {(static_cast<uint64_t>(std::min(a, b)) << 32) | std::max(a, b), f, a < b};
      max_vertex = std::max({max_vertex, a, b});
    }
  int bits = 1;
  while (bits < 32 && (max_vertex >> bits) != 0) ++bits;
  constexpr int kDigit = 11;
  std::vector<EdgeUse> tmp(e.size());
  std::vector<size_t> count(size_t{1} << kDigit);
  for (int half : {0, 32})  // the larger vertex first, then the smaller one
    for (int shift = 0; shift < bits; shift += kDigit) {
      const int s = half + shift;
      std::fill(count.begin(), count.end(), 0);
      for (const EdgeUse& x : e) ++count[(x.key >> s) & ((1u << kDigit) - 1)];
      size_t sum = 0;
      for (size_t& c : count) sum += std::exchange(c, sum);
      for (const EdgeUse& x : e) tmp[count[(x.key >> s) & ((1u << kDigit) - 1)]++] = x;
      e.swap(tmp);
    }
  return e;
}

double signed_volume6(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const std::vector<int>& faces,
                      const Vec3& c) {
  double s = 0.0;
  for (int f : faces) {
    const Vec3 a = V.row(F(f, 0)).transpose() - c, b = V.row(F(f, 1)).transpose() - c,
               d = V.row(F(f, 2)).transpose() - c;
    s += a.dot(b.cross(d));
  }
  return s;
}

void flip_face(Eigen::MatrixXi& F, int f) { std::swap(F(f, 1), F(f, 2)); }

}  // namespace

double winding_number(const TriMesh& mesh, const std::vector<int>& faces, const Vec3& q) {
  // Van Oosterom & Strackee (1983) solid angle of each triangle seen from q.
  double omega = 0.0;
  for (int f : faces) {
    const Vec3 a = mesh.V.row(mesh.F(f, 0)).transpose() - q, b = mesh.V.row(mesh.F(f, 1)).transpose() - q,
               c = mesh.V.row(mesh.F(f, 2)).transpose() - q;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    omega += 2.0 * std::atan2(num, den);
  }
  return omega / (4.0 * M_PI);
}

std::vector<int> face_shells(const TriMesh& mesh, int* n_shells) {
  const int nf = mesh.n_faces();
  UnionFind uf(nf);
  const auto edges = sorted_edges(mesh.F);
  for (size_t i = 1; i < edges.size(); ++i)
    if (edges[i].key == edges[i - 1].key) uf.unite(edges[i].face, edges[i - 1].face);
  std::vector<int> id(nf, -1), shell(nf);
  int n = 0;
  for (int f = 0; f < nf; ++f) {
    const int r = uf.find(f);
    if (id[r] < 0) id[r] = n++;
    shell[f] = id[r];
  }
  if (n_shells) *n_shells = n;
  return shell;
}

RepairReport repair_mesh(TriMesh& mesh, double weld_relative_tolerance) {
  RepairReport rep;
  rep.n_input_vertices = mesh.n_vertices();
  rep.n_input_faces = mesh.n_faces();
  if (mesh.n_vertices() == 0 || mesh.n_faces() == 0) {
    mesh.F.resize(0, 3);
    return rep;
  }
  const Vec3 lo = mesh.V.colwise().minCoeff().transpose(), hi = mesh.V.colwise().maxCoeff().transpose();
  const double diag = (hi - lo).norm();
  rep.weld_tolerance = weld_relative_tolerance * diag;

  // 1. Weld and renumber the representatives that faces use.
  int n_unique = 0;
  const std::vector<int> r = weld_map(mesh.V, rep.weld_tolerance, &n_unique);
  rep.n_welded_vertices = mesh.n_vertices() - n_unique;

  // 2. Degenerate and duplicate faces.
  const double min_area2 = 1e-28 * diag * diag * diag * diag;  // |cross|^2 below (1e-14 diag^2)^2
  std::vector<int> keep;
  keep.reserve(mesh.n_faces());
  for (int f = 0; f < mesh.n_faces(); ++f) {
    const int a = r[mesh.F(f, 0)], b = r[mesh.F(f, 1)], c = r[mesh.F(f, 2)];
    mesh.F.row(f) << a, b, c;
    const Vec3 pa = mesh.V.row(a), pb = mesh.V.row(b), pc = mesh.V.row(c);
    if (a == b || b == c || a == c || (pb - pa).cross(pc - pa).squaredNorm() <= min_area2) {
      ++rep.n_degenerate_faces;
      continue;
    }
    keep.push_back(f);
  }
  {  // duplicates: same vertex set
    std::vector<std::array<int, 4>> k(keep.size());
    for (size_t i = 0; i < keep.size(); ++i) {
      std::array<int, 3> t{mesh.F(keep[i], 0), mesh.F(keep[i], 1), mesh.F(keep[i], 2)};
      std::sort(t.begin(), t.end());
      k[i] = {t[0], t[1], t[2], static_cast<int>(i)};
    }
    std::sort(k.begin(), k.end());
    std::vector<char> dup(keep.size(), 0);
    for (size_t i = 1; i < k.size(); ++i)
      if (k[i][0] == k[i - 1][0] && k[i][1] == k[i - 1][1] && k[i][2] == k[i - 1][2]) {
        dup[k[i][3]] = 1;
        ++rep.n_duplicate_faces;
      }
    size_t w = 0;
    for (size_t i = 0; i < keep.size(); ++i)
      if (!dup[i]) keep[w++] = keep[i];
    keep.resize(w);
  }
  // Compact: faces, then the vertices they use (in first-use order).
  Eigen::MatrixXi F(keep.size(), 3);
  std::vector<int> new_index(mesh.n_vertices(), -1);
  int nv = 0;
  for (size_t i = 0; i < keep.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      int& ni = new_index[mesh.F(keep[i], k)];
      if (ni < 0) ni = nv++;
      F(i, k) = ni;
    }
  Eigen::MatrixXd V(nv, 3);
  for (int v = 0; v < mesh.n_vertices(); ++v)
    if (new_index[v] >= 0) V.row(new_index[v]) = mesh.V.row(v);
  mesh.V = std::move(V);
  mesh.F = std::move(F);
  const int nf = mesh.n_faces();
  if (nf == 0) return rep;

  // 3. Edges: boundary, manifold pairs, non-manifold; shells through every shared edge.
  const auto edges = sorted_edges(mesh.F);
  UnionFind shells_uf(nf), loops_uf(nv);
  // Neighbours through manifold edges (at most one per edge, so three per face): face, and whether it runs
  // the shared edge the same way (then one of the two must be flipped). Fixed-size rows avoid 1M small vectors.
  std::vector<std::array<std::pair<int, bool>, 3>> adj(nf);
  std::vector<unsigned char> n_adj(nf, 0);
  std::vector<char> on_boundary(nv, 0);
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    const size_t count = j - i;
    if (count == 1) {
      ++rep.n_boundary_edges;
      const int a = static_cast<int>(edges[i].key >> 32), b = static_cast<int>(edges[i].key & 0xffffffffu);
      loops_uf.unite(a, b);
      on_boundary[a] = on_boundary[b] = 1;
    } else if (count == 2) {
      const bool same = edges[i].forward == edges[i + 1].forward;
      const int f = edges[i].face, g = edges[i + 1].face;
      if (n_adj[f] < 3) adj[f][n_adj[f]++] = {g, same};
      if (n_adj[g] < 3) adj[g][n_adj[g]++] = {f, same};
    } else {
      ++rep.n_non_manifold_edges;
    }
    for (size_t k = i + 1; k < j; ++k) shells_uf.unite(edges[i].face, edges[k].face);
    i = j;
  }
  {
    std::vector<char> seen(nv, 0);
    for (int v = 0; v < nv; ++v)
      if (on_boundary[v]) {
        const int root = loops_uf.find(v);
        if (!seen[root]) {
          seen[root] = 1;
          ++rep.n_boundary_loops;
        }
      }
  }
  std::vector<int> shell_of(nf, -1), root_id(nf, -1);
  std::vector<std::vector<int>> shell_faces;
  for (int f = 0; f < nf; ++f) {
    const int root = shells_uf.find(f);
    if (root_id[root] < 0) {
      root_id[root] = static_cast<int>(shell_faces.size());
      shell_faces.emplace_back();
    }
    shell_of[f] = root_id[root];
    shell_faces[shell_of[f]].push_back(f);
  }
  const int ns = static_cast<int>(shell_faces.size());
  std::vector<char> shell_open(ns, 0);
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    if (j - i != 2) shell_open[shell_of[edges[i].face]] = 1;
    i = j;
  }

  // 4. Consistent orientation inside each shell (breadth-first through manifold edges).
  std::vector<signed char> flip(nf, -1);
  std::vector<char> non_orientable(ns, 0);
  for (int s = 0; s < ns; ++s) {
    for (int seed : shell_faces[s]) {
      if (flip[seed] >= 0) continue;
      flip[seed] = 0;
      std::queue<int> q;
      q.push(seed);
      while (!q.empty()) {
        const int f = q.front();
        q.pop();
        for (int k = 0; k < n_adj[f]; ++k) {
          const auto [g, same] = adj[f][k];
          const signed char want = static_cast<signed char>(flip[f] ^ (same ? 1 : 0));
          if (flip[g] < 0) {
            flip[g] = want;
            q.push(g);
          } else if (flip[g] != want) {
            non_orientable[s] = 1;
          }
        }
      }
    }
    // Keep the orientation most of the input faces had (matters for open shells).
    int n_flip = 0;
    for (int f : shell_faces[s]) n_flip += flip[f];
    if (2 * n_flip > static_cast<int>(shell_faces[s].size()))
      for (int f : shell_faces[s]) flip[f] = static_cast<signed char>(1 - flip[f]);
    if (non_orientable[s]) ++rep.n_non_orientable_shells;
  }
  for (int f = 0; f < nf; ++f)
    if (flip[f] == 1) flip_face(mesh.F, f);

  // 5. Shell boxes and volumes; closed shells outward, then nesting: odd depth -> void (inward).
  const Vec3 centre = 0.5 * (lo + hi);
  rep.shells.resize(ns);
  for (int s = 0; s < ns; ++s) {
    auto& sh = rep.shells[s];
    sh.n_faces = static_cast<int>(shell_faces[s].size());
    sh.closed = !shell_open[s] && !non_orientable[s];
    sh.box_min = Vec3::Constant(INFINITY);
    sh.box_max = Vec3::Constant(-INFINITY);
    for (int f : shell_faces[s])
      for (int k = 0; k < 3; ++k) {
        sh.box_min = sh.box_min.cwiseMin(mesh.V.row(mesh.F(f, k)).transpose());
        sh.box_max = sh.box_max.cwiseMax(mesh.V.row(mesh.F(f, k)).transpose());
      }
    sh.signed_volume = signed_volume6(mesh.V, mesh.F, shell_faces[s], centre) / 6.0;
    if (sh.closed && sh.signed_volume < 0) {
      for (int f : shell_faces[s]) {
        flip_face(mesh.F, f);
        flip[f] = static_cast<signed char>(1 - flip[f]);
      }
      sh.signed_volume = -sh.signed_volume;
    }
  }
  std::vector<int> closed;
  for (int s = 0; s < ns; ++s)
    if (rep.shells[s].closed) closed.push_back(s);
  if (closed.size() > 1) {
    std::sort(closed.begin(), closed.end(),
              [&](int a, int b) { return rep.shells[a].signed_volume > rep.shells[b].signed_volume; });
    auto box_inside = [&](int a, int b) {  // box of a within box of b
      return (rep.shells[a].box_min.array() >= rep.shells[b].box_min.array()).all() &&
             (rep.shells[a].box_max.array() <= rep.shells[b].box_max.array()).all();
    };
    auto box_overlap = [&](int a, int b) {
      return (rep.shells[a].box_min.array() < rep.shells[b].box_max.array()).all() &&
             (rep.shells[b].box_min.array() < rep.shells[a].box_max.array()).all();
    };
    // Fraction of up to 16 sample vertices of shell a inside closed shell b.
    auto inside_fraction = [&](int a, int b) {
      const auto& fa = shell_faces[a];
      const int n = std::min<int>(16, static_cast<int>(fa.size()));
      int in = 0;
      for (int i = 0; i < n; ++i) {
        const int f = fa[static_cast<size_t>(i) * fa.size() / n];
        const Vec3 q = (mesh.V.row(mesh.F(f, 0)) + mesh.V.row(mesh.F(f, 1)) + mesh.V.row(mesh.F(f, 2))) / 3.0;
        if (std::abs(winding_number(mesh, shell_faces[b], q.transpose())) > 0.5) ++in;
      }
      return n > 0 ? static_cast<double>(in) / n : 0.0;
    };
    std::vector<int> depth(ns, 0);
    std::vector<char> overlapping(ns, 0);
    for (size_t i = 0; i < closed.size(); ++i) {
      const int a = closed[i];
      for (size_t j = i; j-- > 0;) {  // smaller containers first: innermost parent
        const int b = closed[j];
        if (!box_overlap(a, b)) continue;
        const double frac = inside_fraction(a, b);
        if (frac == 1.0 && box_inside(a, b)) {
          rep.shells[a].parent = b;
          depth[a] = depth[b] + 1;
          break;
        }
        if (frac > 0.0) overlapping[a] = overlapping[b] = 1;
        else if (inside_fraction(b, a) > 0.0) overlapping[a] = overlapping[b] = 1;
      }
    }
    for (int s : closed) {
      if (depth[s] % 2 == 1) {
        for (int f : shell_faces[s]) {
          flip_face(mesh.F, f);
          flip[f] = static_cast<signed char>(1 - flip[f]);
        }
        rep.shells[s].signed_volume = -rep.shells[s].signed_volume;
      }
      if (overlapping[s] && rep.shells[s].parent < 0) ++rep.n_overlapping_shells;
    }
  }
  for (int f = 0; f < nf; ++f) rep.n_flipped_faces += flip[f] == 1;
  return rep;
}

}  // namespace rf::importer
