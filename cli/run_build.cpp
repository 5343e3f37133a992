// cli/run_build.cpp — `rodforge build PART_FILE`: import, extract beams from each part (one per branch, welded by
// fixed joints), write model.yaml (atomic) and per-beam reports (stations.csv, outline.svg).
#include "cli/run_build.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "common/item_names.hpp"
#include "cli/parse_unit.hpp"
#include "cli/run_solve.hpp"
#include "cli/write_part_surface.hpp"
#include "exporter/atomic_file.hpp"
#include "importer/import_assembly.hpp"
#include "topology/extract_beam.hpp"

namespace rf::cli {
namespace {

namespace fs = std::filesystem;

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}
std::string vec(const Vec3& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; }

// "E=1e6,nu=0.45,rho=1100" (or G= instead of nu=) -> material; false with a message on error.
bool parse_material(const std::string& text, topology::BeamMaterial& mat, std::string& error) {
  std::map<std::string, double> kv;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) {
      error = "'" + item + "' is not KEY=VALUE";
      return false;
    }
    const std::string key = item.substr(0, eq);
    if (key != "E" && key != "nu" && key != "G" && key != "rho") {
      error = "unknown key '" + key + "' (E, nu or G, rho)";
      return false;
    }
    try {
      size_t n = 0;
      const double v = std::stod(item.substr(eq + 1), &n);
      if (n != item.size() - eq - 1 || !std::isfinite(v)) throw std::invalid_argument(item);
      kv[key] = v;
    } catch (...) {
      error = "'" + item + "': value is not a number";
      return false;
    }
  }
  if (!kv.count("E") || !kv.count("rho") || kv.count("nu") == kv.count("G")) {
    error = "needs E, rho and one of nu or G";
    return false;
  }
  mat.E = kv["E"];
  mat.density = kv["rho"];
  mat.nu = kv.count("nu") ? kv["nu"] : mat.E / (2.0 * kv["G"]) - 1.0;
  if (!(mat.E > 0) || !(mat.density > 0) || !(mat.nu > -1.0 && mat.nu < 0.5)) {
    error = "E and rho must be positive and nu in (-1, 0.5)";
    return false;
  }
  return true;
}

// Fixed joints welding a branched part's beams at its junctions, and the points to clamp: a beam's start or
// end; for a branched part "start" is its root (the first beam's start, a free end) and "end" its tips.
struct Connections {
  std::vector<std::string> joints;  // flow maps of the model file's joints list
  std::vector<std::string> clamps;  // point names
};

void connect_part(const topology::ExtractedPart& part, const std::vector<std::string>& names, const std::string& clamp,
                  Connections& c) {
  auto point = [&](const topology::BeamEnd& e) { return names[e.beam] + (e.at_start ? ".start" : ".end"); };
  int n_welds = 0;
  for (const auto& j : part.junctions)
    for (size_t i = 1; i < j.ends.size(); ++i) {
      const std::string name = names[0] + "_weld_" + std::to_string(++n_welds);  // the beam names are unique
      c.joints.push_back("{name: " + name + ", type: fixed, a: " + point(j.ends[0]) + ", b: " + point(j.ends[i]) + "}");
    }
  if (clamp == "none") return;
  if (part.beams.size() == 1 || clamp == "start") {
    c.clamps.push_back(names[0] + "." + clamp);
    return;
  }
  for (size_t b = 0; b < part.beams.size(); ++b)
    for (bool at_start : {true, false}) {
      const auto& br = part.beams[b].centerline.branches[0];
      if ((at_start ? br.start_junction : br.end_junction) < 0 && !(b == 0 && at_start))
        c.clamps.push_back(names[b] + (at_start ? ".start" : ".end"));
    }
}

