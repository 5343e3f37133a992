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
#include "exporter/part_reports.hpp"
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
      exporter::write_file_atomically(dir / "stations.csv", exporter::stations_csv(b));
      exporter::write_file_atomically(dir / "outline.svg", exporter::outline_svg(b));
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
