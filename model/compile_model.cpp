// model/compile_model.cpp — Spec to solver::Model: geometry, frames, elements, bodies, supports, loads.
#include "model/compile_model.hpp"

#include <Eigen/Dense>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseQR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "model/analysis_options.hpp"
#include "model/section_shapes.hpp"
#include "solver/inertia.hpp"
#include "solver/input_names.hpp"
#include "solver/lie/se3.hpp"
#include "solver/rest_linearisation.hpp"
#include "solver/static_solver.hpp"

namespace rf::model {
namespace {

using solver::Model;
using solver::NamedPoint;
using solver::NodalLoad;

// Largest reference rotation of one element: the helicoidal interpolation needs it well below pi.
constexpr double kMaxReferenceAngle = 2.5;

struct Compiler {
  const Spec& spec;
  DiagnosticSink& sink;
  Model m;
  std::map<std::string, int> point_index;  // name -> index in m.points

  int add_node(const SE3& X, const std::string& name) {
    m.node_X0.push_back(X);
    m.node_fixed.push_back(0);
    m.node_name.push_back(name);
    return m.n_nodes++;
  }

  void add_point(const std::string& name, int node, const SE3& X_NP) {
    point_index[name] = static_cast<int>(m.points.size());
    m.points.push_back({name, node, X_NP});
  }

  const NamedPoint* find_point(const std::string& name) const {
    auto it = point_index.find(name);
    return it == point_index.end() ? nullptr : &m.points[it->second];
  }

  std::vector<std::string> point_names() const {
    std::vector<std::string> names;
    for (const auto& p : m.points) names.push_back(p.name);
    return names;
  }

  // "unknown point 'x' (did you mean 'y'?)", or the points of the item when only the suffix is wrong.
  std::string unknown_point_message(const std::string& what, const std::string& name) const {
    std::string msg = what + ": unknown point '" + name + "'";
    const std::string s = closest_match(name, point_names());
    const std::string item = name.substr(0, name.find('.'));
    const auto beam = std::find(m.beam_name.begin(), m.beam_name.end(), item);
    if (!s.empty()) {
      msg += " (did you mean '" + s + "'?)";
    } else if (beam != m.beam_name.end()) {
      const int n = m.beam_elem_num[beam - m.beam_name.begin()];
      msg += "; beam '" + item + "' has points " + item + ".start, " + item + ".end and " + item + ".0 to " + item +
             "." + std::to_string(n);
    } else {
      msg += " (points are named BEAM.start, BEAM.end, BEAM.<node index> or by a rigid body's name)";
    }
    return msg;
  }

  SE3 point_world(const NamedPoint& p) const { return m.node_X0[p.node] * p.X_NP; }

  // Frame whose x axis is t and whose z axis leans toward the hint.
  static Mat3 frame_from_tangent(const Vec3& t, const std::optional<Vec3>& hint) {
    Vec3 h = hint ? hint->normalized() : Vec3::UnitZ();
    if (!hint && std::abs(t.dot(h)) > 0.99) h = Vec3::UnitX();
    Vec3 e2 = h.cross(t);
    if (e2.norm() < 1e-9) e2 = t.unitOrthogonal();  // hint parallel to the tangent: any normal
    e2.normalize();
    Mat3 R;
    R.col(0) = t;
    R.col(1) = e2;
    R.col(2) = t.cross(e2);
    return R;
  }

  // Minimal rotation taking unit vector u to unit vector v.
  static Mat3 rotation_between(const Vec3& u, const Vec3& v) {
    const Vec3 axis = u.cross(v);
    const double s = axis.norm(), c = u.dot(v);
    if (s < 1e-15) return Mat3::Identity();
    return lie::exp_so3(axis / s * std::atan2(s, c));
  }

  // Node positions and tangents of a beam, or false with an error reported.
  bool beam_geometry(const BeamSpec& b, const Vec3& start, const std::optional<Vec3>& end, std::vector<Vec3>& P,
                     std::vector<Vec3>& T) {
    const std::string who = "beam '" + b.name + "'";
    const int N = b.elements;
    if (b.arc) {
      const ArcSpec& a = *b.arc;
      if (std::abs(a.angle) / N > kMaxReferenceAngle) {
        sink.error(b.elements_src, who + ": each element turns by more than 2.5 rad; use more elements");
        return false;
      }
      const Vec3 axis = a.axis.normalized();
      const Vec3 r0 = start - a.center;
      if (r0.norm() == 0.0) { sink.error(a.src, who + ": arc start coincides with its center"); return false; }
      if (std::abs(r0.normalized().dot(axis)) > 1e-9) {
        sink.error(a.src, who + ": arc start must lie in the plane through the center normal to the axis");
        return false;
      }
      for (int i = 0; i <= N; ++i) {
        const double phi = a.angle * i / N;
        const Vec3 r = lie::exp_so3(axis * phi) * r0;
        P.push_back(a.center + r);
        T.push_back((a.angle > 0 ? 1.0 : -1.0) * axis.cross(r).normalized());
      }
      return true;
    }
    std::vector<Vec3> poly = b.points;
    if (poly.empty()) poly = {start, *end};
    std::vector<double> len;
    double total = 0.0;
    for (size_t k = 0; k + 1 < poly.size(); ++k) {
      len.push_back((poly[k + 1] - poly[k]).norm());
      if (len.back() <= 1e-12 * std::max(1.0, poly[k].norm())) {
        sink.error(b.points.empty() ? b.src : b.points_src,
                   who + ": zero-length segment between points " + std::to_string(k) + " and " + std::to_string(k + 1));
        return false;
      }
      total += len.back();
    }
    const int S = static_cast<int>(len.size());
    if (N < S) {
      sink.error(b.elements_src, who + ": " + std::to_string(N) + " elements cannot cover " + std::to_string(S) +
                                     " polyline segments (use at least one per segment)");
      return false;
    }
    // Elements per segment proportional to length, at least one each (largest remainder).
    std::vector<int> per(S, 1);
    int left = N - S;
    std::vector<std::pair<double, int>> want;
    for (int k = 0; k < S; ++k) want.push_back({N * len[k] / total - 1.0, k});
    for (auto& w : want) {
      const int extra = std::max(0, static_cast<int>(std::floor(w.first)));
      const int take = std::min(extra, left);
      per[w.second] += take;
      left -= take;
      w.first -= take;
    }
    std::sort(want.begin(), want.end(), [](auto& x, auto& y) { return x.first > y.first; });
    for (int k = 0; left > 0; k = (k + 1) % S, --left) per[want[k].second] += 1;
    for (int k = 0; k < S; ++k) {
      const Vec3 dir = (poly[k + 1] - poly[k]) / len[k];
      for (int i = 0; i < per[k]; ++i) {
        P.push_back(poly[k] + (poly[k + 1] - poly[k]) * (static_cast<double>(i) / per[k]));
        if (i == 0 && k > 0) {
          const Vec3 prev = (poly[k] - poly[k - 1]).normalized();
          Vec3 bis = prev + dir;
          if (bis.norm() < 1e-9) {
            sink.error(b.points_src, who + ": the polyline folds back on itself at point " + std::to_string(k));
            return false;
          }
          T.push_back(bis.normalized());
        } else {
          T.push_back(dir);
        }
      }
    }
    P.push_back(poly.back());
    T.push_back((poly[S] - poly[S - 1]).normalized());
    // End tangents mirror the neighbouring vertex tangent across the end chord, so a polyline sampling
    // a smooth curve gets that curve's end tangents (exactly so for a circle); a single segment keeps
    // its chord.
    if (P.size() > 2) {
      const Vec3 c0 = (P[1] - P[0]).normalized(), c1 = (P[P.size() - 1] - P[P.size() - 2]).normalized();
      T.front() = (2.0 * T[1].dot(c0) * c0 - T[1]).normalized();
      T.back() = (2.0 * T[T.size() - 2].dot(c1) * c1 - T[T.size() - 2]).normalized();
    }
    return true;
  }