std::string model_yaml(const std::vector<std::pair<std::string, topology::ExtractedBeam>>& beams,
                       const Connections& connections, const BuildOptions& o) {
  std::ostringstream y;
  y << "# Written by `rodforge build " << fs::path(o.part_file).filename().string() << "`: each soft part as a beam\n"
    << "# given station by station (section stiffness about the centerline in the station frame, order\n"
    << "# [axial, shear y, shear z, torsion, bend y, bend z]; see the per-part reports next to this file).\n"
    << "title: \"" << fs::path(o.part_file).filename().string() << " (rodforge build)\"\n"
    << "beams:\n";
  for (const auto& [name, b] : beams) {
    y << "  - name: " << name << "\n    stations:\n";
    for (const auto& st : b.stations) {
      const Mat6& C = st.stiffness.C;
      y << "      - position: " << vec(st.X_WS.p) << "\n"
        << "        z_axis: " << vec(st.X_WS.R.col(2)) << "\n"
        << "        section:\n          stiffness: [";
      for (int i = 0; i < 6; ++i) {
        y << (i ? ", " : "") << "[";
        for (int j = 0; j < 6; ++j) y << (j ? ", " : "") << num(0.5 * (C(i, j) + C(j, i)));
        y << "]";
      }
      const Vec6& M = st.stiffness.M;
      y << "]\n          mass_per_length: " << num(M(0)) << "\n"
        << "          rotary_inertia: " << vec(M.tail<3>()) << "\n";
    }
  }
  if (!connections.joints.empty()) {
    y << "# Branches of one part, welded where they meet.\njoints:\n";
    for (const auto& j : connections.joints) y << "  - " << j << "\n";
  }
  if (!connections.clamps.empty()) {
    y << "supports:\n";
    for (const auto& p : connections.clamps) y << "  - {point: " << p << ", type: clamp}\n";
  }
  y << "analysis:\n  type: static\n";
  return y.str();
}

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
    c << i << "," << num(st.s) << "," << num(st.X_WS.p.x()) << "," << num(st.X_WS.p.y()) << "," << num(st.X_WS.p.z())
      << "," << num(p.area) << "," << num(p.I_y) << "," << num(p.I_z) << "," << num(p.I_yz) << ","
      << num(p.torsion_constant) << "," << num(p.centroid.x()) << "," << num(p.centroid.y()) << ","
      << st.shape.regions.size() << "," << holes;
    for (int k = 0; k < 6; ++k) c << "," << num(C(k, k));
    c << "," << num(st.stiffness.M(0)) << "," << (st.section_from < 0 ? "" : std::to_string(st.section_from)) << "\n";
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

