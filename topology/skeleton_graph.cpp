// topology/skeleton_graph.cpp — curve skeleton graph to ordered, pruned, loop-free centerline branches.
#include "topology/skeleton_graph.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>

#include "topology/centerline_polyline.hpp"

namespace rf::topology {
namespace {

/// A chain of skeleton vertices between two nodes (vertices of degree != 2 in the reduced graph).
struct Segment {
  std::vector<int> vertices;
  bool alive = true;
  int front() const { return vertices.front(); }
  int back() const { return vertices.back(); }
  bool self_loop() const { return front() == back(); }
};

class Reducer {
 public:
  Reducer(const SkeletonGraph& g, std::vector<Segment> segments) : g_(g), segs_(std::move(segments)) {}

  double length(const Segment& s) const {
    double l = 0.0;
    for (size_t i = 1; i < s.vertices.size(); ++i) l += (g_.points[s.vertices[i]] - g_.points[s.vertices[i - 1]]).norm();
    return l;
  }

  std::map<int, int> degrees() const {
    std::map<int, int> deg;
    for (const Segment& s : segs_)
      if (s.alive) {
        ++deg[s.front()];
        ++deg[s.back()];
      }
    return deg;
  }

  /// Removes short side branches one at a time, shortest first, re-checking the junction's degree so that
  /// a junction keeps at least two branches.
  int prune(double factor) {
    int n = 0;
    for (;;) {
      const auto deg = degrees();
      int best = -1;
      double best_length = 0.0;
      for (size_t i = 0; i < segs_.size(); ++i) {
        const Segment& s = segs_[i];
        if (!s.alive || s.self_loop()) continue;
        const int da = deg.at(s.front()), db = deg.at(s.back());
        int junction = -1;
        if (da == 1 && db >= 3) junction = s.back();
        if (db == 1 && da >= 3) junction = s.front();
        if (junction < 0) continue;
        const double l = length(s);
        if (l < factor * g_.section_size[junction] && (best < 0 || l < best_length)) {
          best = static_cast<int>(i);
          best_length = l;
        }
      }
      if (best < 0) return n;
      segs_[best].alive = false;
      ++n;
    }
  }

  /// Joins the two branches meeting at every node left with degree 2.
  void merge() {
    for (bool changed = true; changed;) {
      changed = false;
      const auto deg = degrees();
      for (const auto& [node, d] : deg) {
        if (d != 2) continue;
        std::vector<int> at;
        for (size_t i = 0; i < segs_.size(); ++i)
          if (segs_[i].alive && (segs_[i].front() == node || segs_[i].back() == node)) at.push_back(static_cast<int>(i));
        if (at.size() != 2) continue;  // a closed curve through this node: left to break_loops
        Segment a = segs_[at[0]], b = segs_[at[1]];
        if (a.back() != node) std::reverse(a.vertices.begin(), a.vertices.end());
        if (b.front() != node) std::reverse(b.vertices.begin(), b.vertices.end());
        a.vertices.insert(a.vertices.end(), b.vertices.begin() + 1, b.vertices.end());
        segs_[at[0]].alive = segs_[at[1]].alive = false;
        segs_.push_back(std::move(a));
        changed = true;
        break;
      }
    }
  }

  /// Makes the graph a tree. The main path is kept whole: the shortest route through the graph between the
  /// two free ends farthest apart (all nodes when fewer than two ends are free), so that around each hole it
  /// takes the straighter side and never doubles back. The remaining branches are then added longest first
  /// (Kruskal), those that would close a loop dropped; a lone closed curve is cut open at its first vertex.
  /// Returns the number of loops broken.
  int break_loops() {
    std::vector<int> order;
    for (size_t i = 0; i < segs_.size(); ++i)
      if (segs_[i].alive) order.push_back(static_cast<int>(i));
    if (order.size() == 1 && segs_[order[0]].self_loop()) {
      segs_[order[0]].vertices.pop_back();
      return 1;
    }
    std::map<int, int> parent;
    auto find = [&](int v) {
      if (!parent.count(v)) parent[v] = v;
      while (parent[v] != v) v = parent[v] = parent[parent[v]];
      return v;
    };
    int n = 0;
    std::set<int> taken;
    auto add = [&](int i) {
      if (!taken.insert(i).second) return;
      const int ra = find(segs_[i].front()), rb = find(segs_[i].back());
      if (ra == rb) {
        segs_[i].alive = false;
        ++n;
      } else {
        parent[ra] = rb;
      }
    };
    for (int i : main_path(order)) add(i);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return length(segs_[a]) > length(segs_[b]); });
    for (int i : order) add(i);
    return n;
  }

