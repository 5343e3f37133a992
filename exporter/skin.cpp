// exporter/skin.cpp — binding surfaces to the model and placing them at every frame.
#include "exporter/skin.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <unordered_map>

#include "exporter/atomic_file.hpp"
#include "solver/lie/se3.hpp"

namespace rf::exporter {
namespace {

constexpr double kPi = 3.14159265358979323846;

void check_beam(const solver::Model& m, int beam) {
  if (beam < 0 || beam >= static_cast<int>(m.beam_name.size()))
    throw std::invalid_argument("beam index " + std::to_string(beam) + " out of range (model has " +
                                std::to_string(m.beam_name.size()) + " beams)");
}

// Evaluates the binding of vertex i of `part` at poses X_WN (element frames ef).
struct Placer {
  Placer(const SkinPart& p, const std::vector<SE3>& X, const ElementFrames& f) : part(p), X_WN(X), ef(f) {}
  const SkinPart& part;
  const std::vector<SE3>& X_WN;
  const ElementFrames& ef;
  int last_e = -1;
  double last_s = -1.0;
  SE3 H;

  Vec3 bound(std::size_t i) {
    if (part.kind == SkinPart::Kind::Static) return part.v_local[i];
    if (part.kind == SkinPart::Kind::Rigid) return X_WN[part.v_target[i]].act(part.v_local[i]);
    const int e = part.v_target[i];
    const double s = part.v_s[i];
    if (e != last_e || s != last_s) {  // rings of generated surfaces share (e, s): one frame per ring
      H = section_frame(ef, e, s);
      last_e = e;
      last_s = s;
    }
    const Vec3 x = H.act(part.v_local[i]);
    if (part.v_blend_node.empty() || part.v_blend_node[i] == -1) return x;
    const double w = part.v_blend_w[i];
    const int j = part.v_blend_node[i];
    return (1.0 - w) * x + w * (j == kBlendGround ? part.v_blend_local[i] : X_WN[j].act(part.v_blend_local[i]));
  }
};

void finish_binding(const solver::Model& m, SkinPart& part) {
  ElementFrames ef0;
  compute_element_frames(m, m.node_X0, ef0);
  Placer pl(part, m.node_X0, ef0);
  part.v_bound_ref.resize(part.v_local.size());
  for (std::size_t i = 0; i < part.v_local.size(); ++i) part.v_bound_ref[i] = pl.bound(i);
}

}  // namespace

BeamSection equivalent_section(const solver::Model& m, int beam) {
  check_beam(m, beam);
  BeamSection s;
  s.kind = BeamSection::Kind::Circle;
  const int e = m.beam_elem_adr[beam];
  const Mat6& C = m.elem_stiffness[e];
  const double EA = C(0, 0), EI = 0.5 * (C(4, 4) + C(5, 5));
  s.radius = (EA > 0.0 && EI > 0.0) ? 2.0 * std::sqrt(EI / EA) : 0.01 * m.characteristic_length;
  return s;
}

SectionGeometry section_geometry(const solver::Model& m, int beam, const BeamSection& section) {
  const BeamSection s = section.kind == BeamSection::Kind::Equivalent ? equivalent_section(m, beam) : section;
  SectionGeometry g;
  switch (s.kind) {
    case BeamSection::Kind::Equivalent:
    case BeamSection::Kind::Circle: {
      const double r = s.radius;
      g.area = kPi * r * r;
      g.I_y = g.I_z = kPi * r * r * r * r / 4.0;
      g.c_y = g.c_z = r;
      break;
    }
    case BeamSection::Kind::Tube: {
      const double ro = s.radius, ri = s.inner_radius;
      g.area = kPi * (ro * ro - ri * ri);
      g.I_y = g.I_z = kPi * (ro * ro * ro * ro - ri * ri * ri * ri) / 4.0;
      g.c_y = g.c_z = ro;
      break;
    }
    case BeamSection::Kind::Rectangle:
      g.area = s.width * s.height;
      g.I_y = s.width * s.height * s.height * s.height / 12.0;
      g.I_z = s.height * s.width * s.width * s.width / 12.0;
      g.c_y = s.width / 2.0;
      g.c_z = s.height / 2.0;
      g.round = false;
      break;
  }
  return g;
}

std::size_t Skin::vertex_count() const {
  std::size_t n = 0;
  for (const auto& p : parts) n += p.X_ref.size();
  return n;
}

std::size_t Skin::triangle_count() const {
  std::size_t n = 0;
  for (const auto& p : parts) n += p.F.size();
  return n;
}

void compute_element_frames(const solver::Model& m, const std::vector<SE3>& X_WN, ElementFrames& out) {
  out.H_A.resize(m.n_elements);
  out.d.resize(m.n_elements);
  for (int e = 0; e < m.n_elements; ++e) {
    const SE3 H_A = X_WN[m.elem_node_a[e]] * m.elem_X_NA[e];
    const SE3 H_B = X_WN[m.elem_node_b[e]] * m.elem_X_NB[e];
    out.H_A[e] = H_A;
    out.d[e] = lie::log_se3(H_A.inverse() * H_B);
  }
  out.helix.resize(m.n_elements);
  for (int e = 0; e < m.n_elements; ++e) compute_helix(out.H_A[e], out.d[e], out.helix[e]);
}

void compute_helix(const SE3& H_A, const Vec6& d, ElementFrames::Helix& h) {
  const Vec3 u = d.head<3>(), w = d.tail<3>();
  h.theta = w.norm();
  h.a = h.theta > 0.0 ? Vec3(w / h.theta) : Vec3::UnitX();
  const Vec3 a_u = h.a.cross(u);
  h.RA_K = H_A.R * lie::hat3(h.a);
  h.RA_a = H_A.R * h.a;
  h.RA_u = H_A.R * u;
  h.RA_a_u = H_A.R * a_u;
  h.RA_a_a_u = H_A.R * h.a.cross(a_u);
}

// exp(s [u; theta a]) with phi = s theta and K = hat(a): R = I + sin(phi) K + (1 - cos(phi)) K^2 (Rodrigues,
// K^2 = a a^T - I), p = V(s w) s u = s u + (1 - cos(phi))/theta K u + (s - sin(phi)/theta) K^2 u (the SO(3)
// left Jacobian written with a unit axis). For small phi the coefficients lose digits to cancellation and come
// from their series instead (the first omitted terms are below 1e-17 relative at phi < 1e-3).
SE3 section_frame(const ElementFrames& ef, int e, double s) {
  const ElementFrames::Helix& h = ef.helix[e];
  const double phi = s * h.theta;
  double sin_phi, one_minus_cos, c_au, c_aau;
  if (std::abs(phi) < 1e-3) {
    const double phi2 = phi * phi;
    sin_phi = phi * (1.0 - phi2 / 6.0 * (1.0 - phi2 / 20.0));
    one_minus_cos = 0.5 * phi2 * (1.0 - phi2 / 12.0 * (1.0 - phi2 / 30.0));
    c_au = 0.5 * s * phi * (1.0 - phi2 / 12.0 * (1.0 - phi2 / 30.0));
    c_aau = s * phi2 / 6.0 * (1.0 - phi2 / 20.0 * (1.0 - phi2 / 42.0));
  } else {
    sin_phi = std::sin(phi);
    one_minus_cos = 1.0 - std::cos(phi);
    c_au = one_minus_cos / h.theta;
    c_aau = s - sin_phi / h.theta;
  }
  const SE3& H_A = ef.H_A[e];
  SE3 H;
  H.R = (1.0 - one_minus_cos) * H_A.R + sin_phi * h.RA_K + (one_minus_cos * h.RA_a) * h.a.transpose();
  H.p = H_A.p + s * h.RA_u + c_au * h.RA_a_u + c_aau * h.RA_a_a_u;
  return H;
}

SE3 element_frame(const ElementFrames& ef, int e, double s) {
  if (s == 0.0) return ef.H_A[e];
  return ef.H_A[e] * lie::exp_se3(s * ef.d[e]);
}

SkinPart bind_rigid_part(const solver::Model& m, int body, std::string name, std::vector<Vec3> X_ref,
                         std::vector<std::array<std::uint32_t, 3>> F) {
  if (body < 0 || body >= static_cast<int>(m.body_name.size()))
    throw std::invalid_argument("body index " + std::to_string(body) + " out of range");
  SkinPart p;
  p.name = std::move(name);
  p.kind = SkinPart::Kind::Rigid;
  p.owner = body;
  p.X_ref = std::move(X_ref);
  p.F = std::move(F);
  const int node = m.body_node[body];
  const SE3 X_NW = m.node_X0[node].inverse();
  p.v_target.assign(p.X_ref.size(), node);
  p.v_local.resize(p.X_ref.size());
  for (std::size_t i = 0; i < p.X_ref.size(); ++i) p.v_local[i] = X_NW.act(p.X_ref[i]);
  finish_binding(m, p);
  return p;
}

SkinPart bind_static_part(std::string name, std::vector<Vec3> X_ref, std::vector<std::array<std::uint32_t, 3>> F) {
  SkinPart p;
  p.name = std::move(name);
  p.kind = SkinPart::Kind::Static;
  p.X_ref = std::move(X_ref);
  p.F = std::move(F);
  p.v_target.assign(p.X_ref.size(), -1);
  p.v_s.assign(p.X_ref.size(), 0.0);
  p.v_local = p.X_ref;
  p.v_bound_ref = p.X_ref;  // x_ref + (x_ref - x_ref) = x_ref exactly
  return p;
}

BeamJunctions beam_junctions(const solver::Model& m, int beam) {
  check_beam(m, beam);
  BeamJunctions j;
  const int adr = m.beam_elem_adr[beam], num = m.beam_elem_num[beam];
  if (num <= 0) return j;
  j.start_node = m.elem_node_a[adr];
  j.end_node = m.elem_node_b[adr + num - 1];
  const std::pair<int*, int*> ends[2] = {{&j.start_node, &j.start_partner}, {&j.end_node, &j.end_partner}};
  for (const auto& joint : m.joints) {
    if (joint.node_a < 0 || joint.node_b < 0) continue;  // the ground: below, if no node is joined there
    for (auto [own, partner] : ends) {
      if (*partner != -1) continue;
      if (joint.node_a == *own && joint.node_b != *own) *partner = joint.node_b;
      else if (joint.node_b == *own && joint.node_a != *own) *partner = joint.node_a;
    }
  }
  // A joint to the ground (the ground is always 'a') holds the end against the static ground parts: blend
  // into them, unless the joint prescribes a motion, which moves the end away from anything static there.
  for (const auto& joint : m.joints) {
    if (joint.node_a >= 0 || joint.node_b < 0 || joint.drive == solver::Joint::Drive::Motion) continue;
    for (auto [own, partner] : ends)
      if (*partner == -1 && joint.node_b == *own) *partner = kBlendGround;
  }
  return j;
}

namespace {

// The stations of one beam (section origins at element starts, and the end of the last element) with their
// arc lengths, in a uniform hash grid so that the nearest station costs O(1) on average.
struct StationGrid {
  int beam = -1, adr = 0, num = 0;
  std::vector<Vec3> station;
  std::vector<double> arc;
  double length = 0.0, h = 1.0;
  std::unordered_multimap<std::uint64_t, int> grid;