  bool section_of(const BeamSpec& b, Mat6& C, Vec6& M) { return section_of(b, b.section, C, M); }
  bool section_of(const BeamSpec& b, const SectionSpec& s, Mat6& C, Vec6& M) {
    if (!s.material.empty()) {
      auto it = spec.materials.find(s.material);
      if (it == spec.materials.end()) {
        sink.error(s.material_src, "beam '" + b.name + "': unknown material '" + s.material + "'");
        return false;
      }
      const MaterialSpec& mat = it->second;
      const double nu = mat.nu ? *mat.nu : mat.E / (2.0 * *mat.G) - 1.0;
      const double G = mat.G ? *mat.G : mat.E / (2.0 * (1.0 + nu));
      section_from_material(shape_properties(s.shape, nu), mat.E, G, mat.density, C, M);
      return true;
    }
    if (!s.stiffness) {
      sink.error(s.src, "beam '" + b.name + "': section needs a stiffness (EA ... EI3 or stiffness) or a material");
      return false;
    }
    C = *s.stiffness;
    const double rA = s.mass_per_length.value_or(0.0);
    const Vec3 rI = s.rotary_inertia.value_or(Vec3::Zero());
    M << rA, rA, rA, rI.x(), rI.y(), rI.z();
    return true;
  }

  /// Where a section's extreme fibres are and its modulus, for the outputs; none known: no corners, radius 0, NaN.
  struct Fibres {
    std::vector<Vec2> corners;
    double radius = 0.0;
    double modulus = std::numeric_limits<double>::quiet_NaN();
  };
  Fibres fibres_of(const SectionSpec& s) const {
    Fibres f;
    if (s.material.empty()) {
      f.corners = s.fibres;
      f.modulus = s.modulus.value_or(f.modulus);
      return f;
    }
    const auto it = spec.materials.find(s.material);
    if (it != spec.materials.end()) f.modulus = it->second.E;
    if (s.shape.kind == ShapeSpec::Kind::Circle) f.radius = s.shape.radius;
    if (s.shape.kind == ShapeSpec::Kind::Tube) f.radius = s.shape.outer_radius;
    if (s.shape.kind == ShapeSpec::Kind::Rectangle) {
      const double y = 0.5 * s.shape.width, z = 0.5 * s.shape.height;
      f.corners = {Vec2(-y, -z), Vec2(y, -z), Vec2(y, z), Vec2(-y, z)};
    }
    return f;
  }
  /// An element between two stations: the corners of both (its section is their mean; a strain peaks at the
  /// outermost of them), the larger radius, the mean modulus.
  static Fibres between(const Fibres& a, const Fibres& b) {
    Fibres f;
    if ((a.corners.empty() && a.radius == 0.0) || (b.corners.empty() && b.radius == 0.0)) return f;
    f.corners = a.corners;
    f.corners.insert(f.corners.end(), b.corners.begin(), b.corners.end());
    f.radius = std::max(a.radius, b.radius);
    f.modulus = 0.5 * (a.modulus + b.modulus);
    return f;
  }
  void add_fibres(const Fibres& f) {
    m.elem_fibre_adr.push_back(static_cast<int>(m.fibre_yz.size()));
    m.elem_fibre_num.push_back(static_cast<int>(f.corners.size()));
    m.fibre_yz.insert(m.fibre_yz.end(), f.corners.begin(), f.corners.end());
    m.elem_fibre_radius.push_back(f.radius);
    m.elem_modulus.push_back(f.modulus);
  }

  // A beam whose references are resolved: nodes, elements, points.
  void build_beam(const BeamSpec& b, int beam_id) {
    const NamedPoint* start_ref = b.start.ref.empty() ? nullptr : find_point(b.start.ref);
    const NamedPoint* end_ref = (b.end && !b.end->ref.empty()) ? find_point(b.end->ref) : nullptr;
    const Vec3 start = start_ref          ? point_world(*start_ref).p
                       : b.start.coords   ? *b.start.coords
                       : b.points.empty() ? (b.stations.empty() ? Vec3::Zero() : b.stations.front().position)
                                          : b.points.front();
    std::optional<Vec3> end;
    if (b.end) end = end_ref ? point_world(*end_ref).p : *b.end->coords;
    std::vector<Vec3> P, T;
    const bool by_station = !b.stations.empty();
    if (by_station) {
      // The stations' positions as a polyline of one element per segment (its tangent rule included).
      BeamSpec poly = b;
      poly.points.clear();
      for (const auto& st : b.stations) poly.points.push_back(st.position);
      poly.points_src = b.stations_src;
      if (!beam_geometry(poly, poly.points.front(), poly.points.back(), P, T)) return;
    } else if (!beam_geometry(b, start, end, P, T)) {
      return;
    }
    // Sections: one for the beam, or each element the average of its two stations'.
    std::vector<Mat6> C_elem(b.elements);
    std::vector<Vec6> M_elem(b.elements);
    std::vector<Fibres> fibres_elem(b.elements);
    if (by_station) {
      for (int e = 0; e < b.elements; ++e)
        fibres_elem[e] = between(fibres_of(b.stations[e].section), fibres_of(b.stations[e + 1].section));
      std::vector<Mat6> C_st(b.stations.size());
      std::vector<Vec6> M_st(b.stations.size());
      for (size_t i = 0; i < b.stations.size(); ++i)
        if (!section_of(b, b.stations[i].section, C_st[i], M_st[i])) return;
      for (int e = 0; e < b.elements; ++e) {
        C_elem[e] = 0.5 * (C_st[e] + C_st[e + 1]);
        M_elem[e] = 0.5 * (M_st[e] + M_st[e + 1]);
      }
    } else {
      Mat6 C;
      Vec6 M;
      if (!section_of(b, C, M)) return;
      std::fill(C_elem.begin(), C_elem.end(), C);
      std::fill(M_elem.begin(), M_elem.end(), M);
      std::fill(fibres_elem.begin(), fibres_elem.end(), fibres_of(b.section));
    }
    // Frames: the first from the z-axis hint, the others by parallel transport (rotation-minimising); a
    // station's own z axis, when given, sets its frame.
    std::vector<SE3> F(P.size());
    F[0].R = frame_from_tangent(T[0], by_station ? b.stations[0].z_axis : b.z_axis);
    for (size_t i = 1; i < P.size(); ++i) {
      F[i].R = rotation_between(T[i - 1], T[i]) * F[i - 1].R;
      if (by_station && b.stations[i].z_axis) F[i].R = frame_from_tangent(T[i], b.stations[i].z_axis);
    }
    for (size_t i = 0; i < P.size(); ++i) F[i].p = P[i];

    const int N = b.elements;
    std::vector<int> node(N + 1);
    std::vector<SE3> X_NS(N + 1);  // section frame in node frame
    for (int i = 0; i <= N; ++i) {
      const NamedPoint* ref = (i == 0) ? start_ref : (i == N ? end_ref : nullptr);
      if (ref) {
        node[i] = ref->node;
        X_NS[i] = m.node_X0[ref->node].inverse() * F[i];
      } else {
        node[i] = add_node(F[i], b.name + "." + std::to_string(i));
      }
    }
    m.beam_name.push_back(b.name);
    m.beam_src.push_back(b.src);
    m.beam_elem_adr.push_back(m.n_elements);
    m.beam_elem_num.push_back(N);
    for (int i = 0; i < N; ++i) {
      const Vec6 d0 = lie::log_se3(F[i].inverse() * F[i + 1]);
      const double L = d0.head<3>().norm();
      if (d0.tail<3>().norm() > kMaxReferenceAngle || T[i].dot(T[i + 1]) < std::cos(kMaxReferenceAngle)) {
        sink.error(b.elements_src, "beam '" + b.name + "': element " + std::to_string(i) +
                                       " turns by more than 2.5 rad; use more elements");
        return;
      }
      m.elem_node_a.push_back(node[i]);
      m.elem_node_b.push_back(node[i + 1]);
      m.elem_X_NA.push_back(X_NS[i]);
      m.elem_X_NB.push_back(X_NS[i + 1]);
      m.elem_offsets.push_back((X_NS[i].is_identity(0.0) && X_NS[i + 1].is_identity(0.0)) ? 0 : 1);
      m.elem_length.push_back(L);
      m.elem_strain0.push_back(d0 / L);
      m.elem_stiffness.push_back(C_elem[i]);
      m.elem_mass.push_back(M_elem[i]);
      m.elem_beam.push_back(beam_id);
      add_fibres(fibres_elem[i]);
      ++m.n_elements;
    }
    for (int i = 0; i <= N; ++i) add_point(b.name + "." + std::to_string(i), node[i], X_NS[i]);
    add_point(b.name + ".start", node[0], X_NS[0]);
    add_point(b.name + ".end", node[N], X_NS[N]);
  }