  /// The segments (of `alive`) on the shortest route between the two free ends farthest apart; empty when
  /// the graph has no loop, so that a tree is left as it is.
  std::vector<int> main_path(const std::vector<int>& alive) const {
    const auto deg = degrees();
    if (alive.size() + 1 <= deg.size()) return {};  // connected with edges = nodes - 1: a tree
    std::vector<int> ends;
    for (const auto& [node, d] : deg)
      if (d == 1) ends.push_back(node);
    if (ends.size() < 2) {
      ends.clear();
      for (const auto& nd : deg) ends.push_back(nd.first);
    }
    int a = ends[0], b = ends[0];
    double farthest = -1.0;
    for (size_t i = 0; i < ends.size(); ++i)
      for (size_t j = i + 1; j < ends.size(); ++j) {
        const double d = (g_.points[ends[i]] - g_.points[ends[j]]).norm();
        if (d > farthest) farthest = d, a = ends[i], b = ends[j];
      }
    // Dijkstra from a over the segments, weighted by their length (a few dozen nodes: a plain scan).
    std::map<int, double> dist;
    std::map<int, int> via;  // node -> segment it was reached by
    std::set<int> done;
    dist[a] = 0.0;
    for (;;) {
      int u = -1;
      for (const auto& [node, d] : dist)
        if (!done.count(node) && (u < 0 || d < dist.at(u))) u = node;
      if (u < 0 || u == b) break;
      done.insert(u);
      for (int i : alive) {
        const Segment& s = segs_[i];
        if (s.self_loop() || (s.front() != u && s.back() != u)) continue;
        const int w = s.front() == u ? s.back() : s.front();
        const double d = dist.at(u) + length(s);
        if (!dist.count(w) || d < dist.at(w)) dist[w] = d, via[w] = i;
      }
    }
    std::vector<int> path;
    for (int v = b; v != a && via.count(v);) {
      const Segment& s = segs_[via.at(v)];
      path.push_back(via.at(v));
      v = s.front() == v ? s.back() : s.front();
    }
    return path;
  }

  std::vector<Segment> alive() const {
    std::vector<Segment> out;
    for (const Segment& s : segs_)
      if (s.alive) out.push_back(s);
    return out;
  }

 private:
  const SkeletonGraph& g_;
  std::vector<Segment> segs_;
};

/// Vertices of the largest connected component, and how many components there are.
std::vector<int> largest_component(const std::vector<std::set<int>>& adj, int* n_components) {
  const int n = static_cast<int>(adj.size());
  std::vector<int> comp(n, -1), best;
  *n_components = 0;
  for (int s = 0; s < n; ++s) {
    if (comp[s] >= 0) continue;
    std::vector<int> members{s};
    comp[s] = *n_components;
    for (size_t k = 0; k < members.size(); ++k)
      for (int w : adj[members[k]])
        if (comp[w] < 0) {
          comp[w] = *n_components;
          members.push_back(w);
        }
    ++*n_components;
    if (members.size() > best.size()) best = std::move(members);
  }
  return best;
}

/// Chains of the component `members` between vertices of degree != 2; a component that is one closed
/// curve becomes a single self-loop chain.
std::vector<Segment> split_at_nodes(const std::vector<std::set<int>>& adj, const std::vector<int>& members) {
  std::vector<Segment> segs;
  std::set<std::pair<int, int>> used;
  auto take = [&](int a, int b) { return used.insert({std::min(a, b), std::max(a, b)}).second; };
  auto is_node = [&](int v) { return adj[v].size() != 2; };
  std::vector<int> starts;
  for (int v : members)
    if (is_node(v)) starts.push_back(v);
  const bool closed_curve = starts.empty();
  if (closed_curve) starts.push_back(members.front());
  for (int u : starts)
    for (int w : adj[u]) {
      if (!take(u, w)) continue;
      Segment s;
      s.vertices = {u, w};
      int prev = u, cur = w;
      while (!is_node(cur) && !(closed_curve && cur == u)) {
        int next = -1;
        for (int x : adj[cur])
          if (x != prev) next = x;
        if (next < 0 || !take(cur, next)) break;
        s.vertices.push_back(next);
        prev = cur;
        cur = next;
      }
      segs.push_back(std::move(s));
    }
  return segs;
}

double mean_size(const SkeletonGraph& g, const std::vector<int>& v, size_t from, size_t to) {
  double sum = 0.0;
  for (size_t i = from; i < to; ++i) sum += g.section_size[v[i]];
  return to > from ? sum / static_cast<double>(to - from) : 0.0;
}

}  // namespace

