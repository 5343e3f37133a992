// tagging/beam_yaml.cpp — an extracted beam written as the model's `stations:` beam, and turned around.
#include "tagging/beam_yaml.hpp"

#include <algorithm>

#include "tagging/project_yaml.hpp"

namespace rf::tagging {

// The same beam run the other way: stations reversed, each frame turned half a turn about its z axis
// (x -> -x, y -> -y), the stiffness transformed with it (C' = T C T, T = diag(Q, Q), Q = diag(-1, -1, 1)).
void reverse_beam(topology::ExtractedBeam& b) {
  std::reverse(b.stations.begin(), b.stations.end());
  const Vec3 q(-1.0, -1.0, 1.0);
  Vec6 t;
  t << q, q;
  for (auto& st : b.stations) {
    st.s = b.length - st.s;
    st.X_WS.R = st.X_WS.R * q.asDiagonal();
    st.stiffness.C = t.asDiagonal() * st.stiffness.C * t.asDiagonal();
    for (auto& r : st.shape.regions) {
      for (auto& v : r.outer) v.x() = -v.x();
      std::reverse(r.outer.begin(), r.outer.end());  // mirrored: keep counter-clockwise
      for (auto& h : r.holes) {
        for (auto& v : h) v.x() = -v.x();
        std::reverse(h.begin(), h.end());
      }
    }
    st.properties.centroid.x() = -st.properties.centroid.x();
    st.properties.I_yz = -st.properties.I_yz;
    st.properties.principal_angle = -st.properties.principal_angle;
  }
  for (auto& br : b.centerline.branches) std::reverse(br.points.begin(), br.points.end());
}

YAML::Node beam_node(const std::string& name, const topology::ExtractedBeam& b) {
  YAML::Node n;
  n["name"] = name;
  YAML::Node stations(YAML::NodeType::Sequence);
  for (const auto& st : b.stations) {
    YAML::Node s;
    s["position"] = vec_node(st.X_WS.p);
    s["z_axis"] = vec_node(st.X_WS.R.col(2));
    YAML::Node sec;
    YAML::Node C(YAML::NodeType::Sequence);
    for (int i = 0; i < 6; ++i) {
      YAML::Node row(YAML::NodeType::Sequence);
      for (int j = 0; j < 6; ++j) row.push_back(exact_number(0.5 * (st.stiffness.C(i, j) + st.stiffness.C(j, i))));
      row.SetStyle(YAML::EmitterStyle::Flow);
      C.push_back(row);
    }
    sec["stiffness"] = C;
    sec["mass_per_length"] = number_node(st.stiffness.M(0));
    sec["rotary_inertia"] = vec_node(st.stiffness.M.tail<3>());
    s["section"] = sec;
    stations.push_back(s);
  }
  n["stations"] = stations;
  return n;
}

}  // namespace rf::tagging