  void build_body(const RigidBodySpec& r, const NamedPoint* attach) {
    SE3 X_WB;
    X_WB.R = r.orientation.normalized().toRotationMatrix();
    X_WB.p = r.position;
    int node;
    SE3 X_NB;
    if (attach) {
      node = attach->node;
      X_NB = m.node_X0[node].inverse() * X_WB;
    } else {
      // The node sits at the reference point (default: the centre of gravity), with the body's axes.
      SE3 X_WN = X_WB;
      if (r.reference_point) X_WN.p = *r.reference_point;
      node = add_node(X_WN, r.name);
      X_NB = X_WN.inverse() * X_WB;
      if (r.velocity || r.angular_velocity) {
        // Node body twist from the world velocity of the centre of gravity and the angular velocity.
        const Vec3 w = r.angular_velocity.value_or(Vec3::Zero());
        const Vec3 v_cog = r.velocity.value_or(Vec3::Zero());
        const Vec3 v_node = v_cog + w.cross(X_WN.p - X_WB.p);
        if (m.node_v0.size() < static_cast<size_t>(m.n_nodes)) m.node_v0.resize(m.n_nodes, Vec6::Zero());
        m.node_v0[node].head<3>() = X_WN.R.transpose() * v_node;
        m.node_v0[node].tail<3>() = X_WN.R.transpose() * w;
      }
    }
    m.body_name.push_back(r.name);
    m.body_node.push_back(node);
    m.body_X_NB.push_back(X_NB);
    m.body_mass.push_back(r.mass);
    m.body_inertia.push_back(r.inertia);
    // The body's point is its reference point (its node, where pins act), the centre of gravity by
    // default; NAME.cog is always the centre of gravity.
    SE3 X_NP = X_NB;
    if (r.reference_point && !attach) X_NP = SE3{X_NB.R, Vec3::Zero()};
    add_point(r.name, node, X_NP);
    add_point(r.name + ".cog", node, X_NB);
  }

  // Resolves items in dependency order (beams may start at other beams' points or at bodies).
  void build_items() {
    std::set<std::string> names;
    for (const auto& b : spec.beams) names.insert(b.name);
    for (const auto& r : spec.bodies) names.insert(r.name);
    std::vector<int> pending_beams(spec.beams.size()), pending_bodies(spec.bodies.size());
    for (size_t i = 0; i < spec.beams.size(); ++i) pending_beams[i] = static_cast<int>(i);
    for (size_t i = 0; i < spec.bodies.size(); ++i) pending_bodies[i] = static_cast<int>(i);
    int beam_id = 0;
    bool progress = true;
    while (progress && (!pending_beams.empty() || !pending_bodies.empty())) {
      progress = false;
      for (auto it = pending_bodies.begin(); it != pending_bodies.end();) {
        const RigidBodySpec& r = spec.bodies[*it];
        const NamedPoint* attach = r.attached_to.empty() ? nullptr : find_point(r.attached_to);
        if (!r.attached_to.empty() && !attach) { ++it; continue; }
        build_body(r, attach);
        it = pending_bodies.erase(it);
        progress = true;
      }
      for (auto it = pending_beams.begin(); it != pending_beams.end();) {
        const BeamSpec& b = spec.beams[*it];
        const bool start_ok = b.start.ref.empty() || find_point(b.start.ref);
        const bool end_ok = !b.end || b.end->ref.empty() || find_point(b.end->ref);
        if (!start_ok || !end_ok) { ++it; continue; }
        build_beam(b, beam_id++);
        it = pending_beams.erase(it);
        progress = true;
      }
    }
    // Whatever is left refers to a point that does not exist or to itself through a cycle.
    auto report = [&](const SourceLoc& loc, const std::string& who, const std::string& ref) {
      const std::string item = ref.substr(0, ref.find('.'));
      if (names.count(item))
        sink.error(loc, who + ": '" + ref + "' cannot be resolved: the connections form a cycle or name a "
                              "point that item does not have");
      else
        sink.error(loc, unknown_point_message(who, ref));
    };
    for (int i : pending_bodies)
      report(spec.bodies[i].attached_to_src, "rigid body '" + spec.bodies[i].name + "'", spec.bodies[i].attached_to);
    for (int i : pending_beams) {
      const BeamSpec& b = spec.beams[i];
      if (!b.start.ref.empty() && !find_point(b.start.ref)) report(b.start.src, "beam '" + b.name + "' start", b.start.ref);
      if (b.end && !b.end->ref.empty() && !find_point(b.end->ref)) report(b.end->src, "beam '" + b.name + "' end", b.end->ref);
    }
  }

  void build_supports() {
    for (size_t i = 0; i < spec.supports.size(); ++i) {
      const SupportSpec& s = spec.supports[i];
      const std::string who = "supports[" + std::to_string(i) + "]";
      const NamedPoint* p = find_point(s.point);
      if (!p) { sink.error(s.point_src, unknown_point_message(who, s.point)); continue; }
      if (s.kind == SupportSpec::Kind::Clamp) {
        m.node_fixed[p->node] = 0x3f;
      } else {
        if (p->X_NP.p.norm() > 1e-12 * m.characteristic_length) {
          sink.error(s.point_src, who + ": a pin at '" + s.point + "' is offset from its node; pins are only "
                                        "supported at beam nodes and at a body's centre of gravity");
          continue;
        }
        m.node_fixed[p->node] |= 0x07;
      }
    }
  }