  StationGrid(const solver::Model& m, const ElementFrames& ef0, int b) : beam(b) {
    adr = m.beam_elem_adr[b];
    num = m.beam_elem_num[b];
    station.resize(num + 1);
    arc.assign(num + 1, 0.0);
    for (int k = 0; k < num; ++k) {
      station[k] = ef0.H_A[adr + k].p;
      arc[k + 1] = arc[k] + m.elem_length[adr + k];
    }
    station[num] = element_frame(ef0, adr + num - 1, 1.0).p;
    length = arc[num];
    h = std::max(length / num, 1e-12);
    for (int k = 0; k <= num; ++k) grid.emplace(key(cell(station[k].x()), cell(station[k].y()), cell(station[k].z())), k);
  }
  static std::uint64_t key(long ix, long iy, long iz) {
    return (static_cast<std::uint64_t>(ix) * 73856093u) ^ (static_cast<std::uint64_t>(iy) * 19349663u) ^
           (static_cast<std::uint64_t>(iz) * 83492791u);
  }
  long cell(double v) const { return static_cast<long>(std::floor(v / h)); }
  int nearest(const Vec3& x) const {
    const long cx = cell(x.x()), cy = cell(x.y()), cz = cell(x.z());
    int best = -1;
    double best_d = 1e300;
    for (long r = 0;; ++r) {
      for (long ix = cx - r; ix <= cx + r; ++ix)
        for (long iy = cy - r; iy <= cy + r; ++iy)
          for (long iz = cz - r; iz <= cz + r; ++iz) {
            if (std::max({std::labs(ix - cx), std::labs(iy - cy), std::labs(iz - cz)}) != r) continue;  // shell only
            auto range = grid.equal_range(key(ix, iy, iz));
            for (auto it = range.first; it != range.second; ++it) {
              const double d = (station[it->second] - x).norm();
              if (d < best_d) best_d = d, best = it->second;
            }
          }
      if (best >= 0 && static_cast<double>(r) * h >= best_d) return best;
      if (r >= 3) break;  // far from every station (shells grow as r^2): look at all of them instead
    }
    for (int k = 0; k <= num; ++k) {
      const double d = (station[k] - x).norm();
      if (d < best_d) best_d = d, best = k;
    }
    return best;
  }
};

}  // namespace

SkinPart bind_beam_part(const solver::Model& m, int beam, std::string name, std::vector<Vec3> X_ref,
                        std::vector<std::array<std::uint32_t, 3>> F, const BeamBindOptions& options) {
  return bind_beams_part(m, {beam}, std::move(name), std::move(X_ref), std::move(F), options);
}

SkinPart bind_beams_part(const solver::Model& m, const std::vector<int>& beams, std::string name,
                         std::vector<Vec3> X_ref, std::vector<std::array<std::uint32_t, 3>> F,
                         const BeamBindOptions& options) {
  if (beams.empty()) throw std::invalid_argument("part '" + name + "': no beam to bind to");
  for (int b : beams) {
    check_beam(m, b);
    if (m.beam_elem_num[b] <= 0) throw std::invalid_argument("beam '" + m.beam_name[b] + "' has no elements to bind to");
  }
  SkinPart p;
  p.name = std::move(name);
  p.kind = SkinPart::Kind::Beam;
  p.owner = beams[0];
  p.X_ref = std::move(X_ref);
  p.F = std::move(F);
  ElementFrames ef0;
  compute_element_frames(m, m.node_X0, ef0);
  std::vector<StationGrid> branch;
  for (int b : beams) branch.emplace_back(m, ef0, b);
  // The section plane of element e through x: l(s) = exp(-s d) H_A^-1 x has dl/ds = -(u + w x l), so Newton
  // on l.x(s) = 0 is s += l.x / (u.x + (w x l).x). Returns false when the root is not in [0, 1]; s and l are
  // then the nearest end's.
  auto solve_station = [&](int e, const Vec3& x, double& s, Vec3& l) {
    const Vec3 u = ef0.d[e].head<3>(), w = ef0.d[e].tail<3>();
    s = 0.5;
    bool inside = false;
    for (int it = 0; it < 50; ++it) {
      l = section_frame(ef0, e, s).inverse().act(x);
      const double slope = u.x() + w.cross(l).x();
      if (!(std::abs(slope) > 1e-12 * m.elem_length[e])) break;  // plane parallel to the axis: give up on e
      const double s_new = s + l.x() / slope;
      if (!std::isfinite(s_new)) break;
      const double s_clamped = std::clamp(s_new, 0.0, 1.0);
      const bool converged = std::abs(s_new - s) < 1e-13;
      s = s_clamped;
      if (converged) {
        inside = s_new == s_clamped;
        break;
      }
    }
    if (s < 1e-12) s = 0.0;  // on an element's end face: exactly there, so neighbours and blending agree
    if (s > 1.0 - 1e-12) s = 1.0;
    l = section_frame(ef0, e, s).inverse().act(x);
    return inside || std::abs(l.x()) <= 1e-12 * (m.elem_length[e] + l.norm());
  };
  p.v_target.resize(p.X_ref.size());
  p.v_s.resize(p.X_ref.size());
  p.v_local.resize(p.X_ref.size());
  std::vector<int> v_branch(p.X_ref.size());  // index in `branch` of the vertex's beam
  std::vector<double> v_arc(p.X_ref.size());  // arc length of the vertex's section; -1 / L+1 on end caps
  for (std::size_t i = 0; i < p.X_ref.size(); ++i) {
    const Vec3& x = p.X_ref[i];
    int best_e = -1, best_b = 0;
    bool best_inside = false;
    double best_s = 0.0, best_r = 1e300;
    Vec3 best_l = Vec3::Zero();
    // Candidates: the elements around the nearest station of every beam; the best over all of them.
    for (std::size_t bi = 0; bi < branch.size(); ++bi) {
      const StationGrid& B = branch[bi];
      const int k = B.nearest(x);
      for (int e = B.adr + std::max(0, k - 2); e <= B.adr + std::min(B.num - 1, k + 1); ++e) {
        double s;
        Vec3 l;
        const bool inside = solve_station(e, x, s, l);
        // Prefer a section that contains x; among those (or among none), the one nearest the centreline.
        const double r = inside ? l.tail<2>().norm() : l.norm();
        if ((inside && !best_inside) || (inside == best_inside && r < best_r))
          best_e = e, best_b = static_cast<int>(bi), best_s = s, best_l = l, best_r = r, best_inside = inside;
      }
    }
    const StationGrid& B = branch[best_b];
    p.v_target[i] = best_e;
    p.v_s[i] = best_s;
    p.v_local[i] = best_l;
    v_branch[i] = best_b;
    const double t = B.arc[best_e - B.adr] + best_s * m.elem_length[best_e];
    v_arc[i] = best_inside ? t : (best_s <= 0.0 ? -1.0 : B.length + 1.0);  // end caps: "beyond" the face
  }
  // Blending near joined ends: w = smoothstep(1 - d / blend_length), d the distance from the end face. At a
  // weld between branches the partner is the other branch's end node, which moves with this end: the
  // vertices of every branch there go over to one rigid motion, so the surface does not tear where they meet.
  const std::size_t nb = branch.size();
  std::vector<std::array<int, 2>> partner(nb);
  std::vector<std::array<double, 2>> length(nb), radius(nb, {0.0, 0.0});  // radius: largest of the part's
  bool any = false;                                                       // sections in the end elements
  for (std::size_t bi = 0; bi < nb; ++bi) {
    const BeamJunctions j = beam_junctions(m, branch[bi].beam);
    partner[bi] = {j.start_partner, j.end_partner};
    any = any || j.start_partner != -1 || j.end_partner != -1;
  }
  if (options.blend && any) {
    for (std::size_t i = 0; i < p.X_ref.size(); ++i) {
      const StationGrid& B = branch[v_branch[i]];
      const double r = p.v_local[i].tail<2>().norm();
      if (p.v_target[i] == B.adr) radius[v_branch[i]][0] = std::max(radius[v_branch[i]][0], r);
      if (p.v_target[i] == B.adr + B.num - 1) radius[v_branch[i]][1] = std::max(radius[v_branch[i]][1], r);
    }
    for (std::size_t bi = 0; bi < nb; ++bi)
      for (int end = 0; end < 2; ++end)
        length[bi][end] = options.blend_length > 0.0 ? options.blend_length
                                                     : std::min(radius[bi][end], 0.5 * branch[bi].length);
    p.v_blend_node.assign(p.X_ref.size(), -1);
    p.v_blend_w.assign(p.X_ref.size(), 0.0);
    p.v_blend_local.assign(p.X_ref.size(), Vec3::Zero());
    for (std::size_t i = 0; i < p.X_ref.size(); ++i) {
      const int bi = v_branch[i];
      const std::array<int, 2>& pa = partner[bi];
      const double d[2] = {std::max(0.0, v_arc[i]), std::max(0.0, branch[bi].length - v_arc[i])};
      const int end = (pa[0] != -1 && (pa[1] == -1 || d[0] <= d[1])) ? 0 : 1;
      if (pa[end] == -1 || !(length[bi][end] > 0.0) || d[end] >= length[bi][end]) continue;
      const double t = 1.0 - d[end] / length[bi][end];
      p.v_blend_node[i] = pa[end];
      p.v_blend_w[i] = t * t * (3.0 - 2.0 * t);
      p.v_blend_local[i] = pa[end] == kBlendGround ? p.X_ref[i] : m.node_X0[pa[end]].inverse().act(p.X_ref[i]);
    }
  }
  finish_binding(m, p);
  return p;
}

SkinPart beam_surface(const solver::Model& m, int beam, const BeamSection& section, int segments,
                      int rings_per_element) {
  check_beam(m, beam);
  const BeamSection sec = section.kind == BeamSection::Kind::Equivalent ? equivalent_section(m, beam) : section;
  SkinPart p;
  p.name = m.beam_name[beam];
  p.kind = SkinPart::Kind::Beam;
  p.owner = beam;
  const int adr = m.beam_elem_adr[beam], num = m.beam_elem_num[beam];
  const int rpe = std::max(1, rings_per_element);
  // Ring profile in the section's (y, z) plane, counter-clockwise about the centreline (+x).
  std::vector<Eigen::Vector2d> outer, inner;
  if (sec.kind == BeamSection::Kind::Rectangle) {
    const double w = sec.width / 2.0, hh = sec.height / 2.0;
    outer = {{w, -hh}, {w, hh}, {-w, hh}, {-w, -hh}};
  } else {
    const int n = std::max(3, segments);
    for (int j = 0; j < n; ++j) {
      const double t = 2.0 * kPi * j / n;
      outer.emplace_back(sec.radius * std::cos(t), sec.radius * std::sin(t));
      if (sec.kind == BeamSection::Kind::Tube) inner.emplace_back(sec.inner_radius * std::cos(t), sec.inner_radius * std::sin(t));
    }
  }
  const int n_rings = num * rpe + 1;
  auto add_vertex = [&](int e, double s, const Eigen::Vector2d& yz) {
    p.v_target.push_back(e);
    p.v_s.push_back(s);
    p.v_local.emplace_back(0.0, yz.x(), yz.y());
  };
  auto add_rings = [&](const std::vector<Eigen::Vector2d>& profile) {
    for (int r = 0; r < n_rings; ++r) {
      const int e = adr + std::min(r / rpe, num - 1);
      const double s = (r == n_rings - 1) ? 1.0 : static_cast<double>(r % rpe) / rpe;
      for (const auto& yz : profile) add_vertex(e, s, yz);
    }
  };
  auto add_band = [&](std::uint32_t base, std::uint32_t n, bool reverse) {
    for (int r = 0; r + 1 < n_rings; ++r)
      for (std::uint32_t j = 0; j < n; ++j) {
        const std::uint32_t a = base + r * n + j, b = base + r * n + (j + 1) % n, c = a + n, d = b + n;
        if (!reverse) {
          p.F.push_back({a, b, d});
          p.F.push_back({a, d, c});
        } else {
          p.F.push_back({a, d, b});
          p.F.push_back({a, c, d});
        }
      }
  };
  const auto n = static_cast<std::uint32_t>(outer.size());
  add_rings(outer);
  add_band(0, n, false);
  const std::uint32_t last = static_cast<std::uint32_t>(n_rings - 1) * n;
  if (!inner.empty()) {
    const auto base = static_cast<std::uint32_t>(p.v_target.size());
    add_rings(inner);
    add_band(base, n, true);
    const std::uint32_t ilast = base + last;
    for (std::uint32_t j = 0; j < n; ++j) {  // annular end caps
      const std::uint32_t j1 = (j + 1) % n;
      p.F.push_back({j, base + j, j1});
      p.F.push_back({j1, base + j, base + j1});
      p.F.push_back({last + j, last + j1, ilast + j});
      p.F.push_back({last + j1, ilast + j1, ilast + j});
    }
  } else {
    const auto c0 = static_cast<std::uint32_t>(p.v_target.size());
    add_vertex(adr, 0.0, {0.0, 0.0});
    add_vertex(adr + num - 1, 1.0, {0.0, 0.0});
    for (std::uint32_t j = 0; j < n; ++j) {
      const std::uint32_t j1 = (j + 1) % n;
      p.F.push_back({c0, j1, j});
      p.F.push_back({c0 + 1, last + j, last + j1});
    }
  }
  p.v_bound_ref.clear();
  finish_binding(m, p);
  p.X_ref = p.v_bound_ref;  // a generated surface is its own reference
  return p;
}

Skin default_skin(const solver::Model& m, const std::vector<BeamSection>& sections, int segments,
                  int rings_per_element) {
  Skin skin;
  for (int b = 0; b < static_cast<int>(m.beam_name.size()); ++b) {
    if (m.beam_elem_num[b] <= 0) continue;
    const BeamSection s = b < static_cast<int>(sections.size()) ? sections[b] : BeamSection{};
    skin.parts.push_back(beam_surface(m, b, s, segments, rings_per_element));
  }
  return skin;
}

template <class V>
static void place_impl(const SkinPart& part, const std::vector<SE3>& X_WN, const ElementFrames& ef, std::vector<V>& out) {
  out.resize(part.X_ref.size());
  Placer pl(part, X_WN, ef);
  for (std::size_t i = 0; i < part.X_ref.size(); ++i) {
    const Vec3 x = part.X_ref[i] + (pl.bound(i) - part.v_bound_ref[i]);
    out[i] = x.cast<typename V::Scalar>();
  }
}

void place_part(const SkinPart& part, const std::vector<SE3>& X_WN, const ElementFrames& ef,
                std::vector<Eigen::Vector3f>& out) {
  place_impl(part, X_WN, ef, out);
}

void place_part(const SkinPart& part, const std::vector<SE3>& X_WN, const ElementFrames& ef, std::vector<Vec3>& out) {
  place_impl(part, X_WN, ef, out);
}

// ---- storage
namespace {
// Version 2 adds the junction blending arrays; version 3 static (ground) parts (kind 2) and blending with the
// ground (blend node kBlendGround). Versions 1 and 2 are still read (their files hold neither).
constexpr char kSkinMagic[8] = {'R', 'F', 'S', 'K', 'I', 'N', '3', '\n'};
constexpr char kSkinMagicV2[8] = {'R', 'F', 'S', 'K', 'I', 'N', '2', '\n'};
constexpr char kSkinMagicV1[8] = {'R', 'F', 'S', 'K', 'I', 'N', '1', '\n'};

template <class T>
void put(std::ostream& os, const T& v) {
  os.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void put_array(std::ostream& os, const std::vector<T>& v) {
  if (!v.empty()) os.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}
template <class T>
void get(std::istream& is, T& v) {
  is.read(reinterpret_cast<char*>(&v), sizeof(T));
}
template <class T>
void get_array(std::istream& is, std::vector<T>& v, std::uint64_t n) {
  v.resize(n);
  if (n) is.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}
}  // namespace

void save_skin(const std::filesystem::path& path, const Skin& skin) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be packed");
  AtomicFile f(path);
  std::ostream& os = f.stream();
  os.write(kSkinMagic, sizeof(kSkinMagic));
  put(os, static_cast<std::uint32_t>(skin.parts.size()));
  for (const auto& p : skin.parts) {
    put(os, static_cast<std::uint32_t>(p.name.size()));
    os.write(p.name.data(), static_cast<std::streamsize>(p.name.size()));
    put(os, static_cast<std::uint8_t>(p.kind));
    put(os, static_cast<std::int32_t>(p.owner));
    put(os, static_cast<std::uint64_t>(p.X_ref.size()));
    put(os, static_cast<std::uint64_t>(p.F.size()));
    put_array(os, p.X_ref);
    put_array(os, p.F);
    put_array(os, p.v_target);
    std::vector<double> s = p.v_s;
    s.resize(p.X_ref.size(), 0.0);
    put_array(os, s);
    put_array(os, p.v_local);
    put_array(os, p.v_bound_ref);
    const bool blended = !p.v_blend_node.empty();
    put(os, static_cast<std::uint8_t>(blended));
    if (blended) {
      put_array(os, p.v_blend_node);
      put_array(os, p.v_blend_w);
      put_array(os, p.v_blend_local);
    }
  }
  f.commit();
}

Skin load_skin(const std::filesystem::path& path) {
  std::ifstream is(path, std::ios::binary);
  auto fail = [&](const std::string& why) { return std::runtime_error("cannot read skin '" + path.string() + "': " + why); };
  if (!is) throw fail("cannot open it");
  char magic[8];
  is.read(magic, 8);
  const bool v1 = is && std::memcmp(magic, kSkinMagicV1, 8) == 0;
  const bool v2 = is && std::memcmp(magic, kSkinMagicV2, 8) == 0;
  if (!is || (!v1 && !v2 && std::memcmp(magic, kSkinMagic, 8) != 0))
    throw fail("not a rodforge skin file (or a version newer than this program reads)");
  std::uint32_t n_parts = 0;
  get(is, n_parts);
  Skin skin;
  for (std::uint32_t k = 0; k < n_parts && is; ++k) {
    SkinPart p;
    std::uint32_t len = 0;
    get(is, len);
    if (len > (1u << 20)) throw fail("corrupt part name");
    p.name.resize(len);
    is.read(p.name.data(), len);
    std::uint8_t kind = 0;
    std::int32_t owner = 0;
    std::uint64_t nv = 0, nf = 0;
    get(is, kind);
    get(is, owner);
    get(is, nv);
    get(is, nf);
    if (!is || kind > ((v1 || v2) ? 1 : 2) || nv > (1ull << 32) || nf > (1ull << 33)) throw fail("corrupt header of part " + std::to_string(k));
    p.kind = static_cast<SkinPart::Kind>(kind);
    p.owner = owner;
    get_array(is, p.X_ref, nv);
    get_array(is, p.F, nf);
    get_array(is, p.v_target, nv);
    get_array(is, p.v_s, nv);
    get_array(is, p.v_local, nv);
    get_array(is, p.v_bound_ref, nv);
    std::uint8_t blended = 0;
    if (!v1) get(is, blended);
    if (blended) {
      get_array(is, p.v_blend_node, nv);
      get_array(is, p.v_blend_w, nv);
      get_array(is, p.v_blend_local, nv);
    }
    for (const auto& t : p.F)
      if (t[0] >= nv || t[1] >= nv || t[2] >= nv) throw fail("triangle index out of range in part '" + p.name + "'");
    skin.parts.push_back(std::move(p));
  }
  if (!is) throw fail("truncated");
  return skin;
}

}  // namespace rf::exporter
