// cli/run_build.cpp — `rodforge build FILE`: a project file, or a mesh file as the project its options describe
// (every part, or --part, soft with one material, clamped as --clamp says), resolved by the tagging stage and
// written as run_build_project writes it; and the per-beam reports (stations.csv, outline.svg).
#include "cli/run_build.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "cli/parse_unit.hpp"
#include "common/format_number.hpp"
#include "cli/run_project.hpp"
#include "cli/run_solve.hpp"
#include "importer/import_assembly.hpp"
#include "model/compile_model.hpp"
#include "tagging/project_yaml.hpp"
#include "tagging/resolve_project.hpp"

namespace rf::cli {
namespace {

namespace fs = std::filesystem;

// "E=1e6,nu=0.45,rho=1100" (or G= instead of nu=) -> the project's material {E, nu or G, density}; false with a
// message on error.
bool parse_material(const std::string& text, YAML::Node& material, std::string& error) {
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
  const double E = kv["E"], rho = kv["rho"], nu = kv.count("nu") ? kv["nu"] : E / (2.0 * kv["G"]) - 1.0;
  if (!(E > 0) || !(rho > 0) || !(nu > -1.0 && nu < 0.5)) {
    error = "E and rho must be positive and nu in (-1, 0.5)";
    return false;
  }
  material["E"] = YAML::Node(format_number(E));
  if (kv.count("nu")) material["nu"] = YAML::Node(format_number(kv["nu"]));
  else material["G"] = YAML::Node(format_number(kv["G"]));
  material["density"] = YAML::Node(format_number(rho));
  return true;
}

// --centerline as the parts entry's `centerline:` (auto, fast, skeleton, or a list of points); a null node for
// "" (the default, auto). False with the rest of a message after "--centerline" on error.
bool parse_centerline(const std::string& text, YAML::Node& centerline, std::string& error) {
  if (text.empty()) return true;
  if (text == "auto" || text == "fast" || text == "skeleton") {
    centerline = text;
    return true;
  }
  centerline = YAML::Node(YAML::NodeType::Sequence);
  std::stringstream ss(text);
  std::string point;
  while (std::getline(ss, point, ';')) {
    Vec3 v;
    char comma1 = 0, comma2 = 0;
    std::istringstream ps(point);
    if (!(ps >> v.x() >> comma1 >> v.y() >> comma2 >> v.z()) || comma1 != ',' || comma2 != ',' || !v.allFinite()) {
      error = ": '" + point + "' is not x,y,z (nor auto, fast or skeleton)";
      return false;
    }
    centerline.push_back(tagging::vec_node(v));
  }
  if (centerline.size() < 2) {
    error = " needs at least two points";
    return false;
  }
  return true;
}

// A part name as a `select:` glob that matches exactly that name.
std::string literal_glob(const std::string& name) {
  std::string glob;
  for (char c : name) {
    if (c == '*' || c == '?' || c == '[' || c == '\\') glob += '\\';
    glob += c;
  }
  return glob;
}

// The project a mesh build stands for: the file (with --unit), one material, one soft parts entry for --part
// or every part, a support at each part's start or tips (--clamp), and a static analysis. `parts` are the
// selected parts' names, for the supports.
struct MeshProject {
  YAML::Node unit;  // null: metres
  YAML::Node material;
  YAML::Node centerline;
  std::vector<std::string> parts;
};

std::string mesh_project_text(const BuildOptions& o, const MeshProject& m) {
  const std::string file = fs::path(o.file).filename().string();
  YAML::Node project;
  project["title"] = file + " (rodforge build)";
  YAML::Node geometry;
  geometry["file"] = file;
  if (!m.unit.IsNull()) geometry["unit"] = m.unit;
  project["geometry"].push_back(geometry);
  project["materials"]["material"] = m.material;
  YAML::Node soft;
  soft["select"] = o.part.empty() ? std::string("*") : literal_glob(o.part);
  soft["role"] = "soft";
  soft["material"] = "material";
  soft["stations"] = o.stations;
  if (!m.centerline.IsNull()) soft["centerline"] = m.centerline;
  project["parts"].push_back(soft);
  if (o.clamp != "none")
    for (const std::string& part : m.parts) {
      YAML::Node support;
      support["part"] = part;
      support["end"] = o.clamp == "start" ? "start" : "tips";  // a branched part's start is its root
      support["type"] = "clamp";
      project["supports"].push_back(support);
    }
  project["analysis"]["type"] = "static";
  YAML::Emitter e;
  e << project;
  return std::string(e.c_str()) + "\n";
}

// Checks the options of a mesh build and names the selected parts (imported once here for that, before
// anything is extracted). False with a message naming the option.
bool read_mesh_options(const BuildOptions& o, MeshProject& m) {
  std::string error;
  if (!parse_material(o.material, m.material, error)) {
    std::cerr << "rodforge build: --material " << o.material << ": " << error << "\n";
    return false;
  }
  if (o.clamp != "start" && o.clamp != "end" && o.clamp != "none") {
    std::cerr << "rodforge build: --clamp must be start, end or none, not '" << o.clamp << "'\n";
    return false;
  }
  if (o.stations > topology::BeamExtractionOptions::kMaxStations) {
    std::cerr << "rodforge build: --stations is at most " << topology::BeamExtractionOptions::kMaxStations
              << " (each slices the whole mesh)\n";
    return false;
  }
  if (o.stations < 2) {
    std::cerr << "rodforge build: --stations must be at least 2\n";
    return false;
  }
  if (!parse_centerline(o.centerline, m.centerline, error)) {
    std::cerr << "rodforge build: --centerline" << error << "\n";
    return false;
  }
  importer::ImportOptions io;
  if (!o.unit.empty()) {
    double unit = 1.0;
    if (!parse_unit(o.unit, unit)) {
      std::cerr << "rodforge build: --unit '" << o.unit << "': expected m, mm, cm, in or metres per unit\n";
      return false;
    }
    io.unit = unit;
    const bool named = o.unit == "m" || o.unit == "mm" || o.unit == "cm" || o.unit == "in";
    m.unit = named ? YAML::Node(o.unit) : YAML::Node(format_number(unit));
  }
  io.urdf_geometry = importer::UrdfGeometry::Visual;  // as the project's geometry reads it
  io.mass_properties = false;
  DiagnosticSink sink;
  const importer::Assembly assembly = importer::import_assembly(o.file, io, sink);
  if (sink.has_errors()) {
    std::cerr << sink.format_all() << "rodforge build: cannot read " << o.file << "; nothing written\n";
    return false;
  }
  std::vector<std::string> names;
  for (const auto& p : assembly.parts) {
    names.push_back(p.name);
    if (o.part.empty() || p.name == o.part) m.parts.push_back(p.name);
  }
  if (!o.part.empty() && m.parts.empty() && !names.empty()) {
    const std::string guess = closest_match(o.part, names);
    std::cerr << "rodforge build: --part: no part named '" << o.part << "' in " << o.file
              << (guess.empty() ? "" : " (did you mean '" + guess + "'?)") << "\n";
    return false;
  }
  if (m.centerline.IsSequence() && m.parts.size() > 1) {
    std::cerr << "rodforge build: --centerline is for one part; " << o.file << " has " << m.parts.size()
              << " (choose one with --part)\n";
    return false;
  }
  if (m.parts.empty()) {
    std::cerr << "rodforge build: no beam could be extracted from " << o.file << "\n";
    return false;
  }
  return true;
}

// A mesh file: its project resolved with every part that becomes a beam (a part that cannot is named, and
// the build ends with an input error after writing the others).
int run_build_mesh(const BuildOptions& o) {
  MeshProject m;
  if (!read_mesh_options(o, m)) return kInputError;
  tagging::ResolveOptions ro;
  ro.leave_out_failed_parts = true;
  DiagnosticSink sink;
  tagging::ResolvedProject project = tagging::resolve_project_text(mesh_project_text(o, m), o.file, ro, sink);
  if (!sink.has_errors() && !project.beams.empty()) model::compile_model(project.spec, sink);
  for (const auto& d : sink.diagnostics()) std::cerr << d.format() << "\n";
  for (const auto& d : project.left_out_problems) std::cerr << d.format() << "\n";
  if (sink.has_errors()) {
    std::cerr << "rodforge build: " << sink.error_count() << (sink.error_count() == 1 ? " error" : " errors")
              << " in '" << o.file << "'; nothing written\n";
    return kInputError;
  }
  if (project.beams.empty()) {
    std::cerr << "rodforge build: no beam could be extracted from " << o.file << "\n";
    return kInputError;
  }
  if (const int rc = write_built_project(project, o.out_dir, o.quiet); rc != kOk) return rc;
  return project.left_out_parts.empty() ? kOk : kInputError;
}

}  // namespace


int run_build(const BuildOptions& o) {
  const std::string ext = fs::path(o.file).extension().string();
  if (ext == ".yaml" || ext == ".yml") {
    ProjectOptions p;
    p.project_path = o.file;
    p.out_dir = o.out_dir;
    p.set = o.set;
    p.quiet = o.quiet;
    p.allow_large = o.allow_large;
    return run_build_project(p);
  }
  return run_build_mesh(o);
}

}  // namespace rf::cli