  int current_profile = -1;  // profile index of the load being compiled
  int current_source = -1;   // index in spec.loads of the load being compiled
  bool current_gravity = false;

  void build_joints() {
    for (size_t i = 0; i < spec.joints.size(); ++i) {
      const JointSpec& js = spec.joints[i];
      const std::string who = "joints[" + std::to_string(i) + "] '" + js.name + "'";
      const NamedPoint* pa = js.a == "ground" ? nullptr : find_point(js.a);
      const NamedPoint* pb = find_point(js.b);
      if (js.a != "ground" && !pa) sink.error(js.a_src, unknown_point_message(who + ": a", js.a));
      if (!pb) sink.error(js.b_src, unknown_point_message(who + ": b", js.b));
      if ((js.a != "ground" && !pa) || !pb) continue;
      if (pa && pa->node == pb->node) {
        sink.error(js.b_src, who + ": '" + js.a + "' and '" + js.b + "' are on the same rigid node; a joint needs "
                                  "two bodies");
        continue;
      }
      // Joint frame in world: z along the axis, x toward the hint (or any normal), origin at `position`.
      SE3 G;
      G.p = js.position ? *js.position : point_world(*pb).p;
      const Vec3 z = js.axis.normalized();
      Vec3 x = js.x_axis ? *js.x_axis : (std::abs(z.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY());
      x = (x - x.dot(z) * z).normalized();
      G.R.col(0) = x;
      G.R.col(1) = z.cross(x);
      G.R.col(2) = z;
      solver::Joint j;
      j.name = js.name;
      static const std::map<std::string, solver::JointType> kTypes = {
          {"fixed", solver::JointType::Fixed},         {"revolute", solver::JointType::Revolute},
          {"prismatic", solver::JointType::Prismatic}, {"cylindrical", solver::JointType::Cylindrical},
          {"spherical", solver::JointType::Spherical}, {"universal", solver::JointType::Universal},
          {"planar", solver::JointType::Planar}};
      j.type = kTypes.at(js.type);
      j.node_a = pa ? pa->node : -1;
      j.node_b = pb->node;
      j.X_NA_J = pa ? m.node_X0[pa->node].inverse() * G : G;
      j.X_NB_J = m.node_X0[pb->node].inverse() * G;
      j.stiffness = js.stiffness;
      j.damping = js.damping;
      j.rest = js.rest;
      if (js.motion || js.force) {
        j.drive = js.motion ? solver::Joint::Drive::Motion : solver::Joint::Drive::Force;
        j.profile = static_cast<int>(m.profiles.size());
        m.profiles.push_back(js.motion ? *js.motion : *js.force);
      }
      // A rigidly imposed motion must start where the joint is: its coordinate is 0 in the reference state.
      if (j.driven_rigidly() && spec.analysis.type == "dynamic") {
        const double q0 = js.motion->value(0.0);
        const double scale = j.type == solver::JointType::Revolute ? 1.0 : m.characteristic_length;
        if (std::abs(q0) > 1e-9 * scale)
          sink.error(js.motion_src, who + ": the prescribed motion starts at " + std::to_string(q0) +
                                        (j.type == solver::JointType::Revolute ? " rad" : " m") +
                                        " but the joint's coordinate is 0 in the model's reference state; start "
                                        "the profile at 0 (or make the joint flexible to pre-load its spring)");
      }
      const int index = static_cast<int>(m.joints.size());
      m.joints.push_back(j);
      m.joint_src.push_back(js.src);
      for (const auto& row : solver::joint_rows(j.type, index)) m.constraints.push_back(row);
      if (j.driven_rigidly()) m.constraints.push_back(solver::coordinate_row(j.type, index));
    }
  }

  // Closed loops often constrain some directions twice (a planar four-bar of revolute joints fixes the
  // out-of-plane motion more than once). Rows whose gradients at the reference state depend on earlier
  // ones (Gram-Schmidt on B^T over the free dofs) are dropped, each reported with its joint and
  // direction, so the multipliers stay unique and the iteration matrix regular.
  void drop_redundant_constraints() {
    const int nc = static_cast<int>(m.constraints.size());
    if (nc == 0) return;
    // Only the free dofs of the joints' nodes: every other row of B^T is zero and changes no rank, and the
    // dense matrix stays the size of the joints, not of the model (beams of 10^4 elements had made it GBs).
    std::vector<int> free_index(6 * m.n_nodes, -1);
    int n_free = 0;
    for (int r = 0; r < nc; ++r) {
      const solver::Joint& j = m.joints[m.constraints[r].joint];
      for (int n : {j.node_a, j.node_b})
        if (n >= 0)
          for (int k = 0; k < 6; ++k)
            if (!(m.node_fixed[n] & (1u << k)) && free_index[6 * n + k] < 0) free_index[6 * n + k] = n_free++;
    }
    // B^T, sparse: a joint's rows touch its two nodes only, so a chain of bodies stays banded.
    std::vector<Eigen::Triplet<double>> entries;
    for (int r = 0; r < nc; ++r) {
      const solver::Joint& j = m.joints[m.constraints[r].joint];
      double c;
      Vec6 ga, gb;
      solver::constraint_row(j, m.constraints[r], j.node_a >= 0 ? &m.node_X0[j.node_a] : nullptr, m.node_X0[j.node_b],
                             c, ga, gb);
      // Lengths scaled by the model size, so that translation and rotation rows compare.
      for (int k = 0; k < 6; ++k) {
        const double w = k < 3 ? m.characteristic_length : 1.0;
        if (j.node_a >= 0 && free_index[6 * j.node_a + k] >= 0)
          entries.emplace_back(free_index[6 * j.node_a + k], r, ga[k] * w);
        if (free_index[6 * j.node_b + k] >= 0) entries.emplace_back(free_index[6 * j.node_b + k], r, gb[k] * w);
      }
    }
    using SpMat = Eigen::SparseMatrix<double>;
    SpMat Bt(n_free, nc);
    Bt.setFromTriplets(entries.begin(), entries.end());  // sums a node's two entries of one row
    // Unit columns: a row is dependent when what the rows before it leave of it is below 1e-8 of its norm.
    Bt.makeCompressed();
    std::vector<double> norm0(nc);
    for (int r = 0; r < nc; ++r) {
      norm0[r] = Bt.col(r).norm();
      if (norm0[r] > 0.0)
        for (SpMat::InnerIterator it(Bt, r); it; ++it) it.valueRef() /= norm0[r];
    }
    // Left-looking QR in the rows' order (no reordering): a row adds rank when its remaining column's norm is at
    // least the threshold, else Eigen moves it to the end. So the kept rows are the greedy choice in the given order,
    // found in the cost of a sparse factorisation (a dense Gram-Schmidt took 40 s for a chain of 600 bodies).
    // Returns the rank; marks the independent columns in `independent` when given.
    auto rank_in_order = [](const SpMat& columns, std::vector<char>* independent) {
      Eigen::SparseQR<SpMat, Eigen::NaturalOrdering<int>> qr;
      qr.setPivotThreshold(1e-8);
      qr.compute(columns);
      if (independent)
        for (Eigen::Index i = 0; i < qr.rank(); ++i) (*independent)[qr.colsPermutation().indices()[i]] = 1;
      return qr.rank();
    };
    std::vector<char> independent(nc, 0);
    rank_in_order(Bt, &independent);
    // Greedy in the given order: keep a row when it adds rank to the rows kept before it.
    std::vector<int> keep;
    std::set<int> reported_joint;
    // Whether row r (being dropped) and every other row of its joint add nothing: none of the joint's rows
    // before r was kept, and none after r would be. Only the rows before the joint count (the kept ones span
    // them): of two identical joints the first does the work and the later one is the duplicate, never both.
    auto whole_joint_redundant = [&](int r, const std::vector<int>& kept) {
      const int joint = m.constraints[r].joint;
      for (int k : kept)
        if (m.constraints[k].joint == joint) return false;
      std::vector<Eigen::Triplet<double>> both;
      Eigen::Index col = 0;
      auto append = [&](int q) {
        for (SpMat::InnerIterator it(Bt, q); it; ++it) both.emplace_back(static_cast<int>(it.row()), col, it.value());
        ++col;
      };
      for (int q : kept) append(q);
      bool any = false;
      for (int q = 0; q < nc; ++q)
        if (m.constraints[q].joint == joint) append(q), any = any || norm0[q] > 0.0;
      if (kept.empty()) return !any;
      SpMat columns(n_free, col);
      columns.setFromTriplets(both.begin(), both.end());
      columns.makeCompressed();
      return rank_in_order(columns, nullptr) == static_cast<Eigen::Index>(kept.size());
    };
    for (int r = 0; r < nc; ++r) {
      if (independent[r]) {
        keep.push_back(r);
      } else if (m.constraints[r].kind == solver::ConstraintRow::Kind::Coordinate) {
        // Dropping a drive would silently change the problem: the mechanism has no freedom left there.
        const solver::ConstraintRow& row = m.constraints[r];
        sink.error(m.joint_src[row.joint], "joint '" + m.joints[row.joint].name + "': its " + row.direction +
                                               " is already fixed by the other joints, supports and drives: the "
                                               "model is over-constrained (remove a drive or a joint, or make one "
                                               "flexible)");
      } else if (whole_joint_redundant(r, keep)) {
        // Every row of this joint repeats others: the joint is a duplicate (two joints on the same pair, a
        // joint to ground on a clamped part), which says the model is not what its author meant.
        const solver::ConstraintRow& row = m.constraints[r];
        if (reported_joint.insert(row.joint).second)
          sink.error(m.joint_src[row.joint], "joint '" + m.joints[row.joint].name + "' adds no constraint: every "
                                                 "direction it holds is already held by the other joints and supports "
                                                 "(it over-constrains its parts; remove it or make it flexible)");
      } else {
        const solver::ConstraintRow& row = m.constraints[r];
        const std::string& jn = m.joints[row.joint].name;
        sink.warning(m.joint_src[row.joint],
                     "joint '" + jn + "': the constraint on " + row.direction +
                         (norm0[r] == 0.0 ? " acts only on held degrees of freedom"
                                          : " repeats constraints of other joints or supports") +
                         "; it is left out");
      }
    }
    std::vector<solver::ConstraintRow> kept;
    for (int r : keep) kept.push_back(m.constraints[r]);
    m.constraints = kept;
  }

  void add_load(int node, const SE3& X_NP, const Vec3& f, const Vec3& mo, bool follower) {
    NodalLoad l;
    l.node = node;
    l.X_NP = X_NP;
    l.force = f;
    l.moment = mo;
    l.follower = follower;
    l.gravity = current_gravity;
    l.profile = current_profile;
    l.source = current_source;
    m.loads.push_back(l);
  }

  void build_loads() {
    m.n_load_items = static_cast<int>(spec.loads.size());
    std::map<std::string, int> beam_id;
    for (size_t b = 0; b < m.beam_name.size(); ++b) beam_id[m.beam_name[b]] = static_cast<int>(b);
    for (size_t i = 0; i < spec.loads.size(); ++i) {
      const LoadSpec& l = spec.loads[i];
      const std::string who = "loads[" + std::to_string(i) + "]";
      current_gravity = l.kind == LoadSpec::Kind::Gravity;
      current_profile = -1;
      current_source = static_cast<int>(i);
      if (l.profile.kind != solver::TimeProfile::Kind::Constant || l.profile.to != 1.0) {
        current_profile = static_cast<int>(m.profiles.size());
        m.profiles.push_back(l.profile);
      }
      switch (l.kind) {
        case LoadSpec::Kind::PointForce:
        case LoadSpec::Kind::PointMoment: {
          const NamedPoint* p = find_point(l.point);
          if (!p) { sink.error(l.target_src, unknown_point_message(who, l.point)); break; }
          const bool force = l.kind == LoadSpec::Kind::PointForce;
          add_load(p->node, p->X_NP, force ? l.value : Vec3::Zero(), force ? Vec3::Zero() : l.value, l.follower);
          break;
        }
        case LoadSpec::Kind::Gravity: {
          // Lumped: half of each element's mass at each end, and every rigid body at its centre of gravity.
          for (int e = 0; e < m.n_elements; ++e) {
            const double half = 0.5 * m.elem_mass[e][0] * m.elem_length[e];
            if (half == 0.0) continue;
            add_load(m.elem_node_a[e], m.elem_X_NA[e], half * l.value, Vec3::Zero(), false);
            add_load(m.elem_node_b[e], m.elem_X_NB[e], half * l.value, Vec3::Zero(), false);
          }
          for (size_t b = 0; b < m.body_name.size(); ++b)
            add_load(m.body_node[b], m.body_X_NB[b], m.body_mass[b] * l.value, Vec3::Zero(), false);
          break;
        }
        case LoadSpec::Kind::ActiveStress: {
          auto it = beam_id.find(l.beam);
          if (it == beam_id.end()) {
            std::string msg = who + ": unknown beam '" + l.beam + "'";
            const std::string s = closest_match(l.beam, m.beam_name);
            if (!s.empty()) msg += " (did you mean '" + s + "'?)";
            sink.error(l.target_src, msg);
            break;
          }
          const int adr = m.beam_elem_adr[it->second], num = m.beam_elem_num[it->second];
          const int last = l.last_station < 0 ? num : l.last_station;
          if (last > num) {
            sink.error(l.stations_src, who + ": stations: beam '" + l.beam + "' has stations 0 to " + std::to_string(num));
            break;
          }
          solver::BeamActuation act;
          act.profile = current_profile;
          act.source = current_source;
          for (int e = adr + l.first_station; e < adr + last; ++e) {
            act.elements.push_back(e);
            act.rest_strain_shift.push_back(m.elem_stiffness[e].ldlt().solve(l.stress));
          }
          m.actuations.push_back(std::move(act));
          break;
        }
        case LoadSpec::Kind::DistributedForce:
        case LoadSpec::Kind::DistributedMoment: {
          auto it = beam_id.find(l.beam);
          if (it == beam_id.end()) {
            std::string msg = who + ": unknown beam '" + l.beam + "'";
            const std::string s = closest_match(l.beam, m.beam_name);
            if (!s.empty()) msg += " (did you mean '" + s + "'?)";
            sink.error(l.target_src, msg);
            break;
          }
          const bool force = l.kind == LoadSpec::Kind::DistributedForce;
          const int adr = m.beam_elem_adr[it->second], num = m.beam_elem_num[it->second];
          for (int e = adr; e < adr + num; ++e) {
            const Vec3 half = 0.5 * m.elem_length[e] * l.value;
            const Vec3 f = force ? half : Vec3::Zero(), mo = force ? Vec3::Zero() : half;
            add_load(m.elem_node_a[e], m.elem_X_NA[e], f, mo, l.follower);
            add_load(m.elem_node_b[e], m.elem_X_NB[e], f, mo, l.follower);
          }
          break;
        }
      }
    }
  }

  void check_outputs() {
    for (const std::string& name : spec.outputs.points)
      if (!find_point(name)) sink.error(spec.outputs.points_src, unknown_point_message("outputs.points", name));
  }

  // A modal analysis: no more modes than degrees of freedom, and no follower load in the equilibrium it is about
  // (not conservative: its tangent is not symmetric and the modes would be complex). The constraints left after
  // drop_redundant_constraints are independent at the reference state, so there the dofs are the free ones less
  // the constraint rows; a deformed equilibrium may make rows dependent, so about it the free dofs bound them.
  void check_modal() {
    const ModalAnalysisSpec& modal = spec.analysis.modal;
    if (spec.analysis.type != "modal") return;
    int n_free = 0;
    for (int n = 0; n < m.n_nodes; ++n)
      for (int k = 0; k < 6; ++k) n_free += (m.node_fixed[n] & (1u << k)) ? 0 : 1;
    const bool about_reference = modal.about == "reference";
    const int n_dof = about_reference ? n_free - static_cast<int>(m.constraints.size()) : n_free;
    if (modal.modes > n_dof)
      sink.error(modal.modes_src, "analysis: modes: " + std::to_string(modal.modes) + " modes asked, but the model " +
                                      (about_reference ? "has " : "has at most ") + std::to_string(n_dof) +
                                      " degrees of freedom left by its supports and joints" +
                                      (n_dof > 0 ? "; ask for at most " + std::to_string(n_dof) : ""));
    if (about_reference) return;
    for (const LoadSpec& l : spec.loads)
      if (l.follower)
        sink.error(l.src,
                   "a follower load is not conservative: the modes about an equilibrium it loads would be "
                   "complex (its tangent is not symmetric); make the load dead (follower: false) or use "
                   "'about: reference'");
  }

  // A linearize analysis: every input and output names something of the model (the nearest name suggested), joint
  // inputs and outputs have a coordinate that is free, and no follower load is in the equilibrium it is about.
  void check_linearize() {
    if (spec.analysis.type != "linearize") return;
    const LinearizeAnalysisSpec& lin = spec.analysis.linearize;
    std::vector<std::string> joint_names;
    for (const solver::Joint& j : m.joints) joint_names.push_back(j.name);
    auto unknown = [&](const std::string& what, const std::string& kind, const std::string& name,
                       const std::vector<std::string>& names) {
      std::string msg = what + ": unknown " + kind + " '" + name + "'";
      const std::string s = closest_match(name, names);
      if (!s.empty()) msg += " (did you mean '" + s + "'?)";
      return msg;
    };
    auto check_joint = [&](const std::string& what, const std::string& name, const SourceLoc& at, bool force) {
      const auto it = std::find(joint_names.begin(), joint_names.end(), name);
      if (it == joint_names.end()) return sink.error(at, unknown(what, "joint", name, joint_names));
      const solver::Joint& j = m.joints[it - joint_names.begin()];
      if (!solver::has_coordinate(j.type))
        sink.error(at, what + ": joint '" + name + "' is " + solver::joint_type_name(j.type) +
                           ": only revolute and prismatic joints have a coordinate");
      else if (force && j.driven_rigidly())
        sink.error(at, what + ": joint '" + name +
                           "' is driven by a motion: its coordinate is prescribed and a force on it does no work");
    };
    for (size_t i = 0; i < lin.inputs.size(); ++i) {
      const LinearInputSpec& in = lin.inputs[i];
      const std::string what = "analysis: inputs[" + std::to_string(i) + "]";
      if (!in.joint.empty()) {
        check_joint(what, in.joint, in.target_src, true);
      } else if (in.load >= 0) {
        if (in.load >= static_cast<int>(spec.loads.size()))
          sink.error(in.target_src, what + ": load: " + std::to_string(in.load) + " but the model has " +
                                        std::to_string(spec.loads.size()) + " loads (loads[0] to loads[" +
                                        std::to_string(static_cast<int>(spec.loads.size()) - 1) + "])");
      } else if (!in.actuation.empty()) {
        if (std::find(m.beam_name.begin(), m.beam_name.end(), in.actuation) == m.beam_name.end()) {
          sink.error(in.target_src, unknown(what + ": actuation", "beam", in.actuation, m.beam_name));
        } else {
          bool found = false;
          for (const LoadSpec& l : spec.loads)
            found |= l.kind == LoadSpec::Kind::ActiveStress && l.beam == in.actuation;
          if (!found)
            sink.error(in.target_src, what + ": actuation: beam '" + in.actuation +
                                          "' carries no active_stress load (an actuation input is the level of one)");
        }
      }
    }
    for (size_t i = 0; i < lin.outputs.size(); ++i) {
      const LinearOutputSpec& out = lin.outputs[i];
      const std::string what = "analysis: outputs[" + std::to_string(i) + "]";
      if (!out.point.empty()) {
        if (!find_point(out.point)) sink.error(out.target_src, unknown_point_message(what, out.point));
      } else if (!out.joint.empty()) {
        check_joint(what, out.joint, out.target_src, false);
      } else if (!out.beam.empty()) {
        const auto it = std::find(m.beam_name.begin(), m.beam_name.end(), out.beam);
        if (it == m.beam_name.end()) {
          sink.error(out.target_src, unknown(what, "beam", out.beam, m.beam_name));
        } else if (const int num = m.beam_elem_num[it - m.beam_name.begin()]; out.element >= num) {
          sink.error(out.element_src, what + ": element: " + std::to_string(out.element) + " but beam '" + out.beam +
                                          "' has elements 0 to " + std::to_string(num - 1));
        }
      }
    }
    if (lin.about == "reference") return;
    for (const LoadSpec& l : spec.loads)
      if (l.follower)
        sink.error(l.src,
                   "a follower load is not conservative: the linear model about an equilibrium it loads would have "
                   "a tangent that is not symmetric; make the load dead (follower: false) or use 'about: reference'");
  }

  // The model file's controllers: measurements and commands resolved against the model (the nearest name suggested),
  // one controller per input, and their laws' parameters.
  void build_controllers() {
    if (spec.controllers.empty()) return;
    if (spec.analysis.type != "dynamic")
      sink.warning(spec.controllers.front().src,
                   "controllers act in dynamic analyses only; this " + spec.analysis.type + " analysis ignores them");
    std::vector<std::string> joint_names;
    for (const solver::Joint& j : m.joints) joint_names.push_back(j.name);
    std::vector<std::string> commanded;  // each controller's command, by index
    for (size_t i = 0; i < spec.controllers.size(); ++i) {
      const ControllerSpec& cs = spec.controllers[i];
      commanded.push_back("");
      const std::string what = "controllers[" + std::to_string(i) + "] '" + cs.name + "'";
      if (cs.type == "state_feedback") {
        build_state_feedback(cs, what, commanded);
        continue;
      }
      solver::Controller c;
      c.name = cs.name;
      bool ok = true;
      if (!cs.joint.empty()) {
        const auto it = std::find(joint_names.begin(), joint_names.end(), cs.joint);
        if (it == joint_names.end()) {
          const std::string guess = closest_match(cs.joint, joint_names);
          sink.error(cs.measure_target_src, what + ": measure: unknown joint '" + cs.joint + "'" +
                                                (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                                                (joint_names.empty() ? "; the model has no joints" : ""));
          ok = false;
        } else {
          c.measure = solver::Controller::Measure::JointCoordinate;
          c.joint = static_cast<int>(it - joint_names.begin());
          const solver::Joint& j = m.joints[c.joint];
          if (!solver::has_coordinate(j.type)) {
            sink.error(cs.measure_target_src, what + ": measure: joint '" + cs.joint + "' is " +
                                                  solver::joint_type_name(j.type) +
                                                  ": only revolute and prismatic joints have a coordinate to measure");
            ok = false;
          }
        }
      } else if (!cs.point.empty()) {
        if (!find_point(cs.point)) {
          sink.error(cs.measure_target_src, unknown_point_message(what + ": measure", cs.point));
          ok = false;
        } else {
          c.measure =
              cs.rotation ? solver::Controller::Measure::PointRotation : solver::Controller::Measure::PointPosition;
          c.point = point_index.at(cs.point);
          c.component = cs.component;
        }
      } else {
        ok = false;  // reported by the reader
      }
      if (!cs.command.empty()) {
        if (const auto slot = command_slot(cs.command, cs.command_src, what, commanded)) {
          c.command = *slot;
          commanded.back() = cs.command;
          c.command_name = cs.command;
        } else {
          ok = false;
        }
      }
      if (!ok) continue;
      c.target = cs.target;
      c.kp = cs.kp;
      c.ki = cs.ki;
      c.kd = cs.kd;
      c.derivative_filter = cs.derivative_filter;
      c.derivative_on_measurement = cs.derivative_on == "measurement";
      c.offset = cs.offset;
      if (cs.limits) {
        c.min = (*cs.limits)[0];
        c.max = (*cs.limits)[1];
      }
      using AW = solver::Controller::AntiWindup;
      c.anti_windup = cs.anti_windup == "back_calculation" ? AW::BackCalculation
                      : cs.anti_windup == "none"           ? AW::None
                                                           : AW::Clamp;
      c.tracking_time = cs.tracking_time;
      if (c.anti_windup == AW::BackCalculation && c.tracking_time <= 0.0) {
        // Astrom & Hagglund's rule of thumb: T_t = sqrt(T_i T_d), or T_i without a derivative term.
        if (cs.ki == 0.0) {
          sink.error(cs.anti_windup_src, what +
                                             ": anti_windup: back_calculation needs an integral term (ki) or a "
                                             "tracking_time");
          continue;
        }
        const double Ti = cs.kp / cs.ki, Td = cs.kp != 0.0 ? cs.kd / cs.kp : 0.0;
        c.tracking_time = Td > 0.0 && Ti > 0.0 ? std::sqrt(Ti * Td) : std::abs(Ti);
        if (!(c.tracking_time > 0.0)) c.tracking_time = 1.0 / std::abs(cs.ki);
      }
      c.sample_period = cs.sample_period;
      c.delay = cs.delay;
      c.quantization = cs.quantization;
      m.controllers.push_back(std::move(c));
    }
  }

  // The input named `name` for `what`'s command, or nullopt (reported). `commanded`: each controller's commands so
  // far, by controller index, "" for none; one controller per input.
  std::optional<solver::InputSlot> command_slot(const std::string& name, const SourceLoc& at, const std::string& what,
                                                const std::vector<std::string>& commanded) {
    try {
      const solver::InputSlot slot = solver::find_input(m, name);
      if (slot.kind == solver::InputSlot::Kind::JointTarget && m.joints[slot.index].driven_rigidly()) {
        sink.error(at, what + ": command: joint '" + m.joints[slot.index].name +
                           "' is rigidly driven: a controller's command steps at every sample, and a rigid drive "
                           "would make its coordinate jump; give the joint a stiffness (a series elastic actuator), "
                           "or drop its motion and command 'joint." +
                           m.joints[slot.index].name + ".force'");
        return std::nullopt;
      }
      for (size_t k = 0; k < commanded.size(); ++k)
        for (const std::string& other : split_commands(commanded[k]))
          if (other == name) {
            sink.error(at, what + ": command: '" + name + "' is written by controllers[" + std::to_string(k) + "] '" +
                               spec.controllers[k].name + "' already (one controller per input)");
            return std::nullopt;
          }
      return slot;
    } catch (const std::invalid_argument& e) {
      std::string why = e.what();
      if (why.rfind("input '", 0) == 0) why = why.substr(why.find("': ") + 3);
      sink.error(at, what + ": command: " + (why == e.what() ? why : "'" + name + "': " + why));
      return std::nullopt;
    }
  }

  static std::vector<std::string> split_commands(const std::string& joined) {
    std::vector<std::string> names;
    size_t start = 0;
    while (start < joined.size()) {
      const size_t end = std::min(joined.find('\n', start), joined.size());
      names.push_back(joined.substr(start, end - start));
      start = end + 1;
    }
    return names;
  }

  // A state feedback: its commands, the state it is about, N's least-squares inverse there and the gain's size.
  void build_state_feedback(const ControllerSpec& cs, const std::string& what, std::vector<std::string>& commanded) {
    // N^+ is dense (n_dof x n_free): fine for the small models state feedback is designed on.
    constexpr int kMaxFreeDofs = 600;
    solver::Controller c;
    c.name = cs.name;
    c.law = solver::Controller::Law::StateFeedback;
    bool ok = !cs.commands.empty() && cs.gain.size() > 0;  // otherwise reported by the reader
    std::string joined;
    for (size_t k = 0; k < cs.commands.size(); ++k) {
      const auto slot = command_slot(cs.commands[k], cs.commands_src[k], what, commanded);
      if (!slot) {
        ok = false;
        continue;
      }
      c.commands.push_back(*slot);
      c.command_names.push_back(cs.commands[k]);
      joined += (joined.empty() ? "" : "\n") + cs.commands[k];
      commanded.back() = joined;
    }
    if (!ok) return;
    solver::State about = solver::make_state(m);
    if (cs.about == "static") {
      const solver::StaticResult st = solver::solve_static(m, static_options(spec.analysis.statics));
      if (!st.converged) {
        sink.error(cs.src, what + ": about: static: the static equilibrium did not converge: " + st.message);
        return;
      }
      about.X_WN = st.X_WN;
      about.lambda = st.constraint_forces;
      about.load_factor = 1.0;
    }
    const solver::RestLinearisation lin = solver::linearise_at_rest(m, about);
    const int n_free = lin.ws.n_free;
    if (n_free > kMaxFreeDofs) {
      sink.error(cs.src, what + ": the model has " + std::to_string(n_free) +
                             " free dofs; a state feedback measures its state through a dense least-squares inverse "
                             "of the constraints' null-space basis, formed up to " +
                             std::to_string(kMaxFreeDofs) + " free dofs");
      return;
    }
    Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n_free, n_free);
    if (lin.N.size() > 0) N = Eigen::MatrixXd(lin.N);
    const int n_dof = static_cast<int>(N.cols());
    const long rows = static_cast<long>(cs.commands.size()), cols = 2L * n_dof;
    if (cs.gain.rows() != rows || cs.gain.cols() != cols) {
      sink.error(cs.gain_src, what + ": gain: '" + cs.gain_file + "' is " + std::to_string(cs.gain.rows()) + " x " +
                                  std::to_string(cs.gain.cols()) + "; it must be " + std::to_string(rows) + " x " +
                                  std::to_string(cols) + ": one row per command (" + std::to_string(rows) +
                                  "), one column per state of x = [z; z'] (2 n_dof, n_dof = " + std::to_string(n_dof) +
                                  ": the generalised coordinates of the linear model about the " +
                                  (cs.about == "static" ? "static equilibrium" : "reference state") + ")");
      return;
    }
    c.gain = cs.gain;
    c.N_pinv = (N.transpose() * N).ldlt().solve(N.transpose());
    c.free_dof.assign(n_free, -1);
    for (int dof = 0; dof < 6 * m.n_nodes; ++dof)
      if (lin.ws.free_index[dof] >= 0) c.free_dof[lin.ws.free_index[dof]] = dof;
    c.about_X_WN = about.X_WN;
    c.offsets = Eigen::VectorXd::Zero(rows);
    if (!cs.offsets.empty()) c.offsets = Eigen::Map<const Eigen::VectorXd>(cs.offsets.data(), rows);
    if (cs.limits) {
      c.min = (*cs.limits)[0];
      c.max = (*cs.limits)[1];
    }
    c.sample_period = cs.sample_period;
    c.delay = cs.delay;
    if (!cs.quantizations.empty()) {
      if (static_cast<long>(cs.quantizations.size()) != cols) {
        sink.error(cs.quantization_src,
                   what + ": sensor: quantization: a list of " + std::to_string(cs.quantizations.size()) +
                       " resolutions; it must have one per component of x = [z; z'] (" + std::to_string(cols) +
                       ", n_dof = " + std::to_string(n_dof) + "), or be one number for all of them");
        return;
      }
      c.state_quantization = Eigen::Map<const Eigen::VectorXd>(cs.quantizations.data(), cols);
    } else if (cs.quantization > 0.0) {
      c.state_quantization = Eigen::VectorXd::Constant(cols, cs.quantization);
    }
    c.command = c.commands.front();
    c.command_name = c.command_names.front();
    m.controllers.push_back(std::move(c));
  }

  void set_characteristic_length() {
    if (m.n_nodes == 0) return;
    Vec3 lo = m.node_X0[0].p, hi = lo;
    for (const SE3& X : m.node_X0) lo = lo.cwiseMin(X.p), hi = hi.cwiseMax(X.p);
    double len = (hi - lo).norm();
    for (double L : m.elem_length) len = std::max(len, L);
    m.characteristic_length = len > 0.0 ? len : 1.0;
  }
};

}  // namespace

solver::Model compile_model(const Spec& spec, DiagnosticSink& sink) {
  Compiler c{spec, sink, {}, {}};
  c.m.title = spec.title;
  if (spec.beams.empty() && spec.bodies.empty())
    sink.error(SourceLoc{spec.file, 1, 1}, "the model has no beams and no rigid bodies");
  c.build_items();
  c.set_characteristic_length();
  c.build_supports();
  c.build_joints();
  c.build_loads();
  c.check_outputs();
  c.m.node_mass = solver::compute_node_masses(c.m);
  c.drop_redundant_constraints();
  c.check_modal();
  c.check_linearize();
  c.build_controllers();
  if (!c.m.node_v0.empty()) c.m.node_v0.resize(c.m.n_nodes, Vec6::Zero());
  return std::move(c.m);
}

}  // namespace rf::model

namespace rf::model {

std::vector<solver::LinearInput> linear_inputs(const Spec& spec, const solver::Model& m) {
  std::vector<solver::LinearInput> inputs;
  for (const LinearInputSpec& in : spec.analysis.linearize.inputs) {
    solver::LinearInput li;
    // An active_stress load's multiplier is its actuation's level.
    int actuation_source = -1;
    if (!in.joint.empty()) {
      li.kind = solver::LinearInput::Kind::JointForce;
      li.name = "joint " + in.joint;
      for (size_t j = 0; j < m.joints.size(); ++j)
        if (m.joints[j].name == in.joint) li.index = static_cast<int>(j);
    } else if (in.load >= 0) {
      li.name = "load " + std::to_string(in.load);
      if (spec.loads[in.load].kind == LoadSpec::Kind::ActiveStress)
        actuation_source = in.load;
      else
        for (size_t l = 0; l < m.loads.size(); ++l)
          if (m.loads[l].source == in.load) li.loads.push_back(static_cast<int>(l));
    } else {
      li.name = "actuation " + in.actuation;
      for (size_t l = 0; l < spec.loads.size() && actuation_source < 0; ++l)
        if (spec.loads[l].kind == LoadSpec::Kind::ActiveStress && spec.loads[l].beam == in.actuation)
          actuation_source = static_cast<int>(l);
    }
    if (actuation_source >= 0) {
      li.kind = solver::LinearInput::Kind::Actuation;
      for (size_t a = 0; a < m.actuations.size(); ++a)
        if (m.actuations[a].source == actuation_source) li.index = static_cast<int>(a);
    }
    inputs.push_back(std::move(li));
  }
  return inputs;
}

std::vector<solver::LinearOutput> linear_outputs(const Spec& spec, const solver::Model& m) {
  using Kind = solver::LinearOutput::Kind;
  std::vector<solver::LinearOutput> outputs;
  for (const LinearOutputSpec& out : spec.analysis.linearize.outputs) {
    solver::LinearOutput lo;
    if (!out.point.empty()) {
      lo.kind = out.quantity == "rotation" ? Kind::PointRotation : Kind::PointPosition;
      lo.name = "point " + out.point + " " + out.quantity;
      for (size_t p = 0; p < m.points.size(); ++p)
        if (m.points[p].name == out.point) lo.index = static_cast<int>(p);
    } else if (!out.joint.empty()) {
      lo.kind = out.quantity == "q_dot" ? Kind::JointRate : Kind::JointCoordinate;
      lo.name = "joint " + out.joint;
      for (size_t j = 0; j < m.joints.size(); ++j)
        if (m.joints[j].name == out.joint) lo.index = static_cast<int>(j);
    } else {
      lo.kind = Kind::ElementStrain;
      lo.name = "beam " + out.beam + " element " + std::to_string(out.element) + " strain";
      for (size_t b = 0; b < m.beam_name.size(); ++b)
        if (m.beam_name[b] == out.beam) lo.index = m.beam_elem_adr[b] + out.element;
    }
    outputs.push_back(std::move(lo));
  }
  return outputs;
}

}  // namespace rf::model
