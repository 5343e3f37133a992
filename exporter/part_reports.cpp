// exporter/part_reports.cpp — the report files of an extracted beam: stations.csv and outline.svg.
#include "exporter/part_reports.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/format_number.hpp"
#include "topology/extract_beam.hpp"

namespace rf::exporter {
namespace {

// 17 significant digits: every value of the table reads back exactly.
std::string table_number(double x) { return format_significant(x, 17); }

}  // namespace

std::string stations_csv(const topology::ExtractedBeam& b) {
  std::ostringstream c;
  c << "station,s[m],x[m],y[m],z[m],area[m^2],Iy[m^4],Iz[m^4],Iyz[m^4],J[m^4],centroid_y[m],centroid_z[m],"
       "n_regions,n_holes,EA[N],GA2[N],GA3[N],GJ[N m^2],EI2[N m^2],EI3[N m^2],rhoA[kg/m],"
       "section_from\n";
  for (size_t i = 0; i < b.stations.size(); ++i) {
    const auto& st = b.stations[i];
    const auto& p = st.properties;
    int holes = 0;
    for (const auto& r : st.shape.regions) holes += static_cast<int>(r.holes.size());
    const Mat6& C = st.stiffness.C;
    c << i << "," << table_number(st.s) << "," << table_number(st.X_WS.p.x()) << "," << table_number(st.X_WS.p.y())
      << "," << table_number(st.X_WS.p.z()) << "," << table_number(p.area) << "," << table_number(p.I_y) << ","
      << table_number(p.I_z) << "," << table_number(p.I_yz) << "," << table_number(p.torsion_constant) << ","
      << table_number(p.centroid.x()) << "," << table_number(p.centroid.y()) << "," << st.shape.regions.size() << ","
      << holes;
    for (int k = 0; k < 6; ++k) c << "," << table_number(C(k, k));
    c << "," << table_number(st.stiffness.M(0)) << "," << (st.section_from < 0 ? "" : std::to_string(st.section_from))
      << "\n";
  }
  return c.str();
}

// Side view of the part in the plane of its centerline's two widest directions: the silhouette from the
// section extents, the centerline, the cut at every station, and three sections drawn true to shape below.
std::string outline_svg(const topology::ExtractedBeam& b) {
  const auto& S = b.stations;
  const Vec3 u = (S.back().X_WS.p - S.front().X_WS.p).normalized();
  Vec3 v = S[S.size() / 2].X_WS.R.col(1);
  v = (v - v.dot(u) * u).normalized();
  if (!std::isfinite(v.x())) v = u.unitOrthogonal();
  // Upper and lower silhouette points: each section's extreme along v.
  std::vector<Eigen::Vector2d> upper, lower, axis;
  double size = 0.0;
  for (const auto& st : S) {
    double lo = 1e300, hi = -1e300;
    Vec3 p_lo = st.X_WS.p, p_hi = st.X_WS.p;
    for (const auto& r : st.shape.regions)
      for (const auto& q : r.outer) {
        const Vec3 w = st.X_WS.p + st.X_WS.R.col(1) * q.x() + st.X_WS.R.col(2) * q.y();
        const double h = w.dot(v);
        if (h < lo) lo = h, p_lo = w;
        if (h > hi) hi = h, p_hi = w;
      }
    upper.emplace_back(p_hi.dot(u), p_hi.dot(v));
    lower.emplace_back(p_lo.dot(u), p_lo.dot(v));
    axis.emplace_back(st.X_WS.p.dot(u), st.X_WS.p.dot(v));
    size = std::max(size, st.properties.max_width);
  }
  Eigen::AlignedBox2d box;
  for (const auto* list : {&upper, &lower}) for (const auto& q : *list) box.extend(q);
  const double margin = 0.05 * box.diagonal().norm() + 1e-12;
  const double scale = 800.0 / (box.sizes().x() + 2 * margin);
  const double view_h = (box.sizes().y() + 2 * margin) * scale, inset = std::max(size * scale, 60.0);
  auto X = [&](const Eigen::Vector2d& q) { return (q.x() - box.min().x() + margin) * scale; };
  auto Y = [&](const Eigen::Vector2d& q) { return (box.max().y() + margin - q.y()) * scale; };
  std::ostringstream s;
  s.precision(6);
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"800\" height=\"" << view_h + inset + 40 << "\">\n"
    << "<title>" << b.part << ": " << S.size() << " stations, length " << b.length << " m</title>\n"
    << "<polygon fill=\"#dde\" stroke=\"#446\" stroke-width=\"1\" points=\"";
  for (const auto& q : upper) s << X(q) << "," << Y(q) << " ";
  for (auto it = lower.rbegin(); it != lower.rend(); ++it) s << X(*it) << "," << Y(*it) << " ";
  s << "\"/>\n";
  for (size_t i = 0; i < S.size(); ++i)
    s << "<line stroke=\"#889\" stroke-width=\"0.5\" x1=\"" << X(upper[i]) << "\" y1=\"" << Y(upper[i]) << "\" x2=\""
      << X(lower[i]) << "\" y2=\"" << Y(lower[i]) << "\"/>\n";
  s << "<polyline fill=\"none\" stroke=\"#c00\" stroke-width=\"2\" points=\"";
  for (const auto& q : axis) s << X(q) << "," << Y(q) << " ";
  s << "\"/>\n";
  // Three sections in their station frames (y right, z up), at the same scale.
  const size_t picks[3] = {0, S.size() / 2, S.size() - 1};
  for (int k = 0; k < 3; ++k) {
    const auto& st = S[picks[k]];
    const double cx = 800.0 * (k + 0.5) / 3, cy = view_h + 20 + inset / 2;
    auto ring = [&](const topology::Polygon2& poly, const char* fill) {
      s << "<polygon fill=\"" << fill << "\" stroke=\"#446\" stroke-width=\"1\" points=\"";
      for (const auto& q : poly) s << cx + q.x() * scale << "," << cy - q.y() * scale << " ";
      s << "\"/>\n";
    };
    for (const auto& r : st.shape.regions) {
      ring(r.outer, "#dde");
      for (const auto& h : r.holes) ring(h, "#fff");
    }
    s << "<circle fill=\"#c00\" r=\"2\" cx=\"" << cx + st.properties.centroid.x() * scale << "\" cy=\""
      << cy - st.properties.centroid.y() * scale << "\"/>\n"
      << "<text font-size=\"11\" x=\"" << cx - 40 << "\" y=\"" << view_h + inset + 36 << "\">station " << picks[k]
      << ", s = " << st.s << " m</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace rf::exporter