int run_build(const BuildOptions& o) {
  topology::BeamExtractionOptions ex;
  ex.n_stations = o.stations;
  std::string error;
  if (!parse_material(o.material, ex.material, error)) {
    std::cerr << "rodforge build: --material " << o.material << ": " << error << "\n";
    return kInputError;
  }
  if (o.clamp != "start" && o.clamp != "end" && o.clamp != "none") {
    std::cerr << "rodforge build: --clamp must be start, end or none, not '" << o.clamp << "'\n";
    return kInputError;
  }
  if (o.stations < 2) {
    std::cerr << "rodforge build: --stations must be at least 2\n";
    return kInputError;
  }
  if (o.centerline == "auto" || o.centerline == "fast" || o.centerline == "skeleton") {
    ex.method = o.centerline == "auto"   ? topology::CenterlineMethod::Auto
                : o.centerline == "fast" ? topology::CenterlineMethod::FastPath
                                         : topology::CenterlineMethod::Skeleton;
  } else if (!o.centerline.empty()) {
    topology::Centerline c;
    c.method = "user";
    c.branches.emplace_back();
    std::stringstream ss(o.centerline);
    std::string point;
    while (std::getline(ss, point, ';')) {
      Vec3 v;
      char comma1 = 0, comma2 = 0;
      std::istringstream ps(point);
      if (!(ps >> v.x() >> comma1 >> v.y() >> comma2 >> v.z()) || comma1 != ',' || comma2 != ',' || !v.allFinite()) {
        std::cerr << "rodforge build: --centerline: '" << point << "' is not x,y,z (nor auto, fast or skeleton)\n";
        return kInputError;
      }
      c.branches[0].points.push_back(v);
    }
    if (c.branches[0].points.size() < 2) {
      std::cerr << "rodforge build: --centerline needs at least two points\n";
      return kInputError;
    }
    ex.centerline = c;
  }
  importer::ImportOptions io;
  if (!o.unit.empty()) {
    double unit = 1.0;
    if (!parse_unit(o.unit, unit)) {
      std::cerr << "rodforge build: --unit '" << o.unit << "': expected m, mm, cm, in or metres per unit\n";
      return kInputError;
    }
    io.unit = unit;
  }
  DiagnosticSink sink;
  const importer::Assembly assembly = importer::import_assembly(o.part_file, io, sink);
  std::vector<const importer::Part*> parts;
  for (const auto& p : assembly.parts)
    if (o.part.empty() || p.name == o.part) parts.push_back(&p);
  if (!o.part.empty() && parts.empty() && !assembly.parts.empty()) {
    std::vector<std::string> names;
    for (const auto& p : assembly.parts) names.push_back(p.name);
    const std::string guess = closest_match(o.part, names);
    sink.error({o.part_file, 0, 0}, "no part named '" + o.part + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)"));
  }
  if (ex.centerline && parts.size() > 1) {
    std::cerr << "rodforge build: --centerline is for one part; " << o.part_file << " has " << parts.size()
              << " (choose one with --part)\n";
    return kInputError;
  }
  std::vector<std::pair<std::string, topology::ExtractedBeam>> beams;
  std::vector<const importer::Part*> beam_part;  // (beams) the part whose surface goes with the beam, or null
  std::vector<std::vector<std::string>> beam_branches;  // (beams) all beams of that part when it branches
  std::set<std::string> used;
  Connections connections;
  int n_failed = 0;
  for (const importer::Part* p : parts) {
    auto extracted = topology::extract_part(*p, ex, sink);
    if (!extracted) {
      ++n_failed;
      continue;
    }
    // A branched part's beams are <part>_1, <part>_2, ... in the order of extract_part.
    const size_t n_beams = extracted->beams.size();
    std::vector<std::string> names;
    for (size_t k = 0; k < n_beams; ++k)
      names.push_back(unique_item_name(n_beams == 1 ? p->name : p->name + "_" + std::to_string(k + 1), used));
    if (!o.quiet && n_beams > 1)
      std::fprintf(stderr, "part '%s' branches (%s centerline): %zu beams welded at %zu junction(s)\n", p->name.c_str(),
                   extracted->method.c_str(), n_beams, extracted->junctions.size());
    for (size_t k = 0; k < n_beams; ++k) {
      const topology::ExtractedBeam& beam = extracted->beams[k];
      if (!o.quiet) {
        std::fprintf(stderr, "part '%s': beam of %zu stations, length %.4g m, slenderness %.3g (%s centerline)",
                     n_beams == 1 ? p->name.c_str() : names[k].c_str(), beam.stations.size(), beam.length,
                     beam.slenderness, extracted->method.c_str());
        if (beam.mesh_volume > 0.0 && n_beams == 1)
          std::fprintf(stderr, ", sections hold %.1f %% of the volume", 100.0 * beam.section_volume / beam.mesh_volume);
        std::fprintf(stderr, "\n");
      }
    }
    connect_part(*extracted, names, o.clamp, connections);
    for (size_t k = 0; k < n_beams; ++k) {
      beams.emplace_back(names[k], std::move(extracted->beams[k]));
      // The surface goes with the first beam; a branched part's is bound to all its beams.
      beam_part.push_back(k == 0 ? p : nullptr);
      beam_branches.push_back(k == 0 && n_beams > 1 ? names : std::vector<std::string>{});
    }
  }
  if (!sink.diagnostics().empty()) std::cerr << sink.format_all();
  if (beams.empty()) {
    std::cerr << "rodforge build: no beam could be extracted from " << o.part_file << "\n";
    return kInputError;
  }
  try {
    const fs::path out(o.out_dir);
    exporter::ensure_directory(out);
    std::vector<BuiltSurface> surfaces;
    for (size_t i = 0; i < beams.size(); ++i) {
      const auto& [name, b] = beams[i];
      const fs::path dir = out / "parts" / name;
      exporter::ensure_directory(dir);
      exporter::write_file_atomically(dir / "stations.csv", stations_csv(b));
      exporter::write_file_atomically(dir / "outline.svg", outline_svg(b));
      if (!beam_part[i]) continue;
      write_part_surface(*beam_part[i], dir / "surface.ply");
      surfaces.push_back({beam_part[i]->name, "parts/" + name + "/surface.ply", name, beam_branches[i]});
    }
    exporter::write_file_atomically(out / "model.yaml", model_yaml(beams, connections, o) + surfaces_yaml(surfaces));
  } catch (const exporter::OutputError& e) {
    std::cerr << "rodforge build: " << e.what() << "\n";
    return kOutputError;
  }
  if (!o.quiet) std::cerr << "wrote " << (fs::path(o.out_dir) / "model.yaml").string() << "\n";
  return (n_failed > 0 || sink.has_errors()) ? kInputError : kOk;
}

}  // namespace rf::cli