SkeletonBranches skeleton_branches(const SkeletonGraph& graph, double prune_factor, DiagnosticSink& sink,
                                   const std::string& part_name) {
  const int n = static_cast<int>(graph.points.size());
  if (graph.section_size.size() != graph.points.size())
    throw std::invalid_argument("skeleton_branches: one section size per skeleton vertex expected");
  if (!graph.surface_centroid.empty() && graph.surface_centroid.size() != graph.points.size())
    throw std::invalid_argument("skeleton_branches: one surface centroid per skeleton vertex expected");
  SkeletonBranches out;
  if (n == 0) return out;
  std::vector<std::set<int>> adj(n);
  for (const auto& e : graph.edges) {
    if (e[0] < 0 || e[1] < 0 || e[0] >= n || e[1] >= n)
      throw std::invalid_argument("skeleton_branches: edge vertex out of range");
    if (e[0] == e[1]) continue;
    adj[e[0]].insert(e[1]);
    adj[e[1]].insert(e[0]);
  }
  int n_components = 0;
  const std::vector<int> members = largest_component(adj, &n_components);
  if (members.size() < 2) return out;
  if (n_components > 1)
    sink.warning(SourceLoc{part_name}, "part '" + part_name + "': the skeleton has " + std::to_string(n_components) +
                                  " separate pieces; the centerline follows the largest");

  Reducer r(graph, split_at_nodes(adj, members));
  out.n_pruned = r.prune(prune_factor);
  r.merge();
  out.n_loops_broken = r.break_loops();
  if (out.n_loops_broken > 0) {
    sink.warning(SourceLoc{part_name}, "part '" + part_name + "': the skeleton has " + std::to_string(out.n_loops_broken) +
                                  " loop(s) (through holes?); broken by keeping the shortest route between its two "
                                  "farthest ends, so the beam follows the straighter side of each hole");
    out.n_pruned += r.prune(prune_factor);
    r.merge();
  }
  std::vector<Segment> segs = r.alive();
  if (segs.empty()) return out;

  // Root: the longest branch, from its free end if it has exactly one, else from its thicker end.
  std::vector<double> lengths;
  for (const Segment& s : segs) lengths.push_back(r.length(s));
  const size_t root = static_cast<size_t>(std::max_element(lengths.begin(), lengths.end()) - lengths.begin());
  const auto deg = r.degrees();
  {
    Segment& s = segs[root];
    const bool free_front = deg.at(s.front()) == 1, free_back = deg.at(s.back()) == 1;
    const size_t q = std::max<size_t>(1, s.vertices.size() / 4);
    const bool flip = free_front != free_back
                          ? free_back
                          : mean_size(graph, s.vertices, s.vertices.size() - q, s.vertices.size()) >
                                mean_size(graph, s.vertices, 0, q);
    if (flip) std::reverse(s.vertices.begin(), s.vertices.end());
  }

  std::map<int, int> junction_of;  // skeleton vertex -> junction index
  auto junction = [&](int v) {
    if (deg.at(v) < 3) return -1;
    auto it = junction_of.find(v);
    if (it != junction_of.end()) return it->second;
    out.junctions.push_back(graph.points[v]);
    return junction_of[v] = static_cast<int>(out.junctions.size()) - 1;
  };
  std::vector<bool> done(segs.size(), false);
  auto emit = [&](const Segment& s) {
    SkeletonBranch b;
    for (int v : s.vertices) {
      b.points.push_back(graph.points[v]);
      b.section_size.push_back(graph.section_size[v]);
      if (!graph.surface_centroid.empty()) b.surface_centroid.push_back(graph.surface_centroid[v]);
    }
    b.start_junction = junction(s.front());
    b.end_junction = junction(s.back());
    out.branches.push_back(std::move(b));
  };
  emit(segs[root]);
  done[root] = true;
  std::deque<int> queue{segs[root].front(), segs[root].back()};
  while (!queue.empty()) {
    const int node = queue.front();
    queue.pop_front();
    for (size_t i = 0; i < segs.size(); ++i) {
      if (done[i] || (segs[i].front() != node && segs[i].back() != node)) continue;
      if (segs[i].front() != node) std::reverse(segs[i].vertices.begin(), segs[i].vertices.end());
      emit(segs[i]);
      done[i] = true;
      queue.push_back(segs[i].back());
    }
  }
  return out;
}

}  // namespace rf::topology
